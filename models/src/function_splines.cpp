// OpenSim's splines (see sinew/models/function.hpp): SimmSpline (which OpenSim
// 4 also reads for <NaturalCubicSpline> and <natCubicSpline>) and GCVSpline.
// The math is derived here from the rules OpenSim documents and implements;
// no OpenSim code is copied.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "osim_function.hpp"

namespace sinew::models {
namespace {

// ---------------------------------------------------------------------------
// OpenSim SimmSpline (SimmSpline::calcCoefficients / calcValue /
// calcDerivative; Forsythe, Malcolm & Moler's cubic spline):
//  * n == 2: the straight line through the two points.
//  * n >= 3: C2 cubic spline; with sigma_i = s''(x_i)/6 the interior rows are
//      h_{i-1} sigma_{i-1} + 2 (h_{i-1} + h_i) sigma_i + h_i sigma_{i+1}
//        = D_i - D_{i-1}          (h_i = x_{i+1} - x_i, D_i = (y_{i+1}-y_i)/h_i)
//    and the end conditions make s''' on the first (last) interval equal to
//    6 times the third divided difference of the first (last) four points:
//      sigma_1 - sigma_0 = h_0 f[x0,x1,x2,x3],
//      sigma_{n-1} - sigma_{n-2} = h_{n-2} f[x_{n-4},...,x_{n-1}].
//    With n == 3 the right-hand sides are 0 (s''' = 0): the parabola through
//    the three points. (So it is not a natural spline, despite the old name;
//    it reproduces any cubic exactly when n >= 4.)
//  * Outside [x_0, x_{n-1}]: the tangent line at the end knot (f'' = 0 there).
//  * |x - x_end| <= 2e-13 evaluates as the end knot itself (y, s'(x_end),
//    s''(x_end)); so f'' jumps from s''(x_end) to 0 just outside the range.
// ---------------------------------------------------------------------------
class SimmSplineFn final : public Function {
 public:
  SimmSplineFn(std::vector<double> x, std::vector<double> y, std::string type)
      : x_(std::move(x)), y_(std::move(y)), type_(std::move(type)) {
    const size_t n = x_.size();
    b_.assign(n, 0.0);
    c_.assign(n, 0.0);
    d_.assign(n, 0.0);
    if (n == 2) {
      b_[0] = b_[1] = (y_[1] - y_[0]) / (x_[1] - x_[0]);
      return;
    }
    std::vector<double> h(n - 1), slope(n - 1);
    for (size_t i = 0; i + 1 < n; ++i) {
      h[i] = x_[i + 1] - x_[i];
      slope[i] = (y_[i + 1] - y_[i]) / h[i];
    }
    // Symmetric tridiagonal system: diag, off (off[i] couples i and i+1), rhs.
    std::vector<double> diag(n), off(n - 1), rhs(n, 0.0);
    for (size_t i = 0; i + 1 < n; ++i) off[i] = h[i];
    for (size_t i = 1; i + 1 < n; ++i) {
      diag[i] = 2.0 * (h[i - 1] + h[i]);
      rhs[i] = slope[i] - slope[i - 1];
    }
    diag[0] = -h[0];
    diag[n - 1] = -h[n - 2];
    if (n > 3) {
      // Third divided differences of the first and last four points.
      const double dd3_left =
          ((slope[2] - slope[1]) / (x_[3] - x_[1]) - (slope[1] - slope[0]) / (x_[2] - x_[0])) / (x_[3] - x_[0]);
      const double dd3_right = ((slope[n - 2] - slope[n - 3]) / (x_[n - 1] - x_[n - 3]) -
                                (slope[n - 3] - slope[n - 4]) / (x_[n - 2] - x_[n - 4])) /
                               (x_[n - 1] - x_[n - 4]);
      rhs[0] = h[0] * h[0] * dd3_left;                 // -h0 s0 + h0 s1
      rhs[n - 1] = -h[n - 2] * h[n - 2] * dd3_right;  // h s_{n-2} - h s_{n-1}
    }
    // Thomas algorithm (no pivoting, as OpenSim).
    for (size_t i = 1; i < n; ++i) {
      const double m = off[i - 1] / diag[i - 1];
      diag[i] -= m * off[i - 1];
      rhs[i] -= m * rhs[i - 1];
    }
    std::vector<double> sigma(n);
    sigma[n - 1] = rhs[n - 1] / diag[n - 1];
    for (size_t i = n - 1; i-- > 0;) sigma[i] = (rhs[i] - off[i] * sigma[i + 1]) / diag[i];
    // s(x) = y_i + b_i t + c_i t^2 + d_i t^3, t = x - x_i.
    for (size_t i = 0; i + 1 < n; ++i) {
      b_[i] = slope[i] - h[i] * (sigma[i + 1] + 2.0 * sigma[i]);
      c_[i] = 3.0 * sigma[i];
      d_[i] = (sigma[i + 1] - sigma[i]) / h[i];
    }
    b_[n - 1] = slope[n - 2] + h[n - 2] * (sigma[n - 2] + 2.0 * sigma[n - 1]);  // s'(x_{n-1})
    c_[n - 1] = 3.0 * sigma[n - 1];
    d_[n - 1] = d_[n - 2];
  }

