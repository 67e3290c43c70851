// Shared Ceres driver of the obstacle-set (solve.cpp) and NGV (ngv_fit.cpp)
// calibrations: one residual block over the whole parameter vector, box bounds,
// trust region (Levenberg-Marquardt or dogleg, Chen2025 §II-C), optional
// per-iteration history. Internal to sinew_calibration.
#pragma once

#include <sinew/calibration/calibrate.hpp>

#include <ceres/ceres.h>

namespace sinew::calibration::detail {

/// Solves `problem` (its single parameter block is `p`, size dim) with the
/// options of `opt`; bounds lower/upper (size dim, non-finite = none) apply when
/// opt.bounds. Fills out.time_s, cost_initial, cost (J = 2 x Ceres cost),
/// iterations, fevals (= *count after the solve), hit_iteration_limit,
/// termination and, if opt.record_history, out.history. Returns the summary.
ceres::Solver::Summary runTrustRegion(ceres::Problem& problem, double* p, int dim, const double* lower,
                                      const double* upper, const SolveOptions& opt, const long* count,
                                      SolveResult& out);

}  // namespace sinew::calibration::detail
