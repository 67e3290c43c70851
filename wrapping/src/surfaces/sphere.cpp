// Sphere: great-circle geodesics in closed form (Scholz2015 Sec. 3 quantities).
#include <sinew/wrapping/errors.hpp>
#include <sinew/wrapping/surface.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sinew::wrapping {

SphereSurface::SphereSurface(double radius) : radius_(radius) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw WrappingError("SphereSurface: radius must be > 0, got " + std::to_string(radius));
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

namespace sinew::wrapping {

// Scholz2015 Eqs. (64)-(73) with the sphere's exponential map instead of a chart:
// rotate the tangent by dtheta (Eq. 68), then move P along the great circle in
// direction w = ds t + dbeta B by |w| and parallel transport the tangent along it
// (its component along w turns with the circle, the other one is unchanged).
void SphereSurface::applyCorrection(GeodesicParams& g, const Eigen::Vector4d& d) const {
  const double R = radius_;
  const Eigen::Vector3d N = g.p_S / R;
  const Eigen::Vector3d B = g.t_S.cross(N);
  Eigen::Vector3d t = std::cos(d[2]) * g.t_S + std::sin(d[2]) * B;
  const Eigen::Vector3d w = d[0] * g.t_S + d[1] * B;
  const double delta = w.norm();
  Eigen::Vector3d p = g.p_S;
  if (delta > 0) {
    const Eigen::Vector3d u = w / delta;
    const double c = std::cos(delta / R), s = std::sin(delta / R);
    p = c * g.p_S + (R * s) * u;
    const double tu = t.dot(u);
    t += tu * ((c - 1.0) * u - s * N);
  }
  // Re-normalise against round-off drift over many warm-started updates.
  g.p_S = p * (R / p.norm());
  const Eigen::Vector3d Nn = g.p_S / R;
  g.t_S = (t - t.dot(Nn) * Nn).normalized();
  g.length += d[3];  // Eq. (73)
}

}  // namespace sinew::wrapping
