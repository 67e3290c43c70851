// One local least-squares solve with Ceres (see calibrate.hpp).
#include <sinew/calibration/calibrate.hpp>
#include <sinew/calibration/obstacle_set.hpp>

#include <ceres/ceres.h>
#include <ceres/dynamic_numeric_diff_cost_function.h>

#include "ceres_run.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

namespace sinew::calibration {

namespace {

bool allFinite(const double* x, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(x[i])) return false;
  return true;
}

// Exact Jacobian (Jets): one evaluation per call, counted as one function evaluation.
class AnalyticCost final : public ceres::CostFunction {
 public:
  AnalyticCost(const MuscleProblem& prob, long* count) : prob_(prob), count_(count) {
    set_num_residuals(static_cast<int>(prob.poses.size() * prob.path->coordinates.size()));
    mutable_parameter_block_sizes()->push_back(prob.path->dim);
  }
  bool Evaluate(double const* const* params, double* res, double** jac) const override {
    ++*count_;
    evalResiduals(prob_, params[0], res, jac ? jac[0] : nullptr);
    const size_t m = static_cast<size_t>(num_residuals());
    return allFinite(res, m) && (!jac || !jac[0] || allFinite(jac[0], m * static_cast<size_t>(prob_.path->dim)));
  }

 private:
  const MuscleProblem& prob_;
  long* count_;
};

// Residuals only; Ceres forms the forward-difference Jacobian (dim + 1 calls).
struct NumericFunctor {
  const MuscleProblem* prob;
  long* count;
  bool operator()(double const* const* params, double* res) const {
    ++*count;
    evalResiduals(*prob, params[0], res, nullptr);
    return allFinite(res, prob->poses.size() * prob->path->coordinates.size());
  }
};

// Anchor clearance (MuscleProblem::anchor_clearance_mm): N x clearanceCount
// residuals in a block of their own, with the exact Jacobian
// (evalClearanceResiduals) or forward differences, as the moment arms.
class ClearanceCost final : public ceres::CostFunction {
 public:
  explicit ClearanceCost(const MuscleProblem& prob, int m) : prob_(prob) {
    set_num_residuals(m);
    mutable_parameter_block_sizes()->push_back(prob.path->dim);
  }
  bool Evaluate(double const* const* params, double* res, double** jac) const override {
    evalClearanceResiduals(prob_, params[0], res, jac ? jac[0] : nullptr);
    return allFinite(res, static_cast<size_t>(num_residuals()));
  }

 private:
  const MuscleProblem& prob_;
};

struct ClearanceFunctor {
  const MuscleProblem* prob;
  bool operator()(double const* const* params, double* res) const {
    evalClearanceResiduals(*prob, params[0], res, nullptr);
    return true;
  }
};

void addClearance(ceres::Problem& problem, const MuscleProblem& prob, double* p, Gradient gradient) {
  const int m = clearanceCount(*prob.path) * static_cast<int>(prob.poses.size());
  if (prob.anchor_clearance_mm <= 0 || m == 0) return;
  if (gradient == Gradient::Analytic) {
    problem.AddResidualBlock(new ClearanceCost(prob, m), nullptr, p);
    return;
  }
  auto* c = new ceres::DynamicNumericDiffCostFunction<ClearanceFunctor, ceres::FORWARD>(new ClearanceFunctor{&prob});
  c->AddParameterBlock(prob.path->dim);
  c->SetNumResiduals(m);
  problem.AddResidualBlock(c, nullptr, p);
}

}  // namespace

const char* toString(Algorithm a) { return a == Algorithm::LevenbergMarquardt ? "levenberg-marquardt" : "dogleg"; }
const char* toString(Gradient g) { return g == Gradient::Analytic ? "analytic" : "numeric"; }

Eigen::VectorXd columnCosts(const MuscleProblem& prob, const Eigen::VectorXd& p, const Smoothing& sm) {
  Eigen::VectorXd c = (evalMomentArmsMm(prob, p, sm) - prob.target_mm).colwise().squaredNorm().transpose();
  for (Eigen::Index k = 0; k < c.size(); ++k)
    if (!std::isfinite(c[k])) c[k] = std::numeric_limits<double>::infinity();
  return c;
}

SolveResult solveFrom(const MuscleProblem& prob, const Eigen::VectorXd& p0, const SolveOptions& opt) {
  const MusclePath& mp = *prob.path;
  SolveResult out;
  out.p = p0;
  out.step_gain = prob.smoothing.step_gain;
  if (opt.bounds)
    for (int i = 0; i < mp.dim; ++i) out.p[i] = std::min(std::max(out.p[i], mp.lower[i]), mp.upper[i]);
  long count = 0;
  ceres::Problem::Options popt;
  ceres::Problem problem(popt);
  ceres::CostFunction* cost = nullptr;
  if (opt.gradient == Gradient::Analytic) {
    cost = new AnalyticCost(prob, &count);
  } else {
    auto* nd = new ceres::DynamicNumericDiffCostFunction<NumericFunctor, ceres::FORWARD>(
        new NumericFunctor{&prob, &count});
    nd->AddParameterBlock(mp.dim);
    nd->SetNumResiduals(static_cast<int>(prob.poses.size() * mp.coordinates.size()));
    cost = nd;
  }
  problem.AddResidualBlock(cost, nullptr, out.p.data());
  addClearance(problem, prob, out.p.data(), opt.gradient);
  const ceres::Solver::Summary summary =
      detail::runTrustRegion(problem, out.p.data(), mp.dim, mp.lower.data(), mp.upper.data(), opt, &count, out);
  if (summary.termination_type == ceres::FAILURE || !std::isfinite(out.cost))
    out.cost = std::numeric_limits<double>::infinity();
  Smoothing hard = prob.smoothing;
  hard.smooth = false;
  const double inf = std::numeric_limits<double>::infinity();
  out.column_cost_nonsmooth = std::isfinite(out.cost)
                                  ? columnCosts(prob, out.p, hard)
                                  : Eigen::VectorXd::Constant(static_cast<Eigen::Index>(mp.coordinates.size()), inf);
  out.cost_nonsmooth = out.column_cost_nonsmooth.sum();  // +inf if any column is
  return out;
}

}  // namespace sinew::calibration
