// Small scene builders and closed-form references shared by the wrapping tests.
#pragma once

#include <sinew/wrapping/path.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <memory>
#include <random>
#include <vector>

namespace sinew::wrapping::testing {

inline Eigen::Matrix3d randomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

inline Eigen::Vector3d randomUnit(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

/// Random geodesic start on `s` (a sphere or cylinder at the origin of S).
inline GeodesicParams randomGeodesic(const Surface& s, std::mt19937& rng, double length) {
  GeodesicParams g;
  g.p_S = s.projectToSurface(3.0 * randomUnit(rng));
  const Eigen::Vector3d N = s.normal(g.p_S);
  Eigen::Vector3d t = randomUnit(rng);
  g.t_S = (t - t.dot(N) * N).normalized();
  g.length = length;
  return g;
}

/// Planar belt problem: shortest path in the plane from point a to point b around
/// circles (centre c, radius R) with orientation sigma (+1: path wraps the circle
/// counter-clockwise, i.e. the circle is on its left). Returns the path length.
struct Circle {
  Eigen::Vector2d c;
  double R;
  int sigma;
};
inline double beltLength(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const std::vector<Circle>& circles) {
  // Nodes: a (radius 0), circles..., b (radius 0). Directed tangent between node i
  // and j: unit direction u = (cos th, sin th), left normal n; n.(c_j - c_i) =
  // s_j R_j - s_i R_i (signed centre distances sigma R).
  std::vector<Circle> nodes;
  nodes.push_back({a, 0.0, 0});
  for (const auto& c : circles) nodes.push_back(c);
  nodes.push_back({b, 0.0, 0});
  double L = 0;
  std::vector<double> theta;
  for (std::size_t i = 0; i + 1 < nodes.size(); ++i) {
    const Circle& p = nodes[i];
    const Circle& q = nodes[i + 1];
    const Eigen::Vector2d d = q.c - p.c;
    const double D = d.norm();
    const double k = q.sigma * q.R - p.sigma * p.R;
    const double th = std::atan2(d.y(), d.x()) - std::asin(k / D);
    const Eigen::Vector2d u(std::cos(th), std::sin(th)), n(-u.y(), u.x());
    const Eigen::Vector2d T1 = p.c - p.sigma * p.R * n, T2 = q.c - q.sigma * q.R * n;
    L += (T2 - T1).dot(u);
    theta.push_back(th);
  }
  for (std::size_t k = 0; k < circles.size(); ++k) {
    double turn = circles[k].sigma * (theta[k + 1] - theta[k]);
    turn = std::fmod(turn, 2 * M_PI);
    if (turn < 0) turn += 2 * M_PI;
    L += circles[k].R * turn;
  }
  return L;
}

/// Weaving cylinders (the `sinew bench wrapping` scene): N cylinders of radius 1, axis z, at
/// (3i, 0, 0); over +y for even i, -y for odd i; O = (-3,0,0), I = (3N, 0, 0.6(N+1)).
inline PathProblem weavingCylinders(int N) {
  PathProblem pb;
  pb.origin_G = Eigen::Vector3d(-3, 0, 0);
  pb.insertion_G = Eigen::Vector3d(3.0 * N, 0, 0.6 * (N + 1));
  auto cyl = std::make_shared<CylinderSurface>(1.0);
  for (int i = 0; i < N; ++i) {
    Obstacle o;
    o.surface = cyl;
    o.X_GS.translation() = Eigen::Vector3d(3.0 * i, 0, 0);
    o.hint_G = Eigen::Vector3d(3.0 * i, i % 2 == 0 ? 2.0 : -2.0, 0);
    o.name = "cyl" + std::to_string(i);
    pb.obstacles.push_back(o);
  }
  return pb;
}

/// Exact length of the weaving scene (parallel cylinders unroll to a belt).
inline double weavingExactLength(const PathProblem& pb) {
  std::vector<Circle> cs;
  for (std::size_t i = 0; i < pb.obstacles.size(); ++i)
    cs.push_back({pb.obstacles[i].X_GS.translation().head<2>(), 1.0, i % 2 == 0 ? -1 : +1});
  const double Lxy = beltLength(pb.origin_G.head<2>(), pb.insertion_G.head<2>(), cs);
  const double dz = pb.insertion_G.z() - pb.origin_G.z();
  return std::hypot(Lxy, dz);
}

}  // namespace sinew::wrapping::testing
