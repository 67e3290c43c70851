// Thelen 2003 Hill-type muscle as OpenSim 4 implements it (Thelen2003Muscle,
// MuscleFixedWidthPennationModel, MuscleFirstOrderActivationDynamicModel).
//
// References
//   [Thelen2003] D.G. Thelen, "Adjustment of muscle mechanics model parameters
//     to simulate dynamic contractions in older adults", J. Biomech. Eng.
//     125(1):70–77, 2003. doi:10.1115/1.1531112
//   [RS2020] F. Ruggiero, C. Sicilia (seed 003), "A Novel Explicit Analytical
//     Multibody Approach for the Analysis of Upper Limb Dynamics and Joint
//     Reactions Calculation Considering Muscle Wrapping", Appl. Sci. 10 (2020)
//     7760 — Eq. (20) Hill force, Eq. (21) rigid tendon, constant width.
//   [OpenSim] opensim-core Thelen2003Muscle.cpp (curves, calcdlceN, calcfvInv,
//     calcInextensibleTendonActiveFiberForce), MuscleFixedWidthPennationModel.cpp,
//     MuscleFirstOrderActivationDynamicModel.cpp (OpenSim 4.x).
//
// Notation: l̃ = l_f / l_opt (normalised fibre length), ṽ = v_f / (l_opt·v_max)
// (normalised fibre velocity, + lengthening), ε = l_t / l_ts − 1 (tendon strain).
// Units SI: m, m/s, N, s, rad.
//
// This module is std only: no Simbody, no file formats. ThelenParams mirrors
// sinew::models::MuscleParams field for field so the engine can copy it across.
#pragma once

#include <sinew/error.hpp>

#include <stdexcept>
#include <string>

namespace sinew::muscles {

/// Thelen 2003 parameters; defaults are the OpenSim 4.x values used for arm26
/// when the .osim omits a property (same fields as sinew::models::MuscleParams).
struct ThelenParams {
  double max_isometric_force = 0;         ///< F_iso [N]
  double optimal_fiber_length = 0;        ///< l_opt [m]
  double tendon_slack_length = 0;         ///< l_ts [m]
  double pennation_angle_at_optimal = 0;  ///< α₀ [rad]
  double max_contraction_velocity = 10;   ///< v_max [l_opt / s]
  double activation_time_constant = 0.01;   ///< τ_act [s]
  double deactivation_time_constant = 0.04; ///< τ_deact [s]
  double FmaxTendonStrain = 0.033;        ///< ε₀: tendon strain at F_iso
  double FmaxMuscleStrain = 0.6;          ///< passive fibre strain at F_iso
  double KshapeActive = 0.5;              ///< γ: Gaussian width of f_L
  double KshapePassive = 4.0;             ///< k_PE: exponential shape of f_PE
  double Af = 0.3;                        ///< force–velocity shape factor
  double Flen = 1.8;                      ///< maximum eccentric force / F_iso
  double fv_linear_extrap_threshold = 0.95;  ///< f_V above Flen·this is extrapolated linearly
  double maximum_pennation_angle = 1.4706289056333368;  ///< acos(0.1) [rad]
  double minimum_activation = 0.01;
  double default_activation = 0.05;
  double default_fiber_length = 0.1;      ///< [m]
  bool ignore_tendon_compliance = false;
  bool ignore_activation_dynamics = false;