  double value(double t) const override {
    const size_t n = x_.size();
    if (t < x_[0]) return y_[0] + (t - x_[0]) * b_[0];
    if (t > x_[n - 1]) return y_[n - 1] + (t - x_[n - 1]) * b_[n - 1];
    if (std::abs(t - x_[0]) <= detail::kRoundoff) return y_[0];
    if (std::abs(t - x_[n - 1]) <= detail::kRoundoff) return y_[n - 1];
    const size_t k = n < 3 ? 0 : detail::knotInterval(x_, t);
    const double u = t - x_[k];
    return y_[k] + u * (b_[k] + u * (c_[k] + u * d_[k]));
  }

  double derivative(double t, int order) const override {
    detail::checkDerivativeOrder(order, "SimmSpline");
    const size_t n = x_.size();
    if (t < x_[0]) return order == 1 ? b_[0] : 0.0;
    if (t > x_[n - 1]) return order == 1 ? b_[n - 1] : 0.0;
    if (std::abs(t - x_[0]) <= detail::kRoundoff) return order == 1 ? b_[0] : 2.0 * c_[0];
    if (std::abs(t - x_[n - 1]) <= detail::kRoundoff) return order == 1 ? b_[n - 1] : 2.0 * c_[n - 1];
    const size_t k = n < 3 ? 0 : detail::knotInterval(x_, t);
    const double u = t - x_[k];
    if (order == 1) return b_[k] + u * (2.0 * c_[k] + 3.0 * u * d_[k]);
    return 2.0 * c_[k] + 6.0 * u * d_[k];
  }

  std::string typeName() const override { return type_; }

