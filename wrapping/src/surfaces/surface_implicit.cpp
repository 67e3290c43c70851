// ImplicitSurface: geodesic shooting in 3D on f(x) = 0, and SuperellipsoidSurface.
//
// Why 3D instead of a local parametrisation: an implicit surface has no global chart,
// and local charts (e.g. a height field over the tangent plane) need frequent switching
// along long geodesics. In 3D the geodesic is the constrained free particle
//   x'' = -lambda grad f,   lambda = x'.H x' / |grad f|^2,
// which keeps f(x(s)) = 0 exactly in exact arithmetic. Drift is removed by critically
// damped Baumgarte stabilisation (f'' + 2 alpha f' + alpha^2 f = 0), and the end point
// is projected onto f = 0 with Newton steps (changes of the order of the tolerance).
// The Jacobi equations (Scholz2015 Eqs. 33, 46) use K = grad^T adj(H) grad / |grad|^4
// (Goldman 2005, "Curvature formulas for implicit curves and surfaces").
#include <sinew/wrapping/errors.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include "geodesic_shooting_cvode.hpp"

#include <array>
#include <cmath>
#include <stdexcept>

namespace sinew::wrapping {

using Eigen::Matrix3d;
using Eigen::Vector3d;

namespace {

Matrix3d adjugate(const Matrix3d& H) {
  Matrix3d A;
  A(0, 0) = H(1, 1) * H(2, 2) - H(1, 2) * H(2, 1);
  A(0, 1) = H(0, 2) * H(2, 1) - H(0, 1) * H(2, 2);
  A(0, 2) = H(0, 1) * H(1, 2) - H(0, 2) * H(1, 1);
  A(1, 0) = H(1, 2) * H(2, 0) - H(1, 0) * H(2, 2);
  A(1, 1) = H(0, 0) * H(2, 2) - H(0, 2) * H(2, 0);
  A(1, 2) = H(0, 2) * H(1, 0) - H(0, 0) * H(1, 2);
  A(2, 0) = H(1, 0) * H(2, 1) - H(1, 1) * H(2, 0);
  A(2, 1) = H(0, 1) * H(2, 0) - H(0, 0) * H(2, 1);
  A(2, 2) = H(0, 0) * H(1, 1) - H(0, 1) * H(1, 0);
  return A;
}

double gaussianFrom(const Vector3d& g, const Matrix3d& H) {
  const double gg = g.squaredNorm();
  return g.dot(adjugate(H) * g) / (gg * gg);
}

// y = [x, x', a, a', r, r'].
class ImplicitGeodesicOde final : public detail::OdeSystem {
 public:
  explicit ImplicitGeodesicOde(const ImplicitSurface& s) : surf_(s), alpha_(1.0 / s.lengthScale()) {}
  int size() const override { return 10; }
  bool rhs(double, const double* y, double* dy) override {
    const Vector3d x(y[0], y[1], y[2]), v(y[3], y[4], y[5]);
    const double f = surf_.value(x);
    const Vector3d g = surf_.gradient(x);
    const Matrix3d H = surf_.hessian(x);
    const double gg = g.squaredNorm();
    const double lambda = (v.dot(H * v) + 2 * alpha_ * g.dot(v) + alpha_ * alpha_ * f) / gg;
    const Vector3d acc = -lambda * g;
    const double K = gaussianFrom(g, H);
    for (int i = 0; i < 3; ++i) {
      dy[i] = v[i];
      dy[3 + i] = acc[i];
    }
    dy[6] = y[7];
    dy[7] = -K * y[6];  // Eq. (33)
    dy[8] = y[9];
    dy[9] = -K * y[8];  // Eq. (46)
    for (int i = 0; i < 10; ++i)
      if (!std::isfinite(dy[i])) return false;
    return true;
  }

