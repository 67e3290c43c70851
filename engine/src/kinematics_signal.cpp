// Signal-processing building blocks of OpenSim's motion preprocessing:
// reflection padding (Signal::Pad), 3rd-order Butterworth forward–backward
// (Signal::LowpassIIR) and the interpolating quintic GCV spline (GCVSpline).
#include <algorithm>
#include <cmath>
#include <sstream>

#include <SimTKcommon.h>
#include <simmath/internal/GCVSPLUtil.h>

#include "sinew/engine/kinematics.hpp"

namespace sinew::engine {

std::vector<double> padByReflection(const std::vector<double>& x, int pad) {
  const int n = static_cast<int>(x.size());
  if (pad < 0 || (pad > 0 && pad > n - 1)) {
    std::ostringstream msg;
    msg << "padByReflection: pad size " << pad << " must be in [0, " << n - 1 << "] for " << n
        << " samples";
    throw KinematicsError(msg.str());
  }
  std::vector<double> s(n + 2 * pad);
  for (int i = 0; i < pad; ++i) s[i] = 2.0 * x[0] - x[pad - i];                   // prepend: point reflection about x_0
  for (int i = 0; i < n; ++i) s[pad + i] = x[i];
  for (int k = 0; k < pad; ++k) s[pad + n + k] = 2.0 * x[n - 1] - x[n - 2 - k];  // append: about x_{n-1}
  return s;
}

ButterworthCoefficients butterworth3Coefficients(double dt, double cutoff_hz) {
  const double fs = 1.0 / dt;
  const double fc = (cutoff_hz >= 0.5 * fs) ? 0.49 * fs : cutoff_hz;  // OpenSim's Nyquist guard
  // Pre-warped analogue cutoff: ω_a = tan(ω_c T / 2), ω_c = 2π f_c
  const double wa = std::tan(2.0 * SimTK::Pi * fc * dt / 2.0);
  const double wa2 = wa * wa, wa3 = wa2 * wa;
  // Bilinear transform s = (1/ω_a)(1 − z⁻¹)/(1 + z⁻¹) of 1/((s + 1)(s² + s + 1))
  const double denom = (wa + 1.0) * (wa2 + wa + 1.0);
  ButterworthCoefficients c;
  c.b = {wa3 / denom, 3.0 * wa3 / denom, 3.0 * wa3 / denom, wa3 / denom};
  c.a = {1.0, (3.0 * wa3 + 2.0 * wa2 - 2.0 * wa - 3.0) / denom,
         (3.0 * wa3 - 2.0 * wa2 - 2.0 * wa + 3.0) / denom, (wa - 1.0) * (wa2 - wa + 1.0) / denom};
  return c;
}

namespace {
// One causal pass; y_0..y_2 copied from x (OpenSim fills the first terms unfiltered).
std::vector<double> filterPass(const ButterworthCoefficients& c, const std::vector<double>& x) {
  const size_t n = x.size();
  std::vector<double> y(n);
  for (size_t i = 0; i < 3; ++i) y[i] = x[i];
  for (size_t i = 3; i < n; ++i)
    y[i] = c.b[0] * x[i] + c.b[1] * x[i - 1] + c.b[2] * x[i - 2] + c.b[3] * x[i - 3] -
           c.a[1] * y[i - 1] - c.a[2] * y[i - 2] - c.a[3] * y[i - 3];
  return y;
}
}  // namespace

std::vector<double> lowpassButterworth3(const std::vector<double>& x, double dt, double cutoff_hz) {
  if (x.size() < 4) throw KinematicsError("lowpassButterworth3: needs at least 4 samples");
  if (!(dt > 0) || !(cutoff_hz > 0))
    throw KinematicsError("lowpassButterworth3: time step and cutoff must be positive");
  const ButterworthCoefficients c = butterworth3Coefficients(dt, cutoff_hz);
  std::vector<double> y = filterPass(c, x);  // forwards
  std::vector<double> r(y.rbegin(), y.rend());
  y = filterPass(c, r);                      // backwards (on the reversed signal)
  return std::vector<double>(y.rbegin(), y.rend());
}

// ---------------------------------------------------------------------------
struct QuinticSpline::Impl {
  SimTK::Vector x, coeff;
};

namespace {
constexpr int kDegree = 5;
}

QuinticSpline::QuinticSpline(const std::vector<double>& t, const std::vector<double>& y,
                             const std::string& what) {
  const int n = static_cast<int>(t.size());
  if (n < kDegree + 1 || y.size() != t.size()) {
    std::ostringstream msg;
    msg << what << ": a quintic spline needs at least " << kDegree + 1
        << " samples with one value each, got " << n << " times and " << y.size() << " values";
    throw KinematicsError(msg.str());
  }
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(y[i])) {
      std::ostringstream msg;
      msg << what << ": sample " << i << " is not finite (t = " << t[i] << ", value = " << y[i]
          << ")";
      throw KinematicsError(msg.str());
    }
    if (i > 0 && !(t[i] > t[i - 1])) {
      std::ostringstream msg;
      msg << what << ": times must increase strictly, got t[" << i - 1 << "] = " << t[i - 1]
          << " and t[" << i << "] = " << t[i];
      throw KinematicsError(msg.str());
    }
  }
  auto impl = std::make_shared<Impl>();
  impl->x.resize(n);
  SimTK::Vector yv(n);
  for (int i = 0; i < n; ++i) {
    impl->x[i] = t[i];
    yv[i] = y[i];
  }
  // GCVSPL mode 1 with smoothing parameter p = 0: the interpolating natural spline, the
  // same direct solve OpenSim's gcvspl() takes for error variance 0 (mode 3 with variance 0
  // reaches the same spline through a search over p, ~14x slower).
  SimTK::Vector wk;
  int ier = 0;
  SimTK::GCVSPLUtil::gcvspl(impl->x, yv, SimTK::Vector(n, 1.0), 1.0, kDegree, 1, 0.0, impl->coeff,
                            wk, ier);
  if (ier != 0) throw KinematicsError(what + ": GCVSPL failed (error " + std::to_string(ier) + ")");
  impl_ = std::move(impl);
}

double QuinticSpline::eval(double t, int order) const {
  const SimTK::Vector& x = impl_->x;
  const double t0 = x[0], t1 = x[x.size() - 1];
  const double tol = 1e-12 * std::max(1.0, std::abs(t1 - t0));
  if (!(t >= t0 - tol && t <= t1 + tol)) {
    std::ostringstream msg;
    msg << "spline evaluated at t = " << t << " outside its range [" << t0 << ", " << t1 << "]";
    throw KinematicsError(msg.str());
  }
  if (order > kDegree) return 0.0;
  return SimTK::GCVSPLUtil::splder(order, kDegree, std::clamp(t, t0, t1), x, impl_->coeff);
}

double QuinticSpline::startTime() const { return impl_->x[0]; }
double QuinticSpline::endTime() const { return impl_->x[impl_->x.size() - 1]; }

}  // namespace sinew::engine
