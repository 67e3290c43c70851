// Soft functions of the smoothed obstacle-set method and their non-smooth
// counterparts, templated on the scalar (double or ceres::Jet for exact
// forward-mode derivatives).
//
// Reference: Z. Chen, T. Hu, S. Haddadin, D. W. Franklin, "Automated Muscle Path
// Calibration With Gradient-Specified Optimization Based on Moment Arm", IEEE
// Trans. Biomed. Eng. (2025), doi:10.1109/TBME.2025.3620626 ("Chen2025").
#pragma once

#include <ceres/jet.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace sinew::calibration {

template <class T>
using V3 = Eigen::Matrix<T, 3, 1>;
template <class T>
using M3 = Eigen::Matrix<T, 3, 3>;

/// Scalar part of a double or a Jet (for convergence tests and branches only).
inline double scalarOf(double x) { return x; }
template <int N>
double scalarOf(const ceres::Jet<double, N>& x) {
  return x.a;
}

/// Largest difference of values and derivative parts (fixed-point convergence).
inline double maxChange(double a, double b) { return std::abs(a - b); }
template <int N>
double maxChange(const ceres::Jet<double, N>& a, const ceres::Jet<double, N>& b) {
  double m = std::abs(a.a - b.a);
  for (int i = 0; i < N; ++i) m = std::max(m, std::abs(a.v[i] - b.v[i]) * 1e-3);  // derivatives per mm
  return m;
}

/// Settings of the soft functions. Lengths are in metres inside the path code.
struct Smoothing {
  bool smooth = true;  ///< false: the non-smooth obstacle-set method (Chen2025 Fig. 1 middle)
  /// `sinew calibrate --inside-anchors unwrap`: an anchor inside a cylinder
  /// means no wrap on that segment (straight line between the anchors as given),
  /// as OpenSim's WrapCylinder and the engine do (they skip a wrap with an end
  /// point inside). The smooth method switches the wrap off by the soft steps of
  /// the anchors' d (Eq. 7) times that of s (Eq. 9) instead of pushing them, so
  /// that the fit and the validation follow one rule. false (default, Chen2025): the anchor is
  /// pushed to the surface (Eqs. 5-7 with a hard step), which a calibrated model
  /// can exploit but no OpenSim model reproduces (measured on arm26 seed 1: BRA's
  /// calibrated cylinder, R = 119 mm, held an anchor inside at 25 of 25 validation
  /// configurations, 17.3 mm from the engine).
  bool inside_anchor_unwraps = false;
  /// Chen2025 Eq. (8): "the input can be magnified to steepen the transition".
  /// d_P (Eq. 7) and s (Eq. 9) are areas [m^2]; the gain 1e6 makes the step act on
  /// mm^2, the paper's units: |x| = 10 mm^2 is already 1 - 2e-9 of the way.
  double step_gain = 1e6;
  /// Chen2025 Eq. (14) a [m^2]: sqrt(a) = 1e-9 m bias on every norm (paper: eps in mm^2).
  double norm_a = 1e-18;
  /// Chen2025 Eq. (15) b, on a unit circle (dimensionless; paper: 0.001).
  double atan_b = 1e-3;
  /// Our soft square root of a tangent length^2 that can turn negative in the
  /// transition band of Eq. (7) [m^2] (see softSqrt): exact to c^2/(4h) for h >> c.
  double sqrt_c = 1e-12;
  /// Double-cylinder segments with Jets: derivatives of the fixed point by
  /// implicit differentiation (true) or by sweeping the Jets to convergence plus
  /// 12 sweeps (false, the earlier scheme; see obstacle_set.hpp solveTwoCylinders).
  bool implicit_fixed_point = true;
  /// Exact Jacobian of a multi-segment path segment by segment, each with a Jet
  /// of its own parameters only (the moment arm is a sum over segments,
  /// Chen2025 Eq. 3); false: one Jet of size dim(p) through the whole path.
  bool segment_jets = true;
};

/// Chen2025 Eq. (8): f(x) = 1 / (exp(-2x) + 1), written in the form that does not
/// overflow for |x| large (the Jet derivative stays finite).
template <class T>
T softStep(const T& x) {
  using std::exp;
  if (x >= T(0)) return T(1) / (exp(T(-2) * x) + T(1));
  const T e = exp(T(2) * x);
  return e / (e + T(1));
}

/// Heaviside (non-smooth) or Eq. (8) with the input magnified by `gain`.
template <class T>
T stepOf(const T& x, const Smoothing& sm) {
  if (!sm.smooth) return T(x > T(0) ? 1.0 : 0.0);
  return softStep<T>(T(sm.step_gain) * x);
}

/// Chen2025 Eq. (14): f(x) = sqrt(|x|^2 + a) - sqrt(a); the exact norm when not smooth.
template <class T, int D>
T normOf(const Eigen::Matrix<T, D, 1>& x, const Smoothing& sm) {
  using std::sqrt;
  if (!sm.smooth) return sqrt(x.squaredNorm());
  return sqrt(x.squaredNorm() + T(sm.norm_a)) - T(std::sqrt(sm.norm_a));
}

/// Chen2025 Eq. (15): soft atan2 through the half-angle formula
/// 2 atan(y / (sqrt(x^2 + y^2) + x)), with y held at -b / +b in the strip
/// -b < y < b, x < 0 where the half-angle formula divides by ~0. std::atan2 when
/// not smooth.
template <class T>
T atan2Of(const T& y, const T& x, const Smoothing& sm) {
  using std::atan;
  using std::atan2;
  using std::sqrt;
  if (!sm.smooth) return atan2(y, x);
  const T b(sm.atan_b);
  T yy = y;
  if (x < T(0) && y > -b && y < T(0)) yy = -b;
  if (x < T(0) && y >= T(0) && y < b) yy = b;
  return T(2) * atan(yy / (sqrt(x * x + yy * yy) + x));
}

/// sqrt(h) for a squared tangent length h = rho^2 - R^2. Chen2025's supplement
/// (S11, S13) is not in our transcription; in the transition band of Eq. (7) the
/// pushed point lies slightly inside the cylinder (h < 0), so we take
/// sqrt(h+ + c^2) with the smooth positive part h+ = (h + sqrt(h^2 + c^2)) / 2.
/// Non-smooth: sqrt(max(h, 0)).
template <class T>
T tangentSqrt(const T& h, const Smoothing& sm) {
  using std::sqrt;
  if (!sm.smooth) return sqrt(h > T(0) ? h : T(0));
  const T c(sm.sqrt_c);
  const T hp = T(0.5) * (h + sqrt(h * h + c * c));
  return sqrt(hp + c * c);
}

/// Smooth positive part used only as a divisor guard (see obstacle_set.hpp).
template <class T>
T positivePart(const T& x, double c) {
  using std::sqrt;
  return T(0.5) * (x + sqrt(x * x + T(c * c)));
}

}  // namespace sinew::calibration
