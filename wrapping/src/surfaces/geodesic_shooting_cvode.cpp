// SUNDIALS driver for numeric geodesic shooting (see geodesic_shooting_cvode.hpp).
// SUNDIALS backends: ARKODE ERKStep (Fehlberg 7(8)) and CVODE Adams-Moulton with the
// fixed-point nonlinear solver. The default RkTable stepper is in geodesic_shooting_rk.cpp.
#include <sinew/wrapping/errors.hpp>
#include "geodesic_shooting_cvode.hpp"

#include <arkode/arkode_erkstep.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <vector>

namespace sinew::wrapping::detail {
namespace {

int rhsThunk(realtype s, N_Vector y, N_Vector dy, void* user) {
  auto* sys = static_cast<OdeSystem*>(user);
  return sys->rhs(s, N_VGetArrayPointer(y), N_VGetArrayPointer(dy)) ? 0 : 1;  // 1: recoverable
}

int rootThunk(realtype s, N_Vector y, realtype* g, void* user) {
  static_cast<OdeSystem*>(user)->roots(s, N_VGetArrayPointer(y), g);
  return 0;
}

void check(int flag, const char* what) {
  if (flag < 0) throw GeodesicShootingError(std::string("SUNDIALS setup failed in ") + what);
}

// Integrator memory for one (method, size, root count), owned by one thread.
struct Slot {
  OdeMethod method;
  int n = 0, nroots = 0;
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr;
  SUNNonlinearSolver nls = nullptr;
  bool initialised = false;

  Slot(OdeMethod m, int n_, int nroots_) : method(m), n(n_), nroots(nroots_) {
    if (SUNContext_Create(nullptr, &ctx) != 0) throw GeodesicShootingError("SUNContext_Create failed");
    y = N_VNew_Serial(n, ctx);
    if (y == nullptr) throw GeodesicShootingError("N_VNew_Serial failed");
    N_VConst(0.0, y);
  }
  ~Slot() {
    if (mem != nullptr) {
      if (method == OdeMethod::CvodeAdams)
        CVodeFree(&mem);
      else
        ERKStepFree(&mem);
    }
    if (nls != nullptr) SUNNonlinSolFree(nls);
    if (y != nullptr) N_VDestroy(y);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }
  Slot(const Slot&) = delete;
  Slot& operator=(const Slot&) = delete;

