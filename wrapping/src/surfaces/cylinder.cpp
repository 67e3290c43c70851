// Infinite circular cylinder (axis = local z): helical geodesics in closed form.
// With phi the polar angle, e_r, e_phi, e_z the cylindrical basis and a unit
// tangent t = alpha e_phi + beta e_z:
//   helix   phi(s) = phi0 + alpha s / R,  z(s) = z0 + beta s;
//   N = e_r (outward), B = t x N = beta e_phi - alpha e_z;
//   kn = -alpha^2 / R (Scholz2015 Eq. 21), tau = -alpha beta / R (Eq. 20, sign
//   fixed by dN/ds = -kn t - tau B, Eq. 23), kn along B = -beta^2 / R;
//   K = 0, so the Jacobi fields (Eqs. 33, 46) are a = 1, r = s.
#include <sinew/wrapping/errors.hpp>
#include <sinew/wrapping/surface.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sinew::wrapping {

CylinderSurface::CylinderSurface(double radius) : radius_(radius) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw WrappingError("CylinderSurface: radius must be > 0, got " + std::to_string(radius));
}

void CylinderSurface::shoot(const GeodesicParams& g, GeodesicEnds& out,
                            std::vector<Eigen::Vector3d>* samples) const {
  const double R = radius_;
  const double s = g.length;
  const Eigen::Vector3d& p = g.p_S;
  const Eigen::Vector3d& t = g.t_S;
  // Cylindrical basis at P (p is on the surface: |p_xy| = R).
  const double ix = 1.0 / std::sqrt(p.x() * p.x() + p.y() * p.y());
  const Eigen::Vector3d er(p.x() * ix, p.y() * ix, 0.0);
  const Eigen::Vector3d ephi(-er.y(), er.x(), 0.0);
  const double alpha = t.dot(ephi), beta = t.z();
  const double dphi = alpha * s / R;
  const double c = std::cos(dphi), sn = std::sin(dphi);
  const Eigen::Vector3d er_Q = c * er + sn * ephi;
  const Eigen::Vector3d ephi_Q = c * ephi - sn * er;

  out.P.x = p;
  out.P.N = er;
  out.P.t = t;
  out.P.B = beta * ephi - alpha * Eigen::Vector3d::UnitZ();
  out.Q.x = R * er_Q + Eigen::Vector3d(0, 0, p.z() + beta * s);
  out.Q.N = er_Q;
  out.Q.t = alpha * ephi_Q + Eigen::Vector3d(0, 0, beta);
  out.Q.B = beta * ephi_Q - alpha * Eigen::Vector3d::UnitZ();
  out.length = s;
  out.kn_P = out.kn_Q = -alpha * alpha / R;
  out.tau_P = out.tau_Q = -alpha * beta / R;
  out.kn_perp_P = out.kn_perp_Q = -beta * beta / R;
  out.a = 1;
  out.da = 0;
  out.r = s;
  out.dr = 1;
  if (samples) {
    constexpr int kN = 16;
    for (int k = 0; k <= kN; ++k) {
      const double sk = s * k / kN;
      const double ph = alpha * sk / R;
      samples->push_back(R * (std::cos(ph) * er + std::sin(ph) * ephi) +
                         Eigen::Vector3d(0, 0, p.z() + beta * sk));
    }
  }
}

double CylinderSurface::signedDistance(const Eigen::Vector3d& p_S) const {
  return std::sqrt(p_S.x() * p_S.x() + p_S.y() * p_S.y()) - radius_;
}

Eigen::Vector3d CylinderSurface::projectToSurface(const Eigen::Vector3d& p_S) const {
  const double n = std::sqrt(p_S.x() * p_S.x() + p_S.y() * p_S.y());
  if (n < 1e-300) return Eigen::Vector3d(radius_, 0, p_S.z());
  return Eigen::Vector3d(p_S.x() * radius_ / n, p_S.y() * radius_ / n, p_S.z());
}

Eigen::Vector3d CylinderSurface::normal(const Eigen::Vector3d& x_S) const {
  const double n = std::sqrt(x_S.x() * x_S.x() + x_S.y() * x_S.y());
  return Eigen::Vector3d(x_S.x() / n, x_S.y() / n, 0.0);
}

void CylinderSurface::curvatures(const Eigen::Vector3d& x_S, const Eigen::Vector3d& d_S, double& kn,
                                 double& tau) const {
  const Eigen::Vector3d er = normal(x_S);
  const double alpha = d_S.dot(Eigen::Vector3d(-er.y(), er.x(), 0.0)), beta = d_S.z();
  kn = -alpha * alpha / radius_;
  tau = -alpha * beta / radius_;
}

double CylinderSurface::minDistanceOnSegment(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S,
                                             double& lambda) const {
  const Eigen::Vector2d a = a_S.head<2>(), d = (b_S - a_S).head<2>();
  const double dd = d.squaredNorm();
  lambda = dd > 1e-300 ? std::clamp(-a.dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a + lambda * d).norm() - radius_;
}

}  // namespace sinew::wrapping

namespace sinew::wrapping {

// Scholz2015 Eqs. (64)-(73) in the cylinder's developable chart (R phi, z), where
// E = G = 1 after scaling, F = 0 and geodesics are straight lines: Eq. (67) then
// moves P exactly along geodesics, and the tangent components (alpha, beta) are
// constant under parallel transport, so Eqs. (69)-(72) reduce to keeping them.
void CylinderSurface::applyCorrection(GeodesicParams& g, const Eigen::Vector4d& d) const {
  const double R = radius_;
  const Eigen::Vector3d& p = g.p_S;
  const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
  const Eigen::Vector3d er(p.x() / rho, p.y() / rho, 0.0);
  const Eigen::Vector3d ephi(-er.y(), er.x(), 0.0);
  double alpha = g.t_S.dot(ephi), beta = g.t_S.z();
  const double n = std::sqrt(alpha * alpha + beta * beta);
  alpha /= n;
  beta /= n;
  // B = beta e_phi - alpha e_z in chart components (beta, -alpha).
  const double dphi = (d[0] * alpha + d[1] * beta) / R;  // Eq. (67)
  const double dz = d[0] * beta - d[1] * alpha;
  const double c = std::cos(d[2]), s = std::sin(d[2]);  // Eq. (68)
  const double a1 = c * alpha + s * beta, b1 = c * beta - s * alpha;
  const double phi = std::atan2(p.y(), p.x()) + dphi;
  const Eigen::Vector3d er1(std::cos(phi), std::sin(phi), 0.0);
  g.p_S = Eigen::Vector3d(R * er1.x(), R * er1.y(), p.z() + dz);
  g.t_S = a1 * Eigen::Vector3d(-er1.y(), er1.x(), 0.0) + Eigen::Vector3d(0, 0, b1);
  g.length += d[3];  // Eq. (73)
}

}  // namespace sinew::wrapping