 private:
  const ImplicitSurface& surf_;
  double alpha_;
};

}  // namespace

ImplicitSurface::ImplicitSurface(NumericShootOptions options) : options_(options) {
  std::string why;
  if (!options_.isValid(&why)) throw WrappingError("NumericShootOptions: " + why);
}

double ImplicitSurface::gaussianCurvature(const Vector3d& x_S) const {
  return gaussianFrom(gradient(x_S), hessian(x_S));
}

double ImplicitSurface::signedDistance(const Vector3d& p_S) const {
  const double gn = gradient(p_S).norm();
  const double f = value(p_S);
  if (!(gn > 0)) return f < 0 ? -lengthScale() : lengthScale();
  return f / gn;
}

Vector3d ImplicitSurface::projectToSurface(const Vector3d& p_S) const {
  Vector3d x = p_S;
  double f = value(x);
  for (int it = 0; it < 100 && std::abs(f) > 1e-15; ++it) {
    const Vector3d g = gradient(x);
    const double gg = g.squaredNorm();
    if (!(gg > 0)) {
      x += Vector3d::UnitX() * lengthScale() * 1e-3;  // leave a critical point
      f = value(x);
      continue;
    }
    // Damped Newton step along the gradient.
    Vector3d step = -(f / gg) * g;
    double fn = value(x + step);
    for (int k = 0; k < 30 && std::abs(fn) >= std::abs(f); ++k) {
      step *= 0.5;
      fn = value(x + step);
    }
    x += step;
    f = fn;
    if (step.norm() < 1e-16 * lengthScale()) break;
  }
  return x;
}

Vector3d ImplicitSurface::normal(const Vector3d& x_S) const { return gradient(x_S).normalized(); }

void ImplicitSurface::curvatures(const Vector3d& x_S, const Vector3d& d_S, double& kn,
                                 double& tau) const {
  const Vector3d g = gradient(x_S);
  const Matrix3d H = hessian(x_S);
  const Vector3d N = g.normalized();
  const Vector3d t = (d_S - d_S.dot(N) * N).normalized(), B = t.cross(N);
  kn = -t.dot(H * t) / g.norm();   // II(t, t) for outward N = grad / |grad|
  tau = -B.dot(H * t) / g.norm();  // II(t, B)
}

namespace {
void fillImplicitEnd(const ImplicitSurface& s, const Vector3d& x, const Vector3d& v,
                     Trihedron& tri, double& kn, double& tau, double& kn_perp) {
  const Vector3d g = s.gradient(x);
  const Matrix3d H = s.hessian(x);
  const double gn = g.norm();
  tri.x = x;
  tri.N = g / gn;
  tri.t = (v - v.dot(tri.N) * tri.N).normalized();
  tri.B = tri.t.cross(tri.N);
  kn = -tri.t.dot(H * tri.t) / gn;
  tau = -tri.B.dot(H * tri.t) / gn;
  kn_perp = -tri.B.dot(H * tri.B) / gn;
}
}  // namespace

void ImplicitSurface::shoot(const GeodesicParams& g, GeodesicEnds& out,
                            std::vector<Vector3d>* samples) const {
  const Vector3d p = projectToSurface(g.p_S);
  const Vector3d N = normal(p);
  const Vector3d t = detail::tangentStart(typeName(), g.t_S, N, g.length);
  out.length = g.length;
  fillImplicitEnd(*this, p, t, out.P, out.kn_P, out.tau_P, out.kn_perp_P);
  std::array<double, 10> y{p[0], p[1], p[2], t[0], t[1], t[2], 1.0, 0.0, 0.0, 1.0};
  if (samples != nullptr) samples->push_back(p);
  const double L = g.length;
  if (std::abs(L) > 0) {
    ImplicitGeodesicOde ode(*this);
    const detail::OdeTolerances tol = detail::toOdeTolerances(options_);
    detail::CvodeRun run(ode, 0.0, y.data(), L, tol);
    const int n_targets = samples != nullptr ? options_.sample_count - 1 : 1;
    for (int k = 1; k <= n_targets; ++k) {
      const double target = k == n_targets ? L : L * k / n_targets;
      double s = 0;
      if (run.advance(target, y.data(), s) == detail::AdvanceStatus::Failed)
        detail::throwShootingFailed(typeName(), L, run.error());
      if (samples != nullptr) samples->push_back(Vector3d(y[0], y[1], y[2]));
    }
  } else if (samples != nullptr) {
    samples->push_back(p);
  }
  const Vector3d xq = projectToSurface(Vector3d(y[0], y[1], y[2]));
  fillImplicitEnd(*this, xq, Vector3d(y[3], y[4], y[5]), out.Q, out.kn_Q, out.tau_Q,
                  out.kn_perp_Q);
  out.a = y[6];
  out.da = y[7];
  out.r = y[8];
  out.dr = y[9];
}

// --- SuperellipsoidSurface -----------------------------------------------------------

SuperellipsoidSurface::SuperellipsoidSurface(const Vector3d& radii, double exponent,
                                             NumericShootOptions options)
    : ImplicitSurface(options), radii_(radii), p_(exponent) {
  if (!(radii.minCoeff() > 0) || !radii.allFinite())
    throw WrappingError("superellipsoid: radii must be finite and > 0");
  if (!(exponent >= 2) || !std::isfinite(exponent))
    throw WrappingError("superellipsoid: exponent must be >= 2 (C2 surface), got " +
                                std::to_string(exponent));
}

double SuperellipsoidSurface::value(const Vector3d& x) const {
  double f = -1;
  for (int i = 0; i < 3; ++i) f += std::pow(std::abs(x[i] / radii_[i]), p_);
  return f;
}

Vector3d SuperellipsoidSurface::gradient(const Vector3d& x) const {
  Vector3d g;
  for (int i = 0; i < 3; ++i) {
    const double q = x[i] / radii_[i];
    g[i] = p_ * std::pow(std::abs(q), p_ - 1) * (q < 0 ? -1.0 : 1.0) / radii_[i];
  }
  return g;
}

Matrix3d SuperellipsoidSurface::hessian(const Vector3d& x) const {
  Matrix3d H = Matrix3d::Zero();
  for (int i = 0; i < 3; ++i) {
    const double q = std::abs(x[i] / radii_[i]);
    H(i, i) = p_ * (p_ - 1) * (p_ == 2.0 ? 1.0 : std::pow(q, p_ - 2)) / (radii_[i] * radii_[i]);
  }
  return H;
}

}  // namespace sinew::wrapping