  void start(double s0) {
    if (method == OdeMethod::CvodeAdams) {
      if (!initialised) {
        mem = CVodeCreate(CV_ADAMS, ctx);
        if (mem == nullptr) throw GeodesicShootingError("CVodeCreate failed");
        check(CVodeInit(mem, rhsThunk, s0, y), "CVodeInit");
        nls = SUNNonlinSol_FixedPoint(y, 0, ctx);
        check(CVodeSetNonlinearSolver(mem, nls), "CVodeSetNonlinearSolver");
        if (nroots > 0) {
          check(CVodeRootInit(mem, nroots, rootThunk), "CVodeRootInit");
          check(CVodeSetNoInactiveRootWarn(mem), "CVodeSetNoInactiveRootWarn");
        }
      } else {
        check(CVodeReInit(mem, s0, y), "CVodeReInit");
      }
    } else {
      if (!initialised) {
        mem = ERKStepCreate(rhsThunk, s0, y, ctx);
        if (mem == nullptr) throw GeodesicShootingError("ERKStepCreate failed");
        check(ERKStepSetTableNum(mem, ARKODE_FEHLBERG_13_7_8), "ERKStepSetTableNum");
        if (nroots > 0) {
          check(ERKStepRootInit(mem, nroots, rootThunk), "ERKStepRootInit");
          check(ERKStepSetNoInactiveRootWarn(mem), "ERKStepSetNoInactiveRootWarn");
        }
      } else {
        check(ERKStepReInit(mem, rhsThunk, s0, y), "ERKStepReInit");
      }
    }
    initialised = true;
  }
};

Slot& threadSlot(OdeMethod m, int n, int nroots) {
  thread_local std::vector<std::unique_ptr<Slot>> slots;
  for (auto& s : slots)
    if (s->method == m && s->n == n && s->nroots == nroots) return *s;
  slots.push_back(std::make_unique<Slot>(m, n, nroots));
  return *slots.back();
}

}  // namespace

CvodeRun::CvodeRun(OdeSystem& sys, double s0, const double* y0, double s_end,
                   const OdeTolerances& tol)
    : method_(tol.method), n_(sys.size()) {
  if (method_ == OdeMethod::RkTable) {
    if (n_ > 16) throw GeodesicShootingError("RkTable: state too large");
    sys_ = &sys;
    tol_ = tol;
    s_ = s0;
    s_end_ = s_end;
    for (int i = 0; i < n_; ++i) y_rk_[i] = y0[i];
    return;
  }
  Slot& slot = threadSlot(tol.method, sys.size(), sys.rootCount());
  y_ = slot.y;
  double* yd = N_VGetArrayPointer(slot.y);
  for (int i = 0; i < n_; ++i) yd[i] = y0[i];
  slot.start(s0);
  mem_ = slot.mem;
  if (method_ == OdeMethod::CvodeAdams) {
    check(CVodeSetUserData(mem_, &sys), "CVodeSetUserData");
    check(CVodeSStolerances(mem_, tol.rel_tol, tol.abs_tol), "CVodeSStolerances");
    check(CVodeSetMaxNumSteps(mem_, tol.max_steps), "CVodeSetMaxNumSteps");
    check(CVodeSetStopTime(mem_, s_end), "CVodeSetStopTime");
  } else {
    check(ERKStepSetUserData(mem_, &sys), "ERKStepSetUserData");
    check(ERKStepSStolerances(mem_, tol.rel_tol, tol.abs_tol), "ERKStepSStolerances");
    check(ERKStepSetMaxNumSteps(mem_, tol.max_steps), "ERKStepSetMaxNumSteps");
    check(ERKStepSetStopTime(mem_, s_end), "ERKStepSetStopTime");
  }
}

AdvanceStatus CvodeRun::advance(double s_target, double* y, double& s) {
  if (method_ == OdeMethod::RkTable) return rkAdvance(s_target, y, s);
  auto* yv = static_cast<N_Vector>(y_);
  realtype t = 0;
  int flag = 0;
  bool root = false;
  if (method_ == OdeMethod::CvodeAdams) {
    flag = CVode(mem_, s_target, yv, &t, CV_NORMAL);
    root = flag == CV_ROOT_RETURN;
    if (flag < 0) {
      char* name = CVodeGetReturnFlagName(flag);
      error_ = std::string("CVODE failed: ") + (name != nullptr ? name : "?");
      free(name);
    }
  } else {
    flag = ERKStepEvolve(mem_, s_target, yv, &t, ARK_NORMAL);
    root = flag == ARK_ROOT_RETURN;
    if (flag < 0) {
      char* name = ERKStepGetReturnFlagName(flag);
      error_ = std::string("ARKODE ERKStep failed: ") + (name != nullptr ? name : "?");
      free(name);
    }
  }
  const double* yd = N_VGetArrayPointer(yv);
  for (int i = 0; i < n_; ++i) y[i] = yd[i];
  s = t;
  if (flag < 0) return AdvanceStatus::Failed;
  return root ? AdvanceStatus::Root : AdvanceStatus::Reached;
}

void CvodeRun::restart(double s, const double* y) {
  if (method_ == OdeMethod::RkTable) {
    s_ = s;
    for (int i = 0; i < n_; ++i) y_rk_[i] = y[i];
    return;
  }
  auto* yv = static_cast<N_Vector>(y_);
  double* yd = N_VGetArrayPointer(yv);
  for (int i = 0; i < n_; ++i) yd[i] = y[i];
  if (method_ == OdeMethod::CvodeAdams)
    check(CVodeReInit(mem_, s, yv), "CVodeReInit");
  else
    check(ERKStepReInit(mem_, rhsThunk, s, yv), "ERKStepReInit");
}

long CvodeRun::steps() const {
  long n = 0;
  if (method_ == OdeMethod::RkTable) return rk_steps_;
  if (method_ == OdeMethod::CvodeAdams)
    CVodeGetNumSteps(mem_, &n);
  else
    ERKStepGetNumSteps(mem_, &n);
  return n;
}

long CvodeRun::rhsEvaluations() const {
  long n = 0;
  if (method_ == OdeMethod::RkTable) return rk_rhs_;
  if (method_ == OdeMethod::CvodeAdams) CVodeGetNumRhsEvals(mem_, &n);
  else ERKStepGetNumRhsEvals(mem_, &n);
  return n;
}

}  // namespace sinew::wrapping::detail
