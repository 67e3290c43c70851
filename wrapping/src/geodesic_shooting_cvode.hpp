// Private CVODE driver shared by all numerically shot surfaces (ParametricSurface,
// ImplicitSurface). Not installed; included only by wrapping/src/*.cpp.
//
// Design: one CVODE instance per (state size, number of root functions) per thread,
// created lazily and kept in a thread_local cache. The surface-specific equations are
// passed per shoot through an OdeSystem* (CVODE user data), so a surface object is
// immutable and may be shared by any number of threads.
//
// Integrator choice: CVODE Adams-Moulton (CV_ADAMS) with the fixed-point nonlinear
// solver. The geodesic + Jacobi system (Scholz2015 Eqs. 2-3, 33, 46) is smooth and
// non-stiff; Adams reaches tolerances 1e-10 with roughly one right-hand side per step
// at orders 8-12, which is what made it faster than BDF in our measurement (see
// README / `sinew bench wrapping-complex`).
#pragma once

#include <string>

namespace sinew::wrapping::detail {

/// First-order ODE y' = f(s, y) with optional root functions (used for chart switches).
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  virtual int size() const = 0;
  virtual int rootCount() const { return 0; }
  /// Right-hand side; return false if y is outside the domain (CVODE retries smaller).
  virtual bool rhs(double s, const double* y, double* dy) = 0;
  virtual void roots(double /*s*/, const double* /*y*/, double* /*g*/) {}
};

struct OdeTolerances {
  double rel_tol = 1e-10;
  double abs_tol = 1e-12;
  long max_steps = 20000;
};

/// Outcome of one call to CvodeRun::advance.
enum class AdvanceStatus { Reached, Root, Failed };

/// One integration from s0; wraps the thread's cached CVODE memory.
class CvodeRun {
 public:
  CvodeRun(OdeSystem& sys, double s0, const double* y0, double s_end, const OdeTolerances& tol);
  /// Integrate towards s_target (never past s_end); writes y(s) and s.
  AdvanceStatus advance(double s_target, double* y, double& s);
  /// Restart from (s, y) after the state was changed discontinuously (chart switch).
  void restart(double s, const double* y);
  long steps() const;
  long rhsEvaluations() const;
  const std::string& error() const { return error_; }

 private:
  void* mem_ = nullptr;
  void* y_ = nullptr;  // N_Vector
  int n_ = 0;
  std::string error_;
};

}  // namespace sinew::wrapping::detail
