// Millard 2012 muscle with a rigid tendon: fibre kinematics and the forces
// static optimization uses (see millard2012.hpp for the references).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sinew/muscles/millard2012.hpp"

namespace sinew::muscles {
namespace {

constexpr double kPi = 3.14159265358979323846;
const double kSignificantReal = std::pow(2.220446049250313e-16, 0.875);  // SimTK::SignificantReal = eps^(7/8)
constexpr double kEps = 2.220446049250313e-16;

}  // namespace

Millard2012Muscle::Millard2012Muscle(const MillardParams& p, const std::string& name) : p_(p) {
  auto fail = [&](const std::string& why) {
    throw MuscleParameterError("Millard2012EquilibriumMuscle '" + name + "': " + why);
  };
  if (!(p.optimal_fiber_length > 0)) fail("expected optimal_fiber_length > 0, got " + std::to_string(p.optimal_fiber_length));
  if (!(p.max_isometric_force >= 0)) fail("expected max_isometric_force >= 0, got " + std::to_string(p.max_isometric_force));
  if (!(p.tendon_slack_length >= 0)) fail("expected tendon_slack_length >= 0, got " + std::to_string(p.tendon_slack_length));
  if (!(p.max_contraction_velocity > 0))
    fail("expected max_contraction_velocity > 0, got " + std::to_string(p.max_contraction_velocity));
  if (!(p.pennation_angle_at_optimal >= 0 && p.pennation_angle_at_optimal < kPi / 2))
    fail("expected pennation_angle_at_optimal in [0, pi/2), got " + std::to_string(p.pennation_angle_at_optimal));
  if (!(p.maximum_pennation_angle >= 0 && p.maximum_pennation_angle <= kPi / 2))
    fail("expected maximum_pennation_angle in [0, pi/2], got " + std::to_string(p.maximum_pennation_angle));
  const std::string why = checkCurveParams(p.curves);
  if (!why.empty()) fail(why);
  try {
    fal_ = buildActiveForceLengthCurve(p.curves.active_force_length);
    fv_ = buildForceVelocityCurve(p.curves.force_velocity);
    fpe_ = buildFiberForceLengthCurve(p.curves.fiber_force_length);
    fse_ = buildTendonForceLengthCurve(p.curves.tendon_force_length);
  } catch (const std::invalid_argument& e) {
    fail(e.what());
  }
  // MuscleFixedWidthPennationModel: h = l_opt sin α₀; minimum fibre length
  // h / sin φ_max when φ_max > 0, else 0.01 l_opt. Millard: at least the
  // active curve's l̃_min · l_opt.
  h_ = p.optimal_fiber_length * std::sin(p.pennation_angle_at_optimal);
  l_min_pen_ = p.maximum_pennation_angle > kSignificantReal ? h_ / std::sin(p.maximum_pennation_angle)
                                                            : 0.01 * p.optimal_fiber_length;
  l_min_ = std::max(kSignificantReal,
                    std::max(p.curves.active_force_length.min_norm_active_fiber_length * p.optimal_fiber_length,
                             l_min_pen_));
}

RigidTendonKinematics Millard2012Muscle::calcRigidTendonKinematics(double mt_length, double mt_speed) const {
  RigidTendonKinematics k;
  const double l_at = mt_length - p_.tendon_slack_length;  // fibre length along the tendon
  const double l_pen = l_at >= l_min_pen_ * std::cos(p_.maximum_pennation_angle) ? std::hypot(h_, l_at) : l_min_pen_;
  k.clamped = l_pen <= l_min_;
  k.fiber_length = std::max(l_pen, l_min_);
  // Pennation of the constant-width model (MuscleFixedWidthPennationModel::calcPennationAngle).
  double phi = 0;
  if (p_.pennation_angle_at_optimal > kEps) {
    const double s = h_ / k.fiber_length;
    phi = (k.fiber_length > l_min_pen_ && s < std::sin(p_.maximum_pennation_angle)) ? std::asin(s)
                                                                                   : p_.maximum_pennation_angle;
  }
  k.pennation_angle = phi;
  k.cos_pennation = std::cos(phi);
  k.sin_pennation = std::sin(phi);
  k.norm_fiber_length = k.fiber_length / p_.optimal_fiber_length;
  if (!k.clamped) {
    // v_f = v_mt cos φ, dφ/dt = −(v_f / l_f) tan φ (d/dt of h = l_f sin φ).
    k.fiber_velocity = mt_speed * k.cos_pennation;
    k.pennation_angular_velocity = -(k.fiber_velocity / k.fiber_length) * std::tan(phi);
    k.norm_fiber_velocity = k.fiber_velocity / (p_.optimal_fiber_length * p_.max_contraction_velocity);
  }
  return k;
}

RigidTendonForces Millard2012Muscle::calcRigidTendonForces(double mt_length, double mt_speed,
                                                           bool force_length_velocity) const {
  RigidTendonForces f;
  const RigidTendonKinematics k = calcRigidTendonKinematics(mt_length, mt_speed);
  const double F = p_.max_isometric_force, lo = p_.optimal_fiber_length;
  const double c = k.cos_pennation, s2 = k.sin_pennation * k.sin_pennation;
  double fpe = 0, dfpe = 0;
  fpe_.valueAndDerivative(k.norm_fiber_length, fpe, dfpe);
  f.passive = F * fpe * c;
  if (!force_length_velocity) f.active_per_activation = F;
  if (k.clamped) {
    // Fibre at its minimum length: no active force (OpenSim
    // calcActiveFiberForceAlongTendon returns 0), the passive force of that length.
    return f;
  }
  // With l_f = sqrt(h² + l_at²): ∂l_f/∂l_mt = cos φ, ∂cos φ/∂l_mt = sin²φ / l_f,
  // ∂ṽ/∂l_mt = v_mt sin²φ / (l_f l_opt v_max), ∂ṽ/∂v_mt = cos φ / (l_opt v_max).
  const double dlN_dl = c / lo;
  const double dc_dl = s2 / k.fiber_length;
  const double vscale = lo * p_.max_contraction_velocity;
  const double dvN_dl = mt_speed * s2 / (k.fiber_length * vscale), dvN_dv = c / vscale;
  f.d_passive_d_length = F * (dfpe * dlN_dl * c + fpe * dc_dl);
  if (!force_length_velocity) return f;
  double fal = 0, dfal = 0, fv = 0, dfv = 0;
  fal_.valueAndDerivative(k.norm_fiber_length, fal, dfal);
  fv_.valueAndDerivative(k.norm_fiber_velocity, fv, dfv);
  // [Millard2013] Eq. (2) at a = 1 along the tendon: F_iso f_L f_V cos φ.
  f.active_per_activation = F * fal * fv * c;
  f.d_active_d_length = F * (dfal * dlN_dl * fv * c + fal * dfv * dvN_dl * c + fal * fv * dc_dl);
  f.d_active_d_speed = F * fal * dfv * dvN_dv * c;
  return f;
}

}  // namespace sinew::muscles
