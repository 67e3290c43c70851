// OpenSim MultivariatePolynomialFunction (OpenSim/Common/MultivariatePolynomialFunction.h:
// coefficient order of the exponent tuples) and the CoordinateCoupler's f,
// its gradient and Hessian, for one or several independent coordinates.
#include <cmath>
#include <stdexcept>
#include <string>

#include "sinew/models/model.hpp"

namespace sinew::models {

namespace {

// MultivariatePolynomial::generateCombinations: exponents of dimension `n`
// with sum <= order, the first component outermost (varies slowest).
void combinations(std::vector<int>& cur, int n, int sum, int order, std::vector<std::vector<int>>& out) {
  if (static_cast<int>(cur.size()) == n) {
    out.push_back(cur);
    return;
  }
  for (int e = 0; e <= order - sum; ++e) {
    cur.push_back(e);
    combinations(cur, n, sum + e, order, out);
    cur.pop_back();
  }
}

double binomial(int n, int k) {
  double r = 1;
  for (int i = 1; i <= k; ++i) r = r * (n - k + i) / i;
  return r;
}

}  // namespace

MultivariatePolynomial::MultivariatePolynomial(int dimension, int order, std::vector<double> coefficients)
    : dimension_(dimension), order_(order), coefficients_(std::move(coefficients)) {
  if (dimension < 1 || dimension > 12) {
    throw std::invalid_argument("MultivariatePolynomialFunction: dimension must be 1..12, got " +
                                std::to_string(dimension));
  }
  if (order < 0 || order > 20) {
    throw std::invalid_argument("MultivariatePolynomialFunction: order must be 0..20, got " + std::to_string(order));
  }
  const double want = binomial(dimension + order, order);
  if (static_cast<double>(coefficients_.size()) != want) {
    throw std::invalid_argument("MultivariatePolynomialFunction: dimension " + std::to_string(dimension) +
                                " and order " + std::to_string(order) + " need " +
                                std::to_string(static_cast<long>(want)) + " coefficients, got " +
                                std::to_string(coefficients_.size()));
  }
  std::vector<int> cur;
  combinations(cur, dimension, 0, order, exponents_);
}

// c_k * d^{[i]+[j]}/dx_i dx_j of prod x_m^{e_m} (i, j = -1: no derivative).
double MultivariatePolynomial::term(const std::vector<double>& x, size_t k, int i, int j) const {
  double v = coefficients_[k];
  if (v == 0) return 0;
  std::vector<int> e = exponents_[k];
  for (int d : {i, j}) {
    if (d < 0) continue;
    if (e[static_cast<size_t>(d)] == 0) return 0;
    v *= e[static_cast<size_t>(d)]--;
  }
  for (size_t m = 0; m < e.size(); ++m)
    for (int p = 0; p < e[m]; ++p) v *= x[m];
  return v;
}

namespace {
void checkArgs(const std::vector<double>& x, int n, int i, int j) {
  if (static_cast<int>(x.size()) != n || i >= n || j >= n) {
    throw std::invalid_argument("MultivariatePolynomialFunction of dimension " + std::to_string(n) + ": got " +
                                std::to_string(x.size()) + " arguments");
  }
}
}  // namespace

double MultivariatePolynomial::value(const std::vector<double>& x) const {
  checkArgs(x, dimension_, -1, -1);
  double s = 0;
  for (size_t k = 0; k < coefficients_.size(); ++k) s += term(x, k, -1, -1);
  return s;
}

double MultivariatePolynomial::partial(const std::vector<double>& x, int i) const {
  checkArgs(x, dimension_, i, -1);
  double s = 0;
  for (size_t k = 0; k < coefficients_.size(); ++k) s += term(x, k, i, -1);
  return s;
}

double MultivariatePolynomial::partial2(const std::vector<double>& x, int i, int j) const {
  checkArgs(x, dimension_, i, j);
  double s = 0;
  for (size_t k = 0; k < coefficients_.size(); ++k) s += term(x, k, i, j);
  return s;
}

MultivariatePolynomial MultivariatePolynomial::scaled(double scale) const {
  std::vector<double> c = coefficients_;
  for (double& v : c) v *= scale;
  return MultivariatePolynomial(dimension_, order_, std::move(c));
}

std::vector<std::string> CoordinateCoupler::independentNames() const {
  if (!independents.empty()) return independents;
  return {independent};
}

double CoordinateCoupler::value(const std::vector<double>& x) const {
  if (multivariate) return multivariate->value(x);
  if (!function || x.size() != 1) throw std::invalid_argument("CoordinateCoupler '" + name + "': expected 1 argument");
  return function->value(x[0]);
}

double CoordinateCoupler::partial(const std::vector<double>& x, int i) const {
  if (multivariate) return multivariate->partial(x, i);
  if (!function || x.size() != 1 || i != 0)
    throw std::invalid_argument("CoordinateCoupler '" + name + "': expected 1 argument");
  return function->derivative(x[0], 1);
}

double CoordinateCoupler::partial2(const std::vector<double>& x, int i, int j) const {
  if (multivariate) return multivariate->partial2(x, i, j);
  if (!function || x.size() != 1 || i != 0 || j != 0)
    throw std::invalid_argument("CoordinateCoupler '" + name + "': expected 1 argument");
  return function->derivative(x[0], 2);
}

}  // namespace sinew::models
