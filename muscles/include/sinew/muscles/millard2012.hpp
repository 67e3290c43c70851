// Millard 2012 equilibrium muscle (OpenSim Millard2012EquilibriumMuscle): its
// four normalised curves as quintic Bézier splines, and the rigid-tendon
// forces static optimization and the muscle analysis use.
//
// References
//   [Millard2013] M. Millard, T. Uchida, A. Seth, S.L. Delp, "Flexing
//     computational muscle: modeling and simulation of musculotendon
//     dynamics", J. Biomech. Eng. 135(2):021005, 2013. doi:10.1115/1.4023390
//   [OpenSim] opensim-core: OpenSim/Common/SmoothSegmentedFunctionFactory.cpp
//     (createFiberActiveForceLengthCurve, createFiberForceVelocityCurve,
//     createFiberForceLengthCurve, createTendonForceLengthCurve: the knots,
//     slopes and curviness of every segment); OpenSim/Actuators/
//     ActiveForceLengthCurve.cpp, ForceVelocityCurve.cpp, FiberForceLengthCurve.cpp,
//     TendonForceLengthCurve.cpp (property defaults; the optional properties
//     computed from the strains when the file gives none);
//     Millard2012EquilibriumMuscle.cpp (minimum fibre length, rigid-tendon
//     calcMuscleLengthInfo / calcFiberVelocityInfo,
//     calcInextensibleTendonActiveFiberForce); MuscleFixedWidthPennationModel.cpp.
//
// Notation as thelen2003.hpp: l̃ = l_f / l_opt, ṽ = v_f / (l_opt v_max)
// (+ lengthening), tendon strain ε = l_t / l_ts − 1. Units SI.
// std only: no Simbody, no file formats (the reader in models/ fills
// MillardCurveParams; millardParamsFrom copies a models::MuscleParams across).
#pragma once

#include <sinew/muscles/quintic_bezier.hpp>
#include <sinew/muscles/thelen2003.hpp>  // RigidTendonKinematics, RigidTendonForces, MuscleParameterError

#include <string>

