// PolynomialPatchSurface: height field z = f(x, y) with a least-squares polynomial fit
// (Scholz2015 Sec. 6.2 fits a polynomial patch to a ribcage).
#include <sinew/wrapping/errors.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include <Eigen/QR>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace sinew::wrapping {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {
// Basis monomials xi^i eta^j in coefficient order and their exponents.
template <class Fn>
void forEachMonomial(int degree, Fn&& fn) {
  int k = 0;
  for (int d = 0; d <= degree; ++d)
    for (int i = d; i >= 0; --i) fn(k++, i, d - i);
}
}  // namespace

PolynomialPatchSurface::PolynomialPatchSurface(const PatchDomain& domain, int degree,
                                               const Eigen::VectorXd& coefficients,
                                               NumericShootOptions options)
    : ParametricSurface(options), domain_(domain), degree_(degree), coeffs_(coefficients) {
  if (!(domain.x_max > domain.x_min) || !(domain.y_max > domain.y_min))
    throw WrappingError("patch: domain must have x_max > x_min and y_max > y_min");
  if (degree < 0 || degree > 12)
    throw WrappingError("patch: degree must be in [0, 12], got " + std::to_string(degree));
  if (coefficients.size() != coefficientCount(degree))
    throw WrappingError("patch: degree " + std::to_string(degree) + " needs " +
                                std::to_string(coefficientCount(degree)) + " coefficients, got " +
                                std::to_string(coefficients.size()));
  if (!coefficients.allFinite()) throw WrappingError("patch: coefficients must be finite");
  xc_ = 0.5 * (domain.x_min + domain.x_max);
  yc_ = 0.5 * (domain.y_min + domain.y_max);
  hx_ = 0.5 * (domain.x_max - domain.x_min);
  hy_ = 0.5 * (domain.y_max - domain.y_min);
}

PolynomialPatchSurface PolynomialPatchSurface::fit(const PatchDomain& domain, int degree,
                                                   const Eigen::MatrixX3d& points,
                                                   double* rms_residual,
                                                   NumericShootOptions options) {
  const int n = coefficientCount(degree);
  if (points.rows() < n)
    throw WrappingError("patch fit: degree " + std::to_string(degree) + " needs at least " +
                                std::to_string(n) + " points, got " +
                                std::to_string(points.rows()));
  // Normalised coordinates as in the constructor.
  const double xc = 0.5 * (domain.x_min + domain.x_max), yc = 0.5 * (domain.y_min + domain.y_max);
  const double hx = 0.5 * (domain.x_max - domain.x_min), hy = 0.5 * (domain.y_max - domain.y_min);
  if (!(hx > 0) || !(hy > 0)) throw WrappingError("patch fit: empty domain");
  Eigen::MatrixXd A(points.rows(), n);
  for (Eigen::Index r = 0; r < points.rows(); ++r) {
    const double xi = (points(r, 0) - xc) / hx, eta = (points(r, 1) - yc) / hy;
    forEachMonomial(degree, [&](int k, int i, int j) { A(r, k) = std::pow(xi, i) * std::pow(eta, j); });
  }
  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  if (qr.rank() < n)
    throw WrappingError("patch fit: points do not determine a degree-" +
                                std::to_string(degree) + " polynomial (rank " +
                                std::to_string(qr.rank()) + " < " + std::to_string(n) + ")");
  const Eigen::VectorXd c = qr.solve(points.col(2));
  if (rms_residual != nullptr)
    *rms_residual = std::sqrt((A * c - points.col(2)).squaredNorm() / double(points.rows()));
  return PolynomialPatchSurface(domain, degree, c, options);
}

void PolynomialPatchSurface::height(double x, double y, double out[6]) const {
  const double xi = (x - xc_) / hx_, eta = (y - yc_) / hy_;
  double px[14], py[14];  // powers 0..degree
  px[0] = py[0] = 1;
  for (int i = 1; i <= degree_; ++i) {
    px[i] = px[i - 1] * xi;
    py[i] = py[i - 1] * eta;
  }
  double f = 0, fx = 0, fy = 0, fxx = 0, fxy = 0, fyy = 0;
  forEachMonomial(degree_, [&](int k, int i, int j) {
    const double c = coeffs_[k];
    f += c * px[i] * py[j];
    if (i >= 1) fx += c * i * px[i - 1] * py[j];
    if (j >= 1) fy += c * j * px[i] * py[j - 1];
    if (i >= 2) fxx += c * i * (i - 1) * px[i - 2] * py[j];
    if (i >= 1 && j >= 1) fxy += c * i * j * px[i - 1] * py[j - 1];
    if (j >= 2) fyy += c * j * (j - 1) * px[i] * py[j - 2];
  });
  out[0] = f;
  out[1] = fx / hx_;
  out[2] = fy / hy_;
  out[3] = fxx / (hx_ * hx_);
  out[4] = fxy / (hx_ * hy_);
  out[5] = fyy / (hy_ * hy_);
}

void PolynomialPatchSurface::evaluate(int, double u, double v, SurfacePointDerivs& d) const {
  double h[6];
  height(u, v, h);
  d.x = Vector3d(u, v, h[0]);
  d.xu = Vector3d(1, 0, h[1]);
  d.xv = Vector3d(0, 1, h[2]);
  d.xuu = Vector3d(0, 0, h[3]);
  d.xuv = Vector3d(0, 0, h[4]);
  d.xvv = Vector3d(0, 0, h[5]);
}

Vector2d PolynomialPatchSurface::chartCoordinates(int, const Vector3d& x_S) const {
  return {x_S[0], x_S[1]};
}

Vector3d PolynomialPatchSurface::projectToSurface(const Vector3d& p_S) const {
  // Newton on g(u, v) = |x(u, v) - p|^2 / 2 (full Hessian, Gauss-Newton fallback).
  Vector2d uv(p_S[0], p_S[1]);
  SurfacePointDerivs d;
  for (int it = 0; it < 50; ++it) {
    evaluate(0, uv[0], uv[1], d);
    const Vector3d r = d.x - p_S;
    const Vector2d grad(d.xu.dot(r), d.xv.dot(r));
    Eigen::Matrix2d H;
    H << d.xu.dot(d.xu) + r.dot(d.xuu), d.xu.dot(d.xv) + r.dot(d.xuv),
        d.xu.dot(d.xv) + r.dot(d.xuv), d.xv.dot(d.xv) + r.dot(d.xvv);
    if (H.determinant() <= 0 || H(0, 0) <= 0) {
      H << d.xu.dot(d.xu), d.xu.dot(d.xv), d.xu.dot(d.xv), d.xv.dot(d.xv);
    }
    const Vector2d step = H.ldlt().solve(grad);
    uv -= step;
    if (step.norm() < 1e-15 * (1 + uv.norm())) break;
  }
  evaluate(0, uv[0], uv[1], d);
  return d.x;
}

double PolynomialPatchSurface::signedDistance(const Vector3d& p_S) const {
  double h[6];
  height(p_S[0], p_S[1], h);
  const double dist = (p_S - projectToSurface(p_S)).norm();
  return p_S[2] >= h[0] ? dist : -dist;
}

}  // namespace sinew::wrapping
