// RkTable backend of CvodeRun: an adaptive embedded Runge-Kutta stepper on fixed-size
// arrays, using ARKODE's Fehlberg 7(8) Butcher table (ARKodeButcherTable_LoadERK).
//
// Why: a geodesic shoot is a short integration (a few to a few tens of steps) of a
// small system (8 or 10 states). Measured on this machine, CVODE Adams spends ~1 us of
// bookkeeping per step and needs many low-order start-up steps after every (re)init;
// ARKODE ERKStep has similar per-step overhead. The same table driven by this loop
// costs only its right-hand sides (see `sinew bench wrapping-complex`).
//
// Error control as in SUNDIALS: weighted RMS norm with w_i = 1 / (rtol |y_i| + atol),
// step factor 0.9 err^(-1/(p+1)) clamped to [0.2, 5]; initial step by the
// Hairer-Norsett-Wanner heuristic (two extra right-hand sides).
#include <sinew/wrapping/errors.hpp>
#include "geodesic_shooting_cvode.hpp"

#include <arkode/arkode_butcher_erk.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sinew::wrapping::detail {
namespace {

constexpr int kMaxStages = 13;

struct Table {
  int stages = 0, order = 0, embedded_order = 0;
  double A[kMaxStages][kMaxStages] = {};
  double b[kMaxStages] = {}, d[kMaxStages] = {}, c[kMaxStages] = {};
};

const Table& fehlberg78() {
  static const Table table = [] {
    Table t;
    ARKodeButcherTable bt = ARKodeButcherTable_LoadERK(ARKODE_FEHLBERG_13_7_8);
    if (bt == nullptr || bt->stages > kMaxStages || bt->d == nullptr)
      throw GeodesicShootingError("ARKODE Fehlberg 7(8) table unavailable");
    t.stages = bt->stages;
    t.order = bt->q;
    t.embedded_order = bt->p;
    for (int i = 0; i < t.stages; ++i) {
      t.b[i] = bt->b[i];
      t.d[i] = bt->d[i];
      t.c[i] = bt->c[i];
      for (int j = 0; j < t.stages; ++j) t.A[i][j] = bt->A[i][j];
    }
    ARKodeButcherTable_Free(bt);
    return t;
  }();
  return table;
}

double wrmsNorm(const double* v, const double* y, int n, const OdeTolerances& tol) {
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double w = v[i] / (tol.rel_tol * std::abs(y[i]) + tol.abs_tol);
    sum += w * w;
  }
  return std::sqrt(sum / n);
}

}  // namespace

AdvanceStatus CvodeRun::rkAdvance(double s_target, double* y, double& s) {
  const Table& T = fehlberg78();
  const int n = n_;
  const double dir = s_end_ >= s_ ? 1.0 : -1.0;
  s_target = dir > 0 ? std::min(s_target, s_end_) : std::max(s_target, s_end_);
  double k[kMaxStages][16];
  double tmp[16], yh[16], err[16];
  const double expo = 1.0 / (std::min(T.order, T.embedded_order) + 1);

  if (h_ == 0) {
    // Initial step (Hairer, Norsett, Wanner, Solving ODEs I, Sec. II.4).
    if (!sys_->rhs(s_, y_rk_, k[0])) {
      error_ = "right-hand side not finite at the start";
      return AdvanceStatus::Failed;
    }
    ++rk_rhs_;
    const double d0 = wrmsNorm(y_rk_, y_rk_, n, tol_), d1 = wrmsNorm(k[0], y_rk_, n, tol_);
    double h0 = (d0 < 1e-5 || d1 < 1e-5) ? 1e-6 : 0.01 * d0 / d1;
    h0 = std::min(h0, std::abs(s_end_ - s_));
    for (int i = 0; i < n; ++i) tmp[i] = y_rk_[i] + dir * h0 * k[0][i];
    if (!sys_->rhs(s_ + dir * h0, tmp, k[1])) {
      h_ = h0;
    } else {
      ++rk_rhs_;
      for (int i = 0; i < n; ++i) err[i] = (k[1][i] - k[0][i]) / h0;
      const double d2 = wrmsNorm(err, y_rk_, n, tol_);
      const double m = std::max(d1, d2);
      const double h1 = m <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / m, expo);
      h_ = std::min(100 * h0, h1);
    }
  }

  while (dir * (s_target - s_) > 0) {
    if (rk_steps_ >= tol_.max_steps) {
      error_ = "too many steps (" + std::to_string(rk_steps_) + ")";
      return AdvanceStatus::Failed;
    }
    const double remaining = std::abs(s_target - s_);
    const bool clipped = h_ >= remaining * 0.999;  // this step reaches the target
    double h = clipped ? remaining : (remaining < 1.5 * h_ ? 0.5 * remaining : h_);
    const double hs = dir * h;
    bool finite = true;
    for (int st = 0; st < T.stages && finite; ++st) {
      for (int i = 0; i < n; ++i) {
        double acc = 0;
        for (int j = 0; j < st; ++j) acc += T.A[st][j] * k[j][i];
        tmp[i] = y_rk_[i] + hs * acc;
      }
      finite = sys_->rhs(s_ + T.c[st] * hs, tmp, k[st]);
      ++rk_rhs_;
    }
    double e = 2.0;
    if (finite) {
      for (int i = 0; i < n; ++i) {
        double hi = 0, lo = 0;
        for (int j = 0; j < T.stages; ++j) {
          hi += T.b[j] * k[j][i];
          lo += T.d[j] * k[j][i];
        }
        yh[i] = y_rk_[i] + hs * hi;
        err[i] = hs * (hi - lo);
      }
      e = wrmsNorm(err, y_rk_, n, tol_);
    }
    if (finite && e <= 1.0 && sys_->acceptStep(yh)) {
      s_ = clipped ? s_target : s_ + hs;
      for (int i = 0; i < n; ++i) y_rk_[i] = yh[i];
      ++rk_steps_;
      sys_->afterStep(s_, y_rk_);
      const double fac = e > 0 ? std::clamp(0.9 * std::pow(e, -expo), 0.2, 5.0) : 5.0;
      h_ = clipped ? std::max(h_, h * fac) : h * fac;  // a clipped step says little
    } else {
      if (!finite || e <= 1.0)
        h_ = 0.5 * h;  // non-finite state or chart too close to a singularity
      else
        h_ = h * std::clamp(0.9 * std::pow(e, -expo), 0.2, 1.0);
      if (h_ < 1e-14 * (std::abs(s_) + std::abs(s_end_) + 1e-300)) {
        error_ = "step size underflow";
        return AdvanceStatus::Failed;
      }
    }
  }
  for (int i = 0; i < n; ++i) y[i] = y_rk_[i];
  s = s_;
  return AdvanceStatus::Reached;
}

}  // namespace sinew::wrapping::detail
