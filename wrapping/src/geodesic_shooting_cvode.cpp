// CVODE driver for numeric geodesic shooting (see geodesic_shooting_cvode.hpp).
#include "geodesic_shooting_cvode.hpp"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <cmath>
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

// CVODE memory for one (size, root count) pair, owned by one thread.
struct CvodeSlot {
  int n = 0, nroots = 0;
  SUNContext ctx = nullptr;
  void* mem = nullptr;
  N_Vector y = nullptr;
  SUNNonlinearSolver nls = nullptr;
  bool initialised = false;

  CvodeSlot(int n_, int nroots_) : n(n_), nroots(nroots_) {
    if (SUNContext_Create(nullptr, &ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
    y = N_VNew_Serial(n, ctx);
    mem = CVodeCreate(CV_ADAMS, ctx);
    if (y == nullptr || mem == nullptr) throw std::runtime_error("CVODE allocation failed");
  }
  ~CvodeSlot() {
    if (mem != nullptr) CVodeFree(&mem);
    if (nls != nullptr) SUNNonlinSolFree(nls);
    if (y != nullptr) N_VDestroy(y);
    if (ctx != nullptr) SUNContext_Free(&ctx);
  }
  CvodeSlot(const CvodeSlot&) = delete;
  CvodeSlot& operator=(const CvodeSlot&) = delete;
};

CvodeSlot& threadSlot(int n, int nroots) {
  thread_local std::vector<std::unique_ptr<CvodeSlot>> slots;
  for (auto& s : slots)
    if (s->n == n && s->nroots == nroots) return *s;
  slots.push_back(std::make_unique<CvodeSlot>(n, nroots));
  return *slots.back();
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("CVODE setup failed in ") + what);
}

}  // namespace

CvodeRun::CvodeRun(OdeSystem& sys, double s0, const double* y0, double s_end,
                   const OdeTolerances& tol)
    : n_(sys.size()) {
  CvodeSlot& slot = threadSlot(sys.size(), sys.rootCount());
  mem_ = slot.mem;
  y_ = slot.y;
  double* yd = N_VGetArrayPointer(slot.y);
  for (int i = 0; i < n_; ++i) yd[i] = y0[i];
  if (!slot.initialised) {
    check(CVodeInit(slot.mem, rhsThunk, s0, slot.y), "CVodeInit");
    slot.nls = SUNNonlinSol_FixedPoint(slot.y, 0, slot.ctx);
    check(CVodeSetNonlinearSolver(slot.mem, slot.nls), "CVodeSetNonlinearSolver");
    if (slot.nroots > 0) check(CVodeRootInit(slot.mem, slot.nroots, rootThunk), "CVodeRootInit");
    slot.initialised = true;
  } else {
    check(CVodeReInit(slot.mem, s0, slot.y), "CVodeReInit");
  }
  check(CVodeSetUserData(slot.mem, &sys), "CVodeSetUserData");
  check(CVodeSStolerances(slot.mem, tol.rel_tol, tol.abs_tol), "CVodeSStolerances");
  check(CVodeSetMaxNumSteps(slot.mem, tol.max_steps), "CVodeSetMaxNumSteps");
  check(CVodeSetStopTime(slot.mem, s_end), "CVodeSetStopTime");
  if (slot.nroots > 0) {
    // Roots are detected in the direction of integration only once per crossing.
    check(CVodeSetNoInactiveRootWarn(slot.mem), "CVodeSetNoInactiveRootWarn");
  }
}

AdvanceStatus CvodeRun::advance(double s_target, double* y, double& s) {
  auto* yv = static_cast<N_Vector>(y_);
  realtype t = 0;
  const int flag = CVode(mem_, s_target, yv, &t, CV_NORMAL);
  const double* yd = N_VGetArrayPointer(yv);
  for (int i = 0; i < n_; ++i) y[i] = yd[i];
  s = t;
  if (flag == CV_ROOT_RETURN) return AdvanceStatus::Root;
  if (flag >= 0) return AdvanceStatus::Reached;
  error_ = std::string("CVODE failed: ") + CVodeGetReturnFlagName(flag);
  return AdvanceStatus::Failed;
}

void CvodeRun::restart(double s, const double* y) {
  auto* yv = static_cast<N_Vector>(y_);
  double* yd = N_VGetArrayPointer(yv);
  for (int i = 0; i < n_; ++i) yd[i] = y[i];
  check(CVodeReInit(mem_, s, yv), "CVodeReInit");
}

long CvodeRun::steps() const {
  long n = 0;
  CVodeGetNumSteps(mem_, &n);
  return n;
}

long CvodeRun::rhsEvaluations() const {
  long n = 0;
  CVodeGetNumRhsEvals(mem_, &n);
  return n;
}

}  // namespace sinew::wrapping::detail
