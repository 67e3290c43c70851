// Shared Ceres driver (see ceres_run.hpp).
#include "ceres_run.hpp"

#include <chrono>
#include <cmath>
#include <memory>

namespace sinew::calibration::detail {
namespace {

class HistoryCallback final : public ceres::IterationCallback {
 public:
  HistoryCallback(std::vector<IterationRecord>* out, const long* count) : out_(out), count_(count) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    out_->push_back({s.iteration, 2.0 * s.cost, *count_, s.cumulative_time_in_seconds});
    return ceres::SOLVER_CONTINUE;
  }

 private:
  std::vector<IterationRecord>* out_;
  const long* count_;
};

}  // namespace

ceres::Solver::Summary runTrustRegion(ceres::Problem& problem, double* p, int dim, const double* lower,
                                      const double* upper, const SolveOptions& opt, const long* count,
                                      SolveResult& out) {
  if (opt.bounds)
    for (int i = 0; i < dim; ++i) {
      if (std::isfinite(lower[i])) problem.SetParameterLowerBound(p, i, lower[i]);
      if (std::isfinite(upper[i])) problem.SetParameterUpperBound(p, i, upper[i]);
    }
  ceres::Solver::Options so;
  so.minimizer_type = ceres::TRUST_REGION;
  so.trust_region_strategy_type =
      opt.algorithm == Algorithm::LevenbergMarquardt ? ceres::LEVENBERG_MARQUARDT : ceres::DOGLEG;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = opt.max_iterations;
  so.function_tolerance = opt.function_tolerance;
  so.gradient_tolerance = opt.gradient_tolerance;
  so.parameter_tolerance = opt.parameter_tolerance;
  so.num_threads = 1;
  so.logging_type = ceres::SILENT;
  so.minimizer_progress_to_stdout = false;
  std::unique_ptr<HistoryCallback> cb;
  if (opt.record_history) {
    cb = std::make_unique<HistoryCallback>(&out.history, count);
    so.callbacks.push_back(cb.get());
  }
  ceres::Solver::Summary summary;
  const auto t0 = std::chrono::steady_clock::now();
  ceres::Solve(so, &problem, &summary);
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  out.cost_initial = 2.0 * summary.initial_cost;
  out.cost = 2.0 * summary.final_cost;
  out.iterations = static_cast<int>(summary.iterations.size()) - 1;
  out.fevals = *count;
  out.hit_iteration_limit = summary.termination_type == ceres::NO_CONVERGENCE;
  out.termination = ceres::TerminationTypeToString(summary.termination_type);
  return summary;
}

}  // namespace sinew::calibration::detail