namespace sinew::muscles {

/// ActiveForceLengthCurve properties (OpenSim 4 defaults).
struct ActiveForceLengthCurveParams {
  double min_norm_active_fiber_length = 0.47 - 0.0259;  ///< l̃ where the ascending limb reaches minimum_value
  double transition_norm_fiber_length = 0.73;  ///< l̃ where the steep ascending limb meets the shallow one
  double max_norm_active_fiber_length = 1.8123;  ///< l̃ where the descending limb reaches minimum_value
  double shallow_ascending_slope = 0.8616;       ///< slope of the shallow ascending limb
  double minimum_value = 0.1;                    ///< f_L at and outside the two ends
};

/// ForceVelocityCurve properties (OpenSim 4 defaults).
struct ForceVelocityCurveParams {
  double concentric_slope_at_vmax = 0.0;
  double concentric_slope_near_vmax = 0.25;
  double isometric_slope = 5.0;
  double eccentric_slope_at_vmax = 0.0;
  double eccentric_slope_near_vmax = 0.15;
  double max_eccentric_velocity_force_multiplier = 1.4;
  double concentric_curviness = 0.6;
  double eccentric_curviness = 0.9;
};

/// OpenSim's values of FiberForceLengthCurve's optional properties when the
/// file sets none of them (FiberForceLengthCurve::ensureCurveUpToDate).
inline double defaultFiberStiffnessAtOneNormForce(double strain_at_zero_force, double strain_at_one_norm_force) {
  return 2.0 / (strain_at_one_norm_force - strain_at_zero_force);
}
constexpr double kDefaultFiberStiffnessAtLowForce = 0.2;
constexpr double kDefaultFiberCurviness = 0.75;

/// FiberForceLengthCurve properties: OpenSim 4 defaults, optional ones as
/// OpenSim computes them from the defaults' strains.
struct FiberForceLengthCurveParams {
  double strain_at_zero_force = 0.0;
  double strain_at_one_norm_force = 0.7;
  double stiffness_at_low_force = kDefaultFiberStiffnessAtLowForce;
  double stiffness_at_one_norm_force = 2.0 / 0.7;
  double curviness = kDefaultFiberCurviness;
};

/// OpenSim's values of TendonForceLengthCurve's optional properties when the
/// file sets none of them (TendonForceLengthCurve::ensureCurveUpToDate).
inline double defaultTendonStiffnessAtOneNormForce(double strain_at_one_norm_force) {
  return 1.375 / strain_at_one_norm_force;
}
constexpr double kDefaultTendonNormForceAtToeEnd = 2.0 / 3.0;
constexpr double kDefaultTendonCurviness = 0.5;

/// TendonForceLengthCurve properties (defaults as FiberForceLengthCurveParams).
struct TendonForceLengthCurveParams {
  double strain_at_one_norm_force = 0.049;
  double stiffness_at_one_norm_force = 1.375 / 0.049;
  double norm_force_at_toe_end = kDefaultTendonNormForceAtToeEnd;
  double curviness = kDefaultTendonCurviness;
};

/// The four curves' properties of one muscle.
struct MillardCurveParams {
  ActiveForceLengthCurveParams active_force_length;
  ForceVelocityCurveParams force_velocity;
  FiberForceLengthCurveParams fiber_force_length;
  TendonForceLengthCurveParams tendon_force_length;
};

/// "" if the curve properties satisfy OpenSim's checks (SmoothSegmentedFunctionFactory
/// create*Curve, plus Millard2012EquilibriumMuscle's slopes near v_max >= sqrt(eps));
/// else the first violation as "<Curve> <property>: expected ..., got ...".
std::string checkCurveParams(const MillardCurveParams& c);

/// Millard2012EquilibriumMuscle parameters (OpenSim 4 defaults).
struct MillardParams {
  double max_isometric_force = 0;         ///< F_iso [N]
  double optimal_fiber_length = 0;        ///< l_opt [m]
  double tendon_slack_length = 0;         ///< l_ts [m]
  double pennation_angle_at_optimal = 0;  ///< α₀ [rad]
  double max_contraction_velocity = 10;   ///< v_max [l_opt / s]
  double maximum_pennation_angle = 1.4706289056333368;  ///< acos(0.1) [rad]
  double minimum_activation = 0.01;
  double fiber_damping = 0.1;             ///< not used by the rigid-tendon forces below
  MillardCurveParams curves;
};

/// Copies a struct with MillardParams' member names (sinew::models::MuscleParams,
/// whose `millard` member is a MillardCurveParams).
template <class P>
MillardParams millardParamsFrom(const P& mp) {
  MillardParams p;
  p.max_isometric_force = mp.max_isometric_force;
  p.optimal_fiber_length = mp.optimal_fiber_length;
  p.tendon_slack_length = mp.tendon_slack_length;
  p.pennation_angle_at_optimal = mp.pennation_angle_at_optimal;
  p.max_contraction_velocity = mp.max_contraction_velocity;
  p.maximum_pennation_angle = mp.maximum_pennation_angle;
  p.minimum_activation = mp.minimum_activation;
  p.fiber_damping = mp.fiber_damping;
  p.curves = mp.millard;
  return p;
}

// ---------------------------------------------------------------------------
// Curves (each built once; value and first derivative)
// ---------------------------------------------------------------------------

/// OpenSim's curviness scaling c ↦ 0.1 + 0.8 c (SmoothSegmentedFunctionFactory::scaleCurviness).
double scaleCurviness(double curviness);

/// Active force–length f_L(l̃): five corner segments through (l̃_min, f_min),
/// the steep/shallow ascending limbs, the plateau (1, 1) with zero slope and
/// the descending limb to (l̃_max, f_min); f_min outside. [Millard2013] Fig. 3,
/// [OpenSim] createFiberActiveForceLengthCurve (curviness 1, l̃ of the plateau 1).
QuinticBezierCurve buildActiveForceLengthCurve(const ActiveForceLengthCurveParams& p);
/// Force–velocity f_V(ṽ): 0 at ṽ = −1, 1 at 0 (slope isometric_slope), the
/// eccentric multiplier at ṽ = 1; linear outside [−1, 1] with the slopes at
/// v_max. [OpenSim] createFiberForceVelocityCurve.
QuinticBezierCurve buildForceVelocityCurve(const ForceVelocityCurveParams& p);
/// Passive fibre force–length f_PE(l̃): 0 up to 1 + strain_at_zero_force, 1 at
/// 1 + strain_at_one_norm_force, linear beyond. [OpenSim] createFiberForceLengthCurve.
QuinticBezierCurve buildFiberForceLengthCurve(const FiberForceLengthCurveParams& p);
/// Tendon force–length f_T(l_t / l_ts): 0 below 1, the toe region up to
/// norm_force_at_toe_end, then linear with stiffness_at_one_norm_force
/// (1 at 1 + strain_at_one_norm_force). [OpenSim] createTendonForceLengthCurve.
QuinticBezierCurve buildTendonForceLengthCurve(const TendonForceLengthCurveParams& p);

/// One Millard muscle with its curves built (build once, evaluate per frame).
class Millard2012Muscle {
 public:
  Millard2012Muscle() = default;
  /// Throws MuscleParameterError naming `name`, the curve and the property when
  /// checkCurveParams fails or a Hill parameter is out of range.
  Millard2012Muscle(const MillardParams& p, const std::string& name);

  const MillardParams& params() const { return p_; }
  const QuinticBezierCurve& activeForceLength() const { return fal_; }
  const QuinticBezierCurve& forceVelocity() const { return fv_; }
  const QuinticBezierCurve& fiberForceLength() const { return fpe_; }
  const QuinticBezierCurve& tendonForceLength() const { return fse_; }

  /// Minimum fibre length: max(min_norm_active_fiber_length · l_opt, the
  /// pennation model's minimum) ([OpenSim] Millard2012EquilibriumMuscle::
  /// extendFinalizeFromProperties).
  double minimumFiberLength() const { return l_min_; }

  /// Fibre state with the tendon at slack length: l_f = sqrt(h² + (l_mt − l_ts)²)
  /// (constant width h = l_opt sin α₀), clamped at minimumFiberLength() (then
  /// `clamped`, the fibre velocity 0: OpenSim's rigid tendon buckles);
  /// v_f = v_mt cos φ.
  RigidTendonKinematics calcRigidTendonKinematics(double mt_length, double mt_speed) const;

  /// Active force along the tendon per unit activation F_iso f_L(l̃) f_V(ṽ) cos φ
  /// (0 with the fibre at its minimum length; OpenSim SO's use_muscle_physiology
  /// value, calcInextensibleTendonActiveFiberForce(s, 1)) or F_iso when
  /// !force_length_velocity; passive F_iso f_PE(l̃) cos φ; partials in l_mt, v_mt.
  RigidTendonForces calcRigidTendonForces(double mt_length, double mt_speed, bool force_length_velocity = true) const;

 private:
  MillardParams p_;
  QuinticBezierCurve fal_, fv_, fpe_, fse_;
  double h_ = 0;             // parallelogram height l_opt sin α₀
  double l_min_pen_ = 0;     // pennation model minimum fibre length
  double l_min_ = 0;         // Millard minimum fibre length
};

}  // namespace sinew::muscles
