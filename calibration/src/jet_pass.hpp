// The forward-mode Jet pass of evalResiduals (Chen2025 Eqs. 2-4), one
// instantiation per Jet size. Internal to sinew_calibration: jet_pass_small.cpp
// instantiates the sizes arm26's segments use (6, 12, 18) with GCC's inlining
// limits raised (calibration/CMakeLists.txt), jet_pass_large.cpp the rest.
#pragma once

#include <sinew/calibration/calibrate.hpp>
#include <sinew/calibration/obstacle_set.hpp>

#include <ceres/jet.h>

#include <vector>

namespace sinew::calibration::detail {

// Eq. (2)-(4) by forward-mode chain rule: one Jet pass gives dr/dp exactly.
// The path mp has its own parameter numbering; local parameter j is global[j]
// of the muscle (identity when global is null). Its moment arms [mm] are added
// into res and its Jacobian columns into jac (row-major, row stride `stride`).
template <int N>
void jetPass(const MuscleProblem& prob, const MusclePath& mp, const double* p, const std::vector<int>* global,
             int stride, double* res, double* jac) {
  using J = ceres::Jet<double, N>;
  const int dim = mp.dim;
  std::vector<J> pj(static_cast<size_t>(dim));
  for (int i = 0; i < dim; ++i) pj[static_cast<size_t>(i)] = J(p[global ? (*global)[static_cast<size_t>(i)] : i], i);
  const size_t nc = mp.coordinates.size();
  std::vector<J> r(nc);
  for (size_t n = 0; n < prob.poses.size(); ++n) {
    evalPath<J>(mp, *prob.chain, prob.poses[n], pj.data(), prob.smoothing, r.data(), nullptr);
    for (size_t k = 0; k < nc; ++k) {
      const size_t i = n * nc + k;
      res[i] += 1e3 * r[k].a;
      for (int j = 0; j < dim; ++j)
        jac[i * static_cast<size_t>(stride) + static_cast<size_t>(global ? (*global)[static_cast<size_t>(j)] : j)] +=
            1e3 * r[k].v[j];
    }
  }
}

#define SINEW_JET_PASS(N)                                                                                     \
  template void jetPass<N>(const MuscleProblem&, const MusclePath&, const double*, const std::vector<int>*, int, \
                           double*, double*)
extern SINEW_JET_PASS(6);
extern SINEW_JET_PASS(12);
extern SINEW_JET_PASS(18);
extern SINEW_JET_PASS(24);
extern SINEW_JET_PASS(30);
extern SINEW_JET_PASS(36);
extern SINEW_JET_PASS(48);
extern SINEW_JET_PASS(64);

}  // namespace sinew::calibration::detail
