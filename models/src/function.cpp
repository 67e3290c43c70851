// OpenSim's scalar functions of one variable (see sinew/models/function.hpp):
// Constant, LinearFunction, PolynomialFunction, PiecewiseLinearFunction and
// MultiplierFunction. The splines (SimmSpline, GCVSpline) are in
// function_splines.cpp. Rules follow OpenSim 4 (opensim-core, OpenSim/Common);
// each class below names the OpenSim class its semantics come from.
#include "osim_function.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace sinew::models {
namespace detail {

void checkDerivativeOrder(int order, const char* type) {
  if (order != 1 && order != 2) {
    throw std::invalid_argument(std::string(type) + ": derivative order must be 1 or 2, got " +
                                std::to_string(order));
  }
}

void checkKnots(const std::vector<double>& x, const std::vector<double>& y, size_t min_points, const char* type) {
  if (x.size() != y.size()) {
    throw std::invalid_argument(std::string(type) + ": x and y have " + std::to_string(x.size()) + " and " +
                                std::to_string(y.size()) + " values");
  }
  if (x.size() < min_points) {
    throw std::invalid_argument(std::string(type) + ": needs at least " + std::to_string(min_points) +
                                " points, got " + std::to_string(x.size()));
  }
  for (size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      throw std::invalid_argument(std::string(type) + ": point " + std::to_string(i) + " is not finite");
    }
    if (i > 0 && !(x[i] > x[i - 1])) {
      throw std::invalid_argument(std::string(type) + ": x must be strictly increasing (x[" + std::to_string(i) +
                                  "] = " + std::to_string(x[i]) + " after x[" + std::to_string(i - 1) +
                                  "] = " + std::to_string(x[i - 1]) + ")");
    }
  }
}

size_t knotInterval(const std::vector<double>& x, double t) {
  // Bisection on [x[lo], x[hi]] with x[0] < t < x[n-1] (callers handle the
  // ends). It stops at the first k it probes with x[k] <= t <= x[k+1], so a t
  // exactly on an interior knot lands in the same interval as OpenSim's
  // search in SimmSpline / PiecewiseLinearFunction::calcValue (matters only
  // for PiecewiseLinearFunction's slope, which jumps at knots).
  size_t lo = 0, hi = x.size();
  for (;;) {
    const size_t k = (lo + hi) / 2;
    if (k + 1 >= x.size()) return x.size() - 2;  // t on the last knot
    if (t < x[k]) {
      hi = k;
    } else if (t > x[k + 1]) {
      lo = k;
    } else {
      return k;
    }
  }
}

}  // namespace detail

namespace {

// OpenSim Constant: f = value; every derivative 0.
class ConstantFunction final : public Function {
 public:
  explicit ConstantFunction(double v) : v_(v) {}
  double value(double) const override { return v_; }
  double derivative(double, int order) const override {
    detail::checkDerivativeOrder(order, "Constant");
    return 0.0;
  }
  std::string typeName() const override { return "Constant"; }
  bool isConstant() const override { return true; }

 private:
  double v_;
};

// OpenSim LinearFunction: coefficients {slope, intercept} (LinearFunction.h
// getSlope() = coefficients[0], getIntercept() = coefficients[1]; evaluated
// by SimTK::Function::Linear as c0 x + c1).
class LinearFn final : public Function {
 public:
  LinearFn(double slope, double intercept) : a_(slope), b_(intercept) {}
  double value(double x) const override { return a_ * x + b_; }
  double derivative(double, int order) const override {
    detail::checkDerivativeOrder(order, "LinearFunction");
    return order == 1 ? a_ : 0.0;
  }
  std::string typeName() const override { return "LinearFunction"; }

 private:
  double a_, b_;
};

// OpenSim PolynomialFunction: coefficients from the highest power down,
// f = c0 x^n + c1 x^(n-1) + ... + cn (SimTK::Function::Polynomial).
class PolynomialFn final : public Function {
 public:
  explicit PolynomialFn(std::vector<double> c) : c_(std::move(c)) {
    const size_t n = c_.size();
    // d1_[i] multiplies x^(n-2-i), d2_[i] multiplies x^(n-3-i) (Horner order).
    for (size_t i = 0; i + 1 < n; ++i) d1_.push_back(c_[i] * double(n - 1 - i));
    for (size_t i = 0; i + 1 < d1_.size(); ++i) d2_.push_back(d1_[i] * double(d1_.size() - 1 - i));
  }
  double value(double x) const override { return horner(c_, x); }
  double derivative(double x, int order) const override {
    detail::checkDerivativeOrder(order, "PolynomialFunction");
    return horner(order == 1 ? d1_ : d2_, x);
  }
  std::string typeName() const override { return "PolynomialFunction"; }

