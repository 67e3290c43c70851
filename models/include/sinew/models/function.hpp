// Scalar functions of one variable as OpenSim's .osim files define them
// (TransformAxis functions, MovingPathPoint locations, CoordinateCouplerConstraint
// coupling functions): value and exact first and second derivatives.
// No Simbody types: the engine wraps them in SimTK::Function.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace sinew::models {

/// f(x): x is a coordinate value [rad or m]; the unit of f is whatever the
/// caller's slot means (rad, m, or a dependent coordinate's unit).
class Function {
 public:
  virtual ~Function() = default;
  /// f(x).
  virtual double value(double x) const = 0;
  /// d^order f / dx^order for order 1 or 2 (exact; 0 where the function is
  /// piecewise linear between knots). Other orders throw std::invalid_argument.
  virtual double derivative(double x, int order) const = 0;
  /// OpenSim class name it was read from ("SimmSpline", "LinearFunction", ...).
  virtual std::string typeName() const = 0;
  /// True for a Constant (and a MultiplierFunction of a Constant): f' = f'' = 0.
  virtual bool isConstant() const { return false; }
};

using FunctionPtr = std::shared_ptr<const Function>;

/// Factories (throw std::invalid_argument on inconsistent data, e.g. x not
/// strictly increasing or sizes that differ; the .osim reader turns that into
/// a ParseError naming the element).
FunctionPtr makeConstant(double value);
/// f = slope * x + intercept (OpenSim LinearFunction "coefficients slope intercept").
FunctionPtr makeLinear(double slope, double intercept);
/// OpenSim PolynomialFunction: coefficients highest power first, f = c0 x^n + ... + cn.
FunctionPtr makePolynomial(std::vector<double> coefficients);
FunctionPtr makePiecewiseLinear(std::vector<double> x, std::vector<double> y);
/// OpenSim SimmSpline (SIMM's natural cubic spline; OpenSim's end conditions).
FunctionPtr makeSimmSpline(std::vector<double> x, std::vector<double> y);
/// OpenSim NaturalCubicSpline.
FunctionPtr makeNaturalCubicSpline(std::vector<double> x, std::vector<double> y);
/// OpenSim GCVSpline of the given (odd) degree through the points, as OpenSim
/// fits it from a file's x/y (interpolating when the file gives no smoothing).
FunctionPtr makeGcvSpline(int degree, std::vector<double> x, const std::vector<double>& y);
/// f = scale * inner(x) (OpenSim MultiplierFunction).
FunctionPtr makeMultiplier(FunctionPtr inner, double scale);

/// OpenSim MultivariatePolynomialFunction f(x_0, ..., x_{n-1}): the coupling
/// function of a CoordinateCouplerConstraint with several independent
/// coordinates. Coefficients in OpenSim's order (MultivariatePolynomialFunction.h:
/// exponent tuples (e_0, ..., e_{n-1}) with sum <= order, e_0 varying slowest,
/// e_{n-1} fastest; index 0 the constant term). Value, gradient and Hessian exact.
class MultivariatePolynomial {
 public:
  /// Throws std::invalid_argument unless dimension >= 1, order >= 0 and
  /// coefficients.size() == C(dimension + order, order).
  MultivariatePolynomial(int dimension, int order, std::vector<double> coefficients);
  int dimension() const { return dimension_; }
  int order() const { return order_; }
  double value(const std::vector<double>& x) const;
  /// d f / d x_i.
  double partial(const std::vector<double>& x, int i) const;
  /// d^2 f / d x_i d x_j.
  double partial2(const std::vector<double>& x, int i, int j) const;
  /// The same polynomial times `scale` (a coupler's scale_factor).
  MultivariatePolynomial scaled(double scale) const;

 private:
  // term value of exponents `e` with exponent e[i] lowered by di, e[j] by dj
  double term(const std::vector<double>& x, size_t k, int i, int j) const;
  int dimension_ = 0, order_ = 0;
  std::vector<double> coefficients_{};
  std::vector<std::vector<int>> exponents_{};  // per coefficient
};
using MultivariatePolynomialPtr = std::shared_ptr<const MultivariatePolynomial>;

}  // namespace sinew::models
