// Thelen 2003 activation dynamics and rigid-tendon fibre kinematics/forces
// (OpenSim MuscleFirstOrderActivationDynamicModel, MuscleFixedWidthPennationModel,
// Thelen2003Muscle::calcInextensibleTendonActiveFiberForce).
#include <algorithm>
#include <cmath>

#include "sinew/muscles/thelen2003.hpp"

namespace sinew::muscles {

double clampActivation(const ThelenParams& p, double a) {
  return std::clamp(a, p.minimum_activation, 1.0);
}

// OpenSim 4 MuscleFirstOrderActivationDynamicModel::calcDerivative
double calcActivationDerivative(const ThelenParams& p, double activation, double excitation) {
  const double u = std::clamp(excitation, p.minimum_activation, 1.0);
  const double a = clampActivation(p, activation);
  const double tau = (u > a) ? p.activation_time_constant * (0.5 + 1.5 * a)
                             : p.deactivation_time_constant / (0.5 + 1.5 * a);
  return (u - a) / tau;
}

// [RS2020] Eq. (21): w_m = l_0 sin α_0
double muscleWidth(const ThelenParams& p) {
  return p.optimal_fiber_length * std::sin(p.pennation_angle_at_optimal);
}

double minimumFiberLength(const ThelenParams& p) {
  constexpr double kSignificantReal = 1.4901161193847656e-08;  // SimTK::SignificantReal
  if (p.maximum_pennation_angle > kSignificantReal)
    return muscleWidth(p) / std::sin(p.maximum_pennation_angle);
  return 0.01 * p.optimal_fiber_length;
}

RigidTendonKinematics calcRigidTendonKinematics(const ThelenParams& p, double mt_length,
                                                double mt_speed) {
  constexpr double kEps = 2.220446049250313e-16;  // SimTK::Eps: "pennated" threshold in OpenSim
  const double h = muscleWidth(p);
  const double l_min = minimumFiberLength(p);
  const double l_at = mt_length - p.tendon_slack_length;  // fibre length along the tendon
  RigidTendonKinematics k;
  // Fibre length: [RS2020] Eq. (21), clamped where φ would exceed φ_max
  if (l_at >= l_min * std::cos(p.maximum_pennation_angle)) {
    k.fiber_length = std::sqrt(h * h + l_at * l_at);
  } else {
    k.fiber_length = l_min;
  }
  k.clamped = !(k.fiber_length > l_min);
  // Pennation angle: sin φ = h / l_f, at most φ_max
  if (p.pennation_angle_at_optimal > kEps) {
    const double s = k.clamped ? 2.0 : h / k.fiber_length;
    k.pennation_angle = (s < std::sin(p.maximum_pennation_angle)) ? std::asin(s)
                                                                  : p.maximum_pennation_angle;
  }
  k.cos_pennation = std::cos(k.pennation_angle);
  k.sin_pennation = std::sin(k.pennation_angle);
  // Velocities: d/dt of Eq. (21) with l_t constant
  k.fiber_velocity = mt_speed * k.cos_pennation;
  if (p.pennation_angle_at_optimal > kEps && k.fiber_length > 0)
    k.pennation_angular_velocity =
        -(k.fiber_velocity / k.fiber_length) * std::tan(k.pennation_angle);
  k.norm_fiber_length = k.fiber_length / p.optimal_fiber_length;
  k.norm_fiber_velocity =
      k.fiber_velocity / (p.optimal_fiber_length * p.max_contraction_velocity);
  return k;
}

// OpenSim Thelen2003Muscle::calcActiveFiberForceAlongTendon; [RS2020] Eq. (20)
double calcActiveFiberForceAlongTendon(const ThelenParams& p, const RigidTendonKinematics& k,
                                       double activation) {
  if (k.clamped) return 0.0;
  const double a = clampActivation(p, activation);
  const double fal = calcActiveForceLength(p, k.norm_fiber_length);
  const double fv = calcForceVelocity(p, a, k.norm_fiber_velocity);
  return p.max_isometric_force * a * fal * fv * k.cos_pennation;
}

// Derivatives with respect to l_mt at fixed v_mt, unclamped branch:
//   ∂l_f/∂l_mt = cos φ,  ∂cos φ/∂l_mt = sin²φ / l_f,  ∂ṽ/∂l_mt = v_mt sin²φ / (l_f l_opt v_max),
//   ∂ṽ/∂v_mt = cos φ / (l_opt v_max).
RigidTendonForces calcRigidTendonForces(const ThelenParams& p, double mt_length, double mt_speed,
                                        bool force_length_velocity) {
  const RigidTendonKinematics k = calcRigidTendonKinematics(p, mt_length, mt_speed);
  const double F = p.max_isometric_force;
  const double lo = p.optimal_fiber_length;
  RigidTendonForces f;
  const double fpe = calcPassiveForceLength(p, k.norm_fiber_length);
  f.passive = F * fpe * k.cos_pennation;
  if (!force_length_velocity) f.active_per_activation = F;
  if (k.clamped) {
    if (force_length_velocity) f.active_per_activation = 0.0;
    return f;
  }
  const double cos_phi = k.cos_pennation, sin2 = k.sin_pennation * k.sin_pennation;
  const double dlf = cos_phi;                                  // ∂l_f/∂l_mt
  const double dcos = sin2 / k.fiber_length;                   // ∂cos φ/∂l_mt
  const double vscale = lo * p.max_contraction_velocity;
  const double dv_dl = mt_speed * dcos / vscale;               // ∂ṽ/∂l_mt
  const double dv_ds = cos_phi / vscale;                       // ∂ṽ/∂v_mt
  const double dfpe = calcPassiveForceLengthDerivative(p, k.norm_fiber_length) * dlf / lo;
  f.d_passive_d_length = F * (dfpe * cos_phi + fpe * dcos);
  if (force_length_velocity) {
    const double fal = calcActiveForceLength(p, k.norm_fiber_length);
    const double dfal = calcActiveForceLengthDerivative(p, k.norm_fiber_length) * dlf / lo;
    const double fv = calcForceVelocity(p, 1.0, k.norm_fiber_velocity);
    const double dfv = calcForceVelocityDerivative(p, 1.0, k.norm_fiber_velocity);
    f.active_per_activation = F * fal * fv * cos_phi;
    f.d_active_d_length = F * (dfal * fv * cos_phi + fal * dfv * dv_dl * cos_phi + fal * fv * dcos);
    f.d_active_d_speed = F * fal * dfv * dv_ds * cos_phi;
  }
  return f;
}

}  // namespace sinew::muscles