 private:
  static double horner(const std::vector<double>& c, double x) {
    double s = 0.0;
    for (double ci : c) s = s * x + ci;
    return s;
  }
  std::vector<double> c_, d1_, d2_;
};

// OpenSim PiecewiseLinearFunction: straight lines between the points; outside
// [x0, xn-1] it continues the first / last segment's line (calcValue
// extrapolates with _b[0] and _b[n-1] = _b[n-2]). Slope at an interior knot:
// the segment OpenSim's bisection lands in; second derivative 0 everywhere.
class PiecewiseLinearFn final : public Function {
 public:
  PiecewiseLinearFn(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
    const size_t n = x_.size();
    b_.resize(n);
    for (size_t i = 0; i + 1 < n; ++i) b_[i] = (y_[i + 1] - y_[i]) / (x_[i + 1] - x_[i]);
    b_[n - 1] = b_[n - 2];
  }
  double value(double t) const override {
    const size_t n = x_.size();
    if (t < x_[0]) return y_[0] + (t - x_[0]) * b_[0];
    if (t > x_[n - 1]) return y_[n - 1] + (t - x_[n - 1]) * b_[n - 1];
    if (std::abs(t - x_[0]) <= detail::kRoundoff) return y_[0];
    if (std::abs(t - x_[n - 1]) <= detail::kRoundoff) return y_[n - 1];
    const size_t k = detail::knotInterval(x_, t);
    return y_[k] + (t - x_[k]) * b_[k];
  }
  double derivative(double t, int order) const override {
    detail::checkDerivativeOrder(order, "PiecewiseLinearFunction");
    if (order == 2) return 0.0;
    const size_t n = x_.size();
    if (t < x_[0] || std::abs(t - x_[0]) <= detail::kRoundoff) return b_[0];
    if (t > x_[n - 1] || std::abs(t - x_[n - 1]) <= detail::kRoundoff) return b_[n - 1];
    return b_[detail::knotInterval(x_, t)];
  }
  std::string typeName() const override { return "PiecewiseLinearFunction"; }

 private:
  std::vector<double> x_, y_, b_;
};

// OpenSim MultiplierFunction: f = scale * inner(x), derivatives likewise.
class MultiplierFn final : public Function {
 public:
  MultiplierFn(FunctionPtr inner, double scale) : inner_(std::move(inner)), s_(scale) {}
  double value(double x) const override { return s_ * inner_->value(x); }
  double derivative(double x, int order) const override {
    detail::checkDerivativeOrder(order, "MultiplierFunction");
    return s_ * inner_->derivative(x, order);
  }
  std::string typeName() const override { return "MultiplierFunction"; }
  bool isConstant() const override { return inner_->isConstant(); }

 private:
  FunctionPtr inner_;
  double s_;
};

}  // namespace

FunctionPtr makeConstant(double value) { return std::make_shared<ConstantFunction>(value); }

FunctionPtr makeLinear(double slope, double intercept) { return std::make_shared<LinearFn>(slope, intercept); }

FunctionPtr makePolynomial(std::vector<double> coefficients) {
  if (coefficients.empty()) throw std::invalid_argument("PolynomialFunction: needs at least 1 coefficient, got 0");
  for (double c : coefficients) {
    if (!std::isfinite(c)) throw std::invalid_argument("PolynomialFunction: coefficients must be finite");
  }
  return std::make_shared<PolynomialFn>(std::move(coefficients));
}

FunctionPtr makePiecewiseLinear(std::vector<double> x, std::vector<double> y) {
  detail::checkKnots(x, y, 2, "PiecewiseLinearFunction");
  return std::make_shared<PiecewiseLinearFn>(std::move(x), std::move(y));
}

FunctionPtr makeMultiplier(FunctionPtr inner, double scale) {
  if (!inner) throw std::invalid_argument("MultiplierFunction: no inner function");
  if (!std::isfinite(scale)) throw std::invalid_argument("MultiplierFunction: scale must be finite");
  return std::make_shared<MultiplierFn>(std::move(inner), scale);
}

}  // namespace sinew::models
