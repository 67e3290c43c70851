// Millard 2012 curves as quintic Bézier corners (see millard2012.hpp for the
// references). The knots and slopes follow opensim-core
// SmoothSegmentedFunctionFactory.cpp; the code is Sinew's own.
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "sinew/muscles/millard2012.hpp"

namespace sinew::muscles {
namespace {

constexpr double kSqrtEps = 1.4901161193847656e-08;  // SimTK::SqrtEps

std::string num(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

// "<curve> <property>: expected <what>, got <v>"
std::string bad(const char* curve, const char* prop, const std::string& expected, double v) {
  return std::string(curve) + " " + prop + ": expected " + expected + ", got " + num(v);
}

bool in01(double v) { return v >= 0 && v <= 1; }

}  // namespace

double scaleCurviness(double curviness) { return 0.1 + 0.8 * curviness; }

std::string checkCurveParams(const MillardCurveParams& c) {
  for (double v : {c.active_force_length.min_norm_active_fiber_length, c.active_force_length.transition_norm_fiber_length,
                   c.active_force_length.max_norm_active_fiber_length, c.active_force_length.shallow_ascending_slope,
                   c.active_force_length.minimum_value, c.force_velocity.concentric_slope_at_vmax,
                   c.force_velocity.concentric_slope_near_vmax, c.force_velocity.isometric_slope,
                   c.force_velocity.eccentric_slope_at_vmax, c.force_velocity.eccentric_slope_near_vmax,
                   c.force_velocity.max_eccentric_velocity_force_multiplier, c.force_velocity.concentric_curviness,
                   c.force_velocity.eccentric_curviness, c.fiber_force_length.strain_at_zero_force,
                   c.fiber_force_length.strain_at_one_norm_force, c.fiber_force_length.stiffness_at_low_force,
                   c.fiber_force_length.stiffness_at_one_norm_force, c.fiber_force_length.curviness,
                   c.tendon_force_length.strain_at_one_norm_force, c.tendon_force_length.stiffness_at_one_norm_force,
                   c.tendon_force_length.norm_force_at_toe_end, c.tendon_force_length.curviness})
    if (!std::isfinite(v)) return "curve property: expected finite numbers, got " + num(v);

  // createFiberActiveForceLengthCurve: 0 <= x0 < x1 < x2 = 1 < x3 (gaps > sqrt(eps)),
  // minimum >= 0, 0 <= shallow slope < (1 - minimum) / (1 - x1).
  const ActiveForceLengthCurveParams& a = c.active_force_length;
  const char* A = "ActiveForceLengthCurve";
  if (!(a.min_norm_active_fiber_length >= 0))
    return bad(A, "min_norm_active_fiber_length", ">= 0", a.min_norm_active_fiber_length);
  if (!(a.transition_norm_fiber_length > a.min_norm_active_fiber_length + kSqrtEps))
    return bad(A, "transition_norm_fiber_length", "> min_norm_active_fiber_length (" +
               num(a.min_norm_active_fiber_length) + ")", a.transition_norm_fiber_length);
  if (!(1.0 > a.transition_norm_fiber_length + kSqrtEps))
    return bad(A, "transition_norm_fiber_length", "< 1", a.transition_norm_fiber_length);
  if (!(a.max_norm_active_fiber_length > 1.0 + kSqrtEps))
    return bad(A, "max_norm_active_fiber_length", "> 1", a.max_norm_active_fiber_length);
  if (!(a.minimum_value >= 0)) return bad(A, "minimum_value", ">= 0", a.minimum_value);
  const double slope_max = (1 - a.minimum_value) / (1 - a.transition_norm_fiber_length);
  if (!(a.shallow_ascending_slope >= 0 && a.shallow_ascending_slope < slope_max))
    return bad(A, "shallow_ascending_slope", "in [0, " + num(slope_max) + ")", a.shallow_ascending_slope);

  // createFiberForceVelocityCurve (+ Millard's slopes near v_max >= sqrt(eps)).
  const ForceVelocityCurveParams& v = c.force_velocity;
  const char* V = "ForceVelocityCurve";
  const double fmax = v.max_eccentric_velocity_force_multiplier;
  if (!(fmax > 1)) return bad(V, "max_eccentric_velocity_force_multiplier", "> 1", fmax);
  if (!(v.concentric_slope_at_vmax >= 0 && v.concentric_slope_at_vmax < 1))
    return bad(V, "concentric_slope_at_vmax", "in [0, 1)", v.concentric_slope_at_vmax);
  if (!(v.concentric_slope_near_vmax > v.concentric_slope_at_vmax && v.concentric_slope_near_vmax <= 1 &&
        v.concentric_slope_near_vmax >= kSqrtEps))
    return bad(V, "concentric_slope_near_vmax", "in (concentric_slope_at_vmax, 1]", v.concentric_slope_near_vmax);
  if (!(v.isometric_slope > 1)) return bad(V, "isometric_slope", "> 1", v.isometric_slope);
  if (!(v.eccentric_slope_at_vmax >= 0 && v.eccentric_slope_at_vmax < fmax - 1))
    return bad(V, "eccentric_slope_at_vmax", "in [0, " + num(fmax - 1) + ")", v.eccentric_slope_at_vmax);
  if (!(v.eccentric_slope_near_vmax >= v.eccentric_slope_at_vmax && v.eccentric_slope_near_vmax < fmax - 1 &&
        v.eccentric_slope_near_vmax >= kSqrtEps))
    return bad(V, "eccentric_slope_near_vmax", "in [eccentric_slope_at_vmax, " + num(fmax - 1) + ")",
               v.eccentric_slope_near_vmax);
  if (!in01(v.concentric_curviness)) return bad(V, "concentric_curviness", "in [0, 1]", v.concentric_curviness);
  if (!in01(v.eccentric_curviness)) return bad(V, "eccentric_curviness", "in [0, 1]", v.eccentric_curviness);

  // createFiberForceLengthCurve: e1 > e0, k_iso > 1/(e1 - e0), 0 < k_low < 1/(e1 - e0).
  const FiberForceLengthCurveParams& f = c.fiber_force_length;
  const char* F = "FiberForceLengthCurve";
  if (!(f.strain_at_one_norm_force > f.strain_at_zero_force))
    return bad(F, "strain_at_one_norm_force", "> strain_at_zero_force (" + num(f.strain_at_zero_force) + ")",
               f.strain_at_one_norm_force);
  const double k_lin = 1 / (f.strain_at_one_norm_force - f.strain_at_zero_force);
  if (!(f.stiffness_at_one_norm_force > k_lin))
    return bad(F, "stiffness_at_one_norm_force", "> 1/(strain_at_one_norm_force - strain_at_zero_force) = " +
               num(k_lin), f.stiffness_at_one_norm_force);
  if (!(f.stiffness_at_low_force > 0 && f.stiffness_at_low_force < k_lin))
    return bad(F, "stiffness_at_low_force", "in (0, " + num(k_lin) + ")", f.stiffness_at_low_force);
  if (!in01(f.curviness)) return bad(F, "curviness", "in [0, 1]", f.curviness);

  // createTendonForceLengthCurve: e_iso > 0, 0 < f_toe < 1, k_iso > 1/e_iso.
  const TendonForceLengthCurveParams& t = c.tendon_force_length;
  const char* T = "TendonForceLengthCurve";
  if (!(t.strain_at_one_norm_force > 0)) return bad(T, "strain_at_one_norm_force", "> 0", t.strain_at_one_norm_force);
  if (!(t.norm_force_at_toe_end > 0 && t.norm_force_at_toe_end < 1))
    return bad(T, "norm_force_at_toe_end", "in (0, 1)", t.norm_force_at_toe_end);
  if (!(t.stiffness_at_one_norm_force > 1 / t.strain_at_one_norm_force))
    return bad(T, "stiffness_at_one_norm_force", "> 1/strain_at_one_norm_force = " +
               num(1 / t.strain_at_one_norm_force), t.stiffness_at_one_norm_force);
  if (!in01(t.curviness)) return bad(T, "curviness", "in [0, 1]", t.curviness);
  return "";
}

// [OpenSim] createFiberActiveForceLengthCurve with x0 = l̃_min, x1 = l̃_transition,
// x2 = 1, x3 = l̃_max, curviness 1. Knots: the steep ascending limb's midpoint,
// the shallow limb (slope s) up to xs = 0.95, the plateau (1, 1), the
// descending limb's midpoint halfway between 1.05 and x3.
QuinticBezierCurve buildActiveForceLengthCurve(const ActiveForceLengthCurveParams& p) {
  const std::string what = "ActiveForceLengthCurve";
  const double x0 = p.min_norm_active_fiber_length, x1 = p.transition_norm_fiber_length, x2 = 1.0;
  const double x3 = p.max_norm_active_fiber_length, ylow = p.minimum_value, s = p.shallow_ascending_slope;
  const double c = scaleCurviness(1.0);
  const double dx = 0.05 * x2;           // half the width of the plateau
  const double xs = x2 - dx;             // end of the shallow ascending limb
  const double y1 = 1 - s * (xs - x1);   // shallow limb's line at x1
  const double x01 = x0 + 0.5 * (x1 - x0), y01 = 0.5 * y1, dydx01 = 1.25 * y1 / (x1 - x0);
  const double x1s = x1 + 0.5 * (xs - x1), y1s = y1 + 0.5 * (1 - y1);
  const double x23 = (x2 + dx) + 0.5 * (x3 - (x2 + dx)), y23 = 0.5;
  const double dydx23 = -1.0 / ((x3 - dx) - (x2 + dx));
  return QuinticBezierCurve({quinticBezierCorner(x0, ylow, 0, x01, y01, dydx01, c, what),
                             quinticBezierCorner(x01, y01, dydx01, x1s, y1s, s, c, what),
                             quinticBezierCorner(x1s, y1s, s, x2, 1, 0, c, what),
                             quinticBezierCorner(x2, 1, 0, x23, y23, dydx23, c, what),
                             quinticBezierCorner(x23, y23, dydx23, x3, ylow, 0, c, what)},
                            0, 0);
}

// [OpenSim] createFiberForceVelocityCurve: knots at ṽ = −1 (0), −0.9, 0 (1),
// 0.9 and 1 (f_max); the values at ±0.9 from the mean of the two slopes there.
QuinticBezierCurve buildForceVelocityCurve(const ForceVelocityCurveParams& p) {
  const std::string what = "ForceVelocityCurve";
  const double cc = scaleCurviness(p.concentric_curviness), ce = scaleCurviness(p.eccentric_curviness);
  const double kc = p.concentric_slope_at_vmax, knc = p.concentric_slope_near_vmax;
  const double ke = p.eccentric_slope_at_vmax, kne = p.eccentric_slope_near_vmax, kiso = p.isometric_slope;
  const double fmax = p.max_eccentric_velocity_force_multiplier;
  const double x_nc = -0.9, y_nc = 0.5 * (knc + kc) * (x_nc + 1);
  const double x_ne = 0.9, y_ne = fmax + 0.5 * (kne + ke) * (x_ne - 1);
  return QuinticBezierCurve({quinticBezierCorner(-1, 0, kc, x_nc, y_nc, knc, cc, what),
                             quinticBezierCorner(x_nc, y_nc, knc, 0, 1, kiso, cc, what),
                             quinticBezierCorner(0, 1, kiso, x_ne, y_ne, kne, ce, what),
                             quinticBezierCorner(x_ne, y_ne, kne, 1, fmax, ke, ce, what)},
                            kc, ke);
}

// [OpenSim] createFiberForceLengthCurve: a foot from (1 + e0, 0) to the point
// of slope k_low a short step Δ = min(0.1/k_iso, 0.1 (e1 − e0)) further, then a
// corner to (1 + e1, 1) with slope k_iso.
QuinticBezierCurve buildFiberForceLengthCurve(const FiberForceLengthCurveParams& p) {
  const std::string what = "FiberForceLengthCurve";
  const double c = scaleCurviness(p.curviness);
  const double x0 = 1 + p.strain_at_zero_force, x1 = 1 + p.strain_at_one_norm_force;
  const double k_low = p.stiffness_at_low_force, k_iso = p.stiffness_at_one_norm_force;
  const double delta = std::min(0.1 / k_iso, 0.1 * (x1 - x0));
  const double x_low = x0 + delta, x_foot = x0 + 0.5 * delta, y_low = k_low * (x_low - x_foot);
  return QuinticBezierCurve({quinticBezierCorner(x0, 0, 0, x_low, y_low, k_low, c, what),
                             quinticBezierCorner(x_low, y_low, k_low, x1, 1, k_iso, c, what)},
                            0, k_iso);
}

// [OpenSim] createTendonForceLengthCurve: the linear region's line through
// (1 + e_iso, 1) with slope k_iso ends the toe at f_toe; the toe is two
// corners through a control point halfway to the line's f_toe/2 point.
QuinticBezierCurve buildTendonForceLengthCurve(const TendonForceLengthCurveParams& p) {
  const std::string what = "TendonForceLengthCurve";
  const double c = scaleCurviness(p.curviness);
  const double k = p.stiffness_at_one_norm_force, f_toe = p.norm_force_at_toe_end;
  const double x_iso = 1 + p.strain_at_one_norm_force;
  const double x_toe = (f_toe - 1) / k + x_iso;
  const double x_foot = 1 + (x_toe - 1) / 10;
  const double y_mid = 0.5 * f_toe, x_mid = (y_mid - 1) / k + x_iso;
  const double dydx_mid = y_mid / (x_mid - x_foot);
  const double x_ctrl = x_foot + 0.5 * (x_mid - x_foot), y_ctrl = dydx_mid * (x_ctrl - x_foot);
  return QuinticBezierCurve({quinticBezierCorner(1, 0, 0, x_ctrl, y_ctrl, dydx_mid, c, what),
                             quinticBezierCorner(x_ctrl, y_ctrl, dydx_mid, x_toe, f_toe, k, c, what)},
                            0, k);
}

}  // namespace sinew::muscles
