// Sphere: great-circle geodesics in closed form (Scholz2015 Sec. 3 quantities).
#include <sinew/wrapping/surface.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sinew::wrapping {

SphereSurface::SphereSurface(double radius) : radius_(radius) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw std::invalid_argument("SphereSurface: radius must be > 0, got " + std::to_string(radius));
}

void SphereSurface::shoot(const GeodesicParams& g, GeodesicEnds& out,
                          std::vector<Eigen::Vector3d>* samples) const {
  const double R = radius_;
  const double s = g.length;
  const Eigen::Vector3d& p = g.p_S;
  const Eigen::Vector3d& t = g.t_S;
  const Eigen::Vector3d N_P = p / R;
  const Eigen::Vector3d B = t.cross(N_P);  // constant along a great circle
  const double c = std::cos(s / R), sn = std::sin(s / R);
  out.P.x = p;
  out.P.t = t;
  out.P.N = N_P;
  out.P.B = B;
  out.Q.x = c * p + (R * sn) * t;
  out.Q.N = out.Q.x / R;
  out.Q.t = c * t - sn * N_P;
  out.Q.B = B;
  out.length = s;
  out.kn_P = out.kn_Q = out.kn_perp_P = out.kn_perp_Q = -1.0 / R;  // outward normal
  out.tau_P = out.tau_Q = 0;
  // Jacobi fields with K = 1/R^2 (Scholz2015 Eqs. 33, 46).
  out.a = c;
  out.da = -sn / R;
  out.r = R * sn;
  out.dr = c;
  if (samples) {
    constexpr int kN = 16;
    for (int k = 0; k <= kN; ++k) {
      const double sk = s * k / kN;
      samples->push_back(std::cos(sk / R) * p + (R * std::sin(sk / R)) * t);
    }
  }
}

double SphereSurface::signedDistance(const Eigen::Vector3d& p_S) const { return p_S.norm() - radius_; }

Eigen::Vector3d SphereSurface::projectToSurface(const Eigen::Vector3d& p_S) const {
  const double n = p_S.norm();
  if (n < 1e-300) return Eigen::Vector3d(radius_, 0, 0);
  return p_S * (radius_ / n);
}

Eigen::Vector3d SphereSurface::normal(const Eigen::Vector3d& x_S) const { return x_S.normalized(); }

void SphereSurface::curvatures(const Eigen::Vector3d&, const Eigen::Vector3d&, double& kn,
                               double& tau) const {
  kn = -1.0 / radius_;
  tau = 0;
}

double SphereSurface::minDistanceOnSegment(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S,
                                           double& lambda) const {
  const Eigen::Vector3d d = b_S - a_S;
  const double dd = d.squaredNorm();
  lambda = dd > 0 ? std::clamp(-a_S.dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a_S + lambda * d).norm() - radius_;
}

}  // namespace sinew::wrapping