  /// True if the parameters satisfy OpenSim's Thelen2003Muscle checks
  /// (extendFinalizeFromProperties: positive strains/shapes, Flen > 1,
  /// threshold > 1/Flen) plus: positive lengths, threshold < 1 (else the
  /// eccentric branch reaches its asymptote), minimum_activation in [0, 1)
  /// (OpenSim 4 demands >= 0.01, but the arm26 SO test model uses 0);
  /// otherwise false with the first violated condition (expected vs got) in *why.
  bool isValid(std::string* why = nullptr) const;
};

/// Copies every field of a struct with ThelenParams' member names (e.g.
/// sinew::models::MuscleParams) into a ThelenParams; this module needs no
/// dependency on models/ for it.
template <class P>
ThelenParams thelenParamsFrom(const P& mp) {
  ThelenParams p;
  p.max_isometric_force = mp.max_isometric_force;
  p.optimal_fiber_length = mp.optimal_fiber_length;
  p.tendon_slack_length = mp.tendon_slack_length;
  p.pennation_angle_at_optimal = mp.pennation_angle_at_optimal;
  p.max_contraction_velocity = mp.max_contraction_velocity;
  p.activation_time_constant = mp.activation_time_constant;
  p.deactivation_time_constant = mp.deactivation_time_constant;
  p.FmaxTendonStrain = mp.FmaxTendonStrain;
  p.FmaxMuscleStrain = mp.FmaxMuscleStrain;
  p.KshapeActive = mp.KshapeActive;
  p.KshapePassive = mp.KshapePassive;
  p.Af = mp.Af;
  p.Flen = mp.Flen;
  p.fv_linear_extrap_threshold = mp.fv_linear_extrap_threshold;
  p.maximum_pennation_angle = mp.maximum_pennation_angle;
  p.minimum_activation = mp.minimum_activation;
  p.default_activation = mp.default_activation;
  p.default_fiber_length = mp.default_fiber_length;
  p.ignore_tendon_compliance = mp.ignore_tendon_compliance;
  p.ignore_activation_dynamics = mp.ignore_activation_dynamics;
  return p;
}

/// Bad muscle parameters; the message names the muscle and the property.
class MuscleParameterError : public Error {
 public:
  using Error::Error;
};

/// Throws MuscleParameterError naming `muscle_name` if !p.isValid().
void validate(const ThelenParams& p, const std::string& muscle_name);

// ---------------------------------------------------------------------------
// Normalised curves (each with its analytic derivative)
// ---------------------------------------------------------------------------

/// Active force–length f_L(l̃) = exp(−(l̃−1)²/γ).  [Thelen2003] Eq. (3).
double calcActiveForceLength(const ThelenParams& p, double norm_fiber_length);
/// d f_L / d l̃.
double calcActiveForceLengthDerivative(const ThelenParams& p, double norm_fiber_length);

/// Passive force–length f_PE(l̃) = (exp(k_PE(l̃−1)/ε₀ᴹ) − 1)/(exp(k_PE) − 1) for
/// l̃ > 1, else 0.  [Thelen2003] Eq. (2) (OpenSim clamps it to 0 below l_opt).
double calcPassiveForceLength(const ThelenParams& p, double norm_fiber_length);
/// d f_PE / d l̃.
double calcPassiveForceLengthDerivative(const ThelenParams& p, double norm_fiber_length);

/// Toe/linear junction strain ε_toe = 99 ε₀ e³ / (166 e³ − 67) and linear
/// stiffness k_lin = 0.67 / (ε₀ − ε_toe) (OpenSim's exact forms of the
/// paper's rounded ε_toe = 0.609 ε₀, k_lin = 1.712/ε₀; [Thelen2003] Eq. (1)).
double tendonToeStrain(const ThelenParams& p);
double tendonLinearStiffness(const ThelenParams& p);

/// Tendon force–strain f_T(ε): 0 for ε ≤ 0; F_toe/(e^k_toe − 1)·(e^(k_toe ε/ε_toe) − 1)
/// for 0 < ε ≤ ε_toe; k_lin (ε − ε_toe) + F_toe above (k_toe = 3, F_toe = 0.33).
/// [Thelen2003] Eq. (1), C¹ at ε_toe, f_T(ε₀) = 1.
double calcTendonForceStrain(const ThelenParams& p, double tendon_strain);
/// d f_T / d ε.
double calcTendonForceStrainDerivative(const ThelenParams& p, double tendon_strain);

/// Thelen's force–velocity relation in its native form: normalised fibre
/// velocity ṽ from activation a, f_L and the normalised active force
/// F = a·f_L·f_V ([Thelen2003] Eqs. (6)–(7); OpenSim Thelen2003Muscle::calcdlceN):
///   ṽ = (0.25 + 0.75a)(F − a f_L)/b,
///   b = a f_L + F/A_f                              (F ≤ a f_L, concentric)
///   b = (2 + 2/A_f)(a f_L F_len − F)/(F_len − 1)   (F > a f_L, eccentric),
/// extrapolated linearly (value and slope at the end point) for F ≤ 0 and for
/// F ≥ threshold·a f_L F_len. Requires a·f_L > 0.
double calcNormFiberVelocity(const ThelenParams& p, double activation, double fal,
                             double active_force);
/// ∂ṽ/∂F of calcNormFiberVelocity (OpenSim calcDdlceDaFalFv).
double calcNormFiberVelocityDerivative(const ThelenParams& p, double activation,
                                       double fal, double active_force);

/// Force–velocity multiplier f_V(ṽ; a) = F/(a f_L): the exact inverse of
/// calcNormFiberVelocity (closed form per branch; OpenSim inverts it by Newton,
/// calcfvInv, to 1e-6 in ṽ) and, like OpenSim, clamped at 0 for very fast
/// shortening (ṽ ≤ −(0.25 + 0.75a)). f_V does not depend on f_L; it does depend
/// on the activation through (0.25 + 0.75a). f_V(0) = 1; continuous everywhere,
/// C¹ except at ṽ = 0 (Thelen's concentric/eccentric slopes differ) and at the
/// clamp.
double calcForceVelocity(const ThelenParams& p, double activation, double norm_fiber_velocity);
/// d f_V / d ṽ (one-sided: the eccentric slope at ṽ = 0, 0 in the clamped region).
double calcForceVelocityDerivative(const ThelenParams& p, double activation,
                                   double norm_fiber_velocity);

// ---------------------------------------------------------------------------
// Activation dynamics (OpenSim MuscleFirstOrderActivationDynamicModel, 4.x)
// ---------------------------------------------------------------------------

/// Clamps a to [minimum_activation, 1].
double clampActivation(const ThelenParams& p, double activation);

/// da/dt = (u − a)/τ with u and a clamped to [minimum_activation, 1] and
/// τ = τ_act (0.5 + 1.5a) if u > a, τ_deact / (0.5 + 1.5a) otherwise.
double calcActivationDerivative(const ThelenParams& p, double activation, double excitation);

// ---------------------------------------------------------------------------
// Rigid-tendon fibre kinematics with constant muscle width
// ---------------------------------------------------------------------------

/// Fibre state of a rigid-tendon (inextensible, l_t = l_ts) muscle.
struct RigidTendonKinematics {
  double fiber_length = 0;          ///< l_f [m] (clamped at minimumFiberLength())
  double fiber_velocity = 0;        ///< v_f [m/s], + lengthening
  double pennation_angle = 0;       ///< φ [rad]
  double cos_pennation = 1;
  double sin_pennation = 0;
  double pennation_angular_velocity = 0;  ///< dφ/dt [rad/s]
  double norm_fiber_length = 0;     ///< l̃
  double norm_fiber_velocity = 0;   ///< ṽ
  bool clamped = false;             ///< true: l_f at its minimum (fibre produces no active force)
};

/// Muscle width h = l_opt sin α₀ (the parallelogram height).  [RS2020] Eq. (21).
double muscleWidth(const ThelenParams& p);

/// Minimum fibre length: h / sin(φ_max) for φ_max > 0 (where the pennation
/// reaches maximum_pennation_angle), else 0.01 l_opt (OpenSim
/// MuscleFixedWidthPennationModel). Zero for a non-pennated muscle with φ_max > 0.
double minimumFiberLength(const ThelenParams& p);

/// Fibre length, velocity and pennation from musculotendon length l_mt [m] and
/// lengthening speed v_mt [m/s] with the tendon at slack length:
///   l_f = sqrt(h² + (l_mt − l_ts)²),  sin φ = h / l_f          [RS2020] Eq. (21)
///   v_f = v_mt cos φ,  dφ/dt = −(v_f / l_f) tan φ              (d/dt of Eq. (21))
/// If l_mt − l_ts < l_f,min cos φ_max, l_f = l_f,min and φ = φ_max (clamped).
RigidTendonKinematics calcRigidTendonKinematics(const ThelenParams& p, double mt_length,
                                                double mt_speed);

/// Active fibre force along the tendon, F_iso · â · f_L(l̃) · f_V(ṽ; â) · cos φ with
/// â = clampActivation(a); 0 if the fibre is clamped. Equals OpenSim's
/// Thelen2003Muscle::calcInextensibleTendonActiveFiberForce(s, a).  [RS2020] Eq. (20).
double calcActiveFiberForceAlongTendon(const ThelenParams& p, const RigidTendonKinematics& k,
                                       double activation);

/// Rigid-tendon forces and their partial derivatives with respect to l_mt (at
/// fixed v_mt) and v_mt (at fixed l_mt).
struct RigidTendonForces {
  /// Active force along the tendon per unit activation [N]: with
  /// force–length–velocity (OpenSim SO "physiological": the a = 1 value of
  /// calcActiveFiberForceAlongTendon, f_V evaluated at a = 1), or F_iso without.
  double active_per_activation = 0;
  double passive = 0;               ///< F_iso · f_PE(l̃) · cos φ [N]
  double d_active_d_length = 0;     ///< ∂(active_per_activation)/∂l_mt [N/m]
  double d_active_d_speed = 0;      ///< ∂(active_per_activation)/∂v_mt [N·s/m]
  double d_passive_d_length = 0;    ///< ∂passive/∂l_mt [N/m]
};

/// Forces of a rigid-tendon muscle at (l_mt, v_mt). `force_length_velocity`:
/// true = OpenSim "physiological" criterion, false = F_iso (non-physiological;
/// then the active derivatives are 0). With the fibre clamped at its minimum
/// length the active force is 0 (physiological), the passive force is taken at
/// the clamped length (0 unless l_min > l_opt) and all derivatives are 0.
RigidTendonForces calcRigidTendonForces(const ThelenParams& p, double mt_length, double mt_speed,
                                        bool force_length_velocity = true);

}  // namespace sinew::muscles