 private:
  std::vector<double> x_, y_, b_, c_, d_;
  std::string type_;
};

// ---------------------------------------------------------------------------
// OpenSim GCVSpline. OpenSim 4 (GCVSpline::createSimTKFunction) ignores the
// file's <weights> and <coefficients> and refits from x, y and degree
// 2*half_order-1 with SimTK::SplineFitter: error_variance >= 0 ->
// fitFromErrorVariance (Woltring's GCVSPL, mode 3), < 0 -> fitFromGCV. With
// error_variance 0 (what OpenSim writes) GCVSPL drives the smoothing
// parameter to ~0: the result is the interpolating *natural* spline of degree
// 2m-1 (m = half_order): C^(2m-2), s^(j)(x_0) = s^(j)(x_{n-1}) = 0 for
// j = m..2m-2, and outside [x_0, x_{n-1}] (SPLDER) the polynomial of degree
// m-1 that continues it (m = 1: constant, m = 2: tangent line, m = 3: the
// osculating parabola ...). That interpolating spline is built here as
//   s(x) = sum_i c_i |u - u_i|^(2m-1) + sum_{k<m} a_k u^k,
//   sum_i c_i u_i^k = 0 (k < m),    u = (x - centre) / half_width,
// (the 1-D polyharmonic form of the natural spline), then converted to one
// Taylor polynomial per interval so evaluation is a bisection and a Horner sum.
// Smoothing (error_variance != 0) is not implemented.
// ---------------------------------------------------------------------------
class GcvSplineFn final : public Function {
 public:
  GcvSplineFn(int half_order, std::vector<double> x, const std::vector<double>& y) : x_(std::move(x)) {
    const int m = half_order, q = 2 * m - 1;
    const size_t n = x_.size(), dim = n + size_t(m);
    const double centre = 0.5 * (x_[0] + x_[n - 1]), half = 0.5 * (x_[n - 1] - x_[0]);
    std::vector<double> u(n);
    for (size_t i = 0; i < n; ++i) u[i] = (x_[i] - centre) / half;
    // Dense system [K P; P^T 0] [c; a] = [y; 0], Gaussian elimination with
    // partial pivoting (n is small: tens of points).
    std::vector<double> A(dim * dim, 0.0), rhs(dim, 0.0);
    auto at = [&](size_t r, size_t col) -> double& { return A[r * dim + col]; };
    for (size_t j = 0; j < n; ++j) {
      for (size_t i = 0; i < n; ++i) at(j, i) = std::pow(std::abs(u[j] - u[i]), q);
      double p = 1.0;
      for (int k = 0; k < m; ++k, p *= u[j]) at(j, n + size_t(k)) = at(n + size_t(k), j) = p;
      rhs[j] = y[j];
    }
    for (size_t col = 0; col < dim; ++col) {
      size_t piv = col;
      for (size_t r = col + 1; r < dim; ++r) {
        if (std::abs(at(r, col)) > std::abs(at(piv, col))) piv = r;
      }
      if (at(piv, col) == 0.0) throw std::invalid_argument("GCVSpline: singular interpolation system");
      if (piv != col) {
        for (size_t k = 0; k < dim; ++k) std::swap(at(col, k), at(piv, k));
        std::swap(rhs[col], rhs[piv]);
      }
      for (size_t r = col + 1; r < dim; ++r) {
        const double f = at(r, col) / at(col, col);
        if (f == 0.0) continue;
        for (size_t k = col; k < dim; ++k) at(r, k) -= f * at(col, k);
        rhs[r] -= f * rhs[col];
      }
    }
    std::vector<double> sol(dim);
    for (size_t r = dim; r-- > 0;) {
      double s = rhs[r];
      for (size_t k = r + 1; k < dim; ++k) s -= at(r, k) * sol[k];
      sol[r] = s / at(r, r);
    }
    // binom[j][i] = C(j, i) for j <= q.
    std::vector<std::vector<double>> binom(size_t(q) + 1, std::vector<double>(size_t(q) + 1, 0.0));
    for (int j = 0; j <= q; ++j) {
      binom[size_t(j)][0] = 1.0;
      for (int i = 1; i <= j; ++i) {
        binom[size_t(j)][size_t(i)] = binom[size_t(j) - 1][size_t(i) - 1] + binom[size_t(j) - 1][size_t(i)];
      }
    }
    // Piece p = 0: left of x_0 (base x_0); p = k + 1: [x_k, x_{k+1}] (base
    // x_k); p = n: right of x_{n-1} (base x_{n-1}). Term i is +(u-u_i)^q
    // where u >= u_i on the piece, -(u-u_i)^q otherwise.
    order_ = size_t(q) + 1;
    coef_.assign((n + 1) * order_, 0.0);
    for (size_t p = 0; p <= n; ++p) {
      const size_t base = p == 0 ? 0 : std::min(p - 1, n - 1);
      const double ub = u[base];
      double* a = &coef_[p * order_];
      for (int j = 0; j <= q; ++j) {
        double s = 0.0;
        for (size_t i = 0; i < n; ++i) {
          const bool right_of_knot = p == n || (p > 0 && i <= p - 1);  // u >= u_i on this piece
          const double sign = right_of_knot ? 1.0 : -1.0;
          s += sign * sol[i] * binom[size_t(q)][size_t(j)] * std::pow(ub - u[i], q - j);
        }
        for (int k = j; k < m; ++k) s += sol[n + size_t(k)] * binom[size_t(k)][size_t(j)] * std::pow(ub, k - j);
        a[j] = s / std::pow(half, j);  // (u - ub)^j = (x - x_base)^j / half^j
      }
      if (p == 0 || p == n) {
        for (int j = m; j <= q; ++j) a[j] = 0.0;  // natural: degree m-1 outside
      }
    }
  }

