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

#include <sinew/wrapping/surfaces_numeric.hpp>

#include <cmath>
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
  /// RkTable only: reject a step whose end state is unacceptable (too close to a chart
  /// singularity); the step is halved.
  virtual bool acceptStep(const double* /*y_new*/) { return true; }
  /// RkTable only: called after each accepted step; may change y (chart switch).
  virtual void afterStep(double /*s*/, double* /*y*/) {}
};

/// Integrator used for shooting (selected by measurement, see README):
/// RkTable: our fixed-size adaptive embedded Runge-Kutta stepper driven by ARKODE's
///   Fehlberg 7(8) Butcher table (no SUNDIALS per-step overhead; chart switches at step
///   ends through OdeSystem::acceptStep / afterStep);
/// ArkodeErk: ARKODE ERKStep with the same table; CvodeAdams: CVODE Adams + fixed point.
enum class OdeMethod { RkTable, ArkodeErk, CvodeAdams };

inline OdeMethod toOdeMethod(ShootIntegrator i) {
  switch (i) {
    case ShootIntegrator::CvodeAdams: return OdeMethod::CvodeAdams;
    case ShootIntegrator::ArkodeErk: return OdeMethod::ArkodeErk;
    default: return OdeMethod::RkTable;
  }
}

struct OdeTolerances {
  double rel_tol = 1e-10;
  double abs_tol = 1e-12;
  long max_steps = 20000;
  OdeMethod method = OdeMethod::RkTable;
};

inline OdeTolerances toOdeTolerances(const NumericShootOptions& o) {
  return OdeTolerances{o.rel_tol, o.abs_tol, o.max_steps, toOdeMethod(o.integrator)};
}

/// The start direction t_S projected into the tangent plane with normal N, normalised;
/// throws GeodesicShootingError (naming `surface`) if it is not tangent or the length is
/// not finite.
inline Eigen::Vector3d tangentStart(const std::string& surface, const Eigen::Vector3d& t_S,
                                    const Eigen::Vector3d& N, double length) {
  const Eigen::Vector3d t = t_S - t_S.dot(N) * N;
  if (!(t.norm() > 1e-12) || !std::isfinite(length))
    throw GeodesicShootingError(surface +
                                ": geodesic start direction is not tangent to the surface "
                                "or the length is not finite");
  return t.normalized();
}

[[noreturn]] inline void throwShootingFailed(const std::string& surface, double length,
                                             const std::string& why) {
  throw GeodesicShootingError(surface + ": geodesic shooting (length " +
                              std::to_string(length) + ") failed: " + why);
}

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
  OdeMethod method_ = OdeMethod::RkTable;
  int n_ = 0;
  std::string error_;
  // RkTable state.
  AdvanceStatus rkAdvance(double s_target, double* y, double& s);
  OdeSystem* sys_ = nullptr;
  OdeTolerances tol_;
  double s_ = 0, s_end_ = 0, h_ = 0;
  double y_rk_[16] = {};
  long rk_steps_ = 0, rk_rhs_ = 0;
};

}  // namespace sinew::wrapping::detail
