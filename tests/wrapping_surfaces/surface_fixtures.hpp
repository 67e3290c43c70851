// Shapes and geodesics shared by the numeric-surface tests.
#pragma once

#include <sinew/wrapping/surfaces_shapes.hpp>

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace sinew::wrapping::testing {

/// Tight integration for derivative and closed-form checks.
inline NumericShootOptions tightOptions() {
  NumericShootOptions o;
  o.rel_tol = 1e-12;
  o.abs_tol = 1e-14;
  return o;
}

struct ShapeCase {
  std::string name;
  std::shared_ptr<const Surface> surface;
  GeodesicParams geodesic;  ///< a generic geodesic on it
};

/// Unit tangent at p on s: d projected onto the tangent plane.
inline Eigen::Vector3d tangentAt(const Surface& s, const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  const Eigen::Vector3d N = s.normal(p);
  return (d - d.dot(N) * N).normalized();
}

inline GeodesicParams makeGeodesic(const Surface& s, const Eigen::Vector3d& near,
                                   const Eigen::Vector3d& dir, double length) {
  GeodesicParams g;
  g.p_S = s.projectToSurface(near);
  g.t_S = tangentAt(s, g.p_S, dir);
  g.length = length;
  return g;
}

/// One representative geodesic per numeric shape (lengths of order of the size).
inline std::vector<ShapeCase> allShapeCases(const NumericShootOptions& o = tightOptions()) {
  std::vector<ShapeCase> c;
  auto add = [&](std::string n, std::shared_ptr<const Surface> s, Eigen::Vector3d near,
                 Eigen::Vector3d dir, double len) {
    GeodesicParams g = makeGeodesic(*s, near, dir, len);
    c.push_back({std::move(n), std::move(s), g});
  };
  add("ellipsoid", std::make_shared<EllipsoidSurface>(Eigen::Vector3d(0.5, 0.35, 0.25), o),
      {0.3, 0.2, 0.1}, {-0.2, 0.3, 0.9}, 0.9);
  add("ellipsoid_over_pole",
      std::make_shared<EllipsoidSurface>(Eigen::Vector3d(0.5, 0.35, 0.25), o), {0.45, 0.05, 0.05},
      {0.05, 0.1, 1.0}, 1.1);  // crosses the +z pole region: chart switches
  add("torus", std::make_shared<TorusSurface>(1.0, 0.3, o), {1.3, 0.1, 0.05}, {0.2, 1.0, 0.6}, 1.4);
  add("elliptic_torus", std::make_shared<EllipticTorusSurface>(1.0, Eigen::Vector2d(0.3, 0.15), o),
      {1.25, 0.2, 0.1}, {0.1, 1.0, 0.8}, 1.2);
  {
    Eigen::VectorXd coeff = Eigen::VectorXd::Zero(PolynomialPatchSurface::coefficientCount(3));
    coeff << 0.1, 0.05, -0.02, -0.3, 0.04, -0.2, 0.03, 0.01, -0.02, 0.015;
    add("patch", std::make_shared<PolynomialPatchSurface>(PatchDomain{-1, 1, -1, 1}, 3, coeff, o),
        {-0.4, -0.3, 0.5}, {1.0, 0.6, 0}, 1.0);
  }
  add("implicit_ellipsoid",
      std::make_shared<SuperellipsoidSurface>(Eigen::Vector3d(0.5, 0.35, 0.25), 2.0, o),
      {0.3, 0.2, 0.1}, {-0.2, 0.3, 0.9}, 0.9);
  add("superellipsoid", std::make_shared<SuperellipsoidSurface>(Eigen::Vector3d(0.5, 0.4, 0.3), 4.0, o),
      {0.3, 0.25, 0.15}, {-0.2, 0.5, 0.6}, 0.8);
  return c;
}

}  // namespace sinew::wrapping::testing