  double value(double t) const override {
    size_t p = 0;
    const double* a = piece(t, &p);
    const double u = t - x_[p];
    double s = 0.0;
    for (size_t j = order_; j-- > 0;) s = s * u + a[j];
    return s;
  }

  double derivative(double t, int order) const override {
    detail::checkDerivativeOrder(order, "GCVSpline");
    size_t p = 0;
    const double* a = piece(t, &p);
    const double u = t - x_[p];
    double s = 0.0;
    for (size_t j = order_; j-- > size_t(order);) {
      const double f = order == 1 ? double(j) : double(j) * double(j - 1);
      s = s * u + f * a[j];
    }
    return s;
  }

  std::string typeName() const override { return "GCVSpline"; }

 private:
  // Coefficients of the piece containing t; *base = index of its base knot.
  const double* piece(double t, size_t* base) const {
    const size_t n = x_.size();
    if (t < x_[0]) {
      *base = 0;
      return &coef_[0];
    }
    if (t > x_[n - 1]) {
      *base = n - 1;
      return &coef_[n * order_];
    }
    const size_t k = t >= x_[n - 1] ? n - 2 : detail::knotInterval(x_, t);
    *base = k;
    return &coef_[(k + 1) * order_];
  }

  std::vector<double> x_;
  size_t order_ = 0;
  std::vector<double> coef_;  // (n + 1) pieces x order_ Taylor coefficients
};

}  // namespace

FunctionPtr makeSimmSpline(std::vector<double> x, std::vector<double> y) {
  detail::checkKnots(x, y, 2, "SimmSpline");
  return std::make_shared<SimmSplineFn>(std::move(x), std::move(y), "SimmSpline");
}

// OpenSim 4 has no natural cubic spline: RegisterTypes_osimCommon.cpp maps
// the old class name NaturalCubicSpline (and natCubicSpline) to SimmSpline,
// which was renamed from it in 2012. So this is SimmSpline's algorithm under
// the name the file used.
FunctionPtr makeNaturalCubicSpline(std::vector<double> x, std::vector<double> y) {
  detail::checkKnots(x, y, 2, "NaturalCubicSpline");
  return std::make_shared<SimmSplineFn>(std::move(x), std::move(y), "NaturalCubicSpline");
}

FunctionPtr makeGcvSpline(int degree, std::vector<double> x, const std::vector<double>& y) {
  // GCVSPL accepts odd degrees; OpenSim's GCVSpline::setDegree limits the
  // half order (degree+1)/2 to 1..4 (linear .. heptic).
  if (degree < 1 || degree > 7 || degree % 2 == 0) {
    throw std::invalid_argument("GCVSpline: degree must be 1, 3, 5 or 7 (half_order 1..4), got " +
                                std::to_string(degree));
  }
  const int m = (degree + 1) / 2;
  detail::checkKnots(x, y, 2 * static_cast<size_t>(m), "GCVSpline");
  return std::make_shared<GcvSplineFn>(m, std::move(x), y);
}

}  // namespace sinew::models
