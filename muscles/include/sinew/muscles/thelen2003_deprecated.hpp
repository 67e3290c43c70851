// Thelen 2003 muscle in OpenSim's 2.x/3.x formulation, still shipped in
// OpenSim 4 as Thelen2003Muscle_Deprecated (an ActivationFiberLengthMuscle_
// Deprecated: states activation a and fibre length l_f, elastic tendon).
// Where it differs from thelen2003.hpp (OpenSim 4 Thelen2003Muscle):
//   * tendon: the paper's rounded ε_toe = 0.609 ε₀, k_lin = 1.712/ε₀, F_toe =
//     0.333333, plus a small stiffness 0.001(1 + ε) so that the tendon never
//     goes fully slack;
//   * passive force: exp(k_PE(l̃−1)/ε₀ᴹ)/exp(k_PE) (not shifted to 0 at l̃ = 1,
//     non-zero below l_opt), linear (C¹) above l̃ = 1 + ε₀ᴹ;
//   * active force–length: the Gaussian, as Thelen2003Muscle;
//   * fibre velocity: Thelen's inverse f–v with a passive damping term d in the
//     denominator, linear extrapolation below F = 0 and above 0.95 a f_L F_len,
//     and v_max scaled by activation, v_max(a) = V0 + a (V − V0);
//   * activation: da/dt = (u − a)/τ with constant τ = τ_act (u ≥ a) or τ_deact,
//     no activation clamp;
//   * pennation: sin φ = l_opt sin α₀ / l_f, φ = 90° when that reaches 1 (no
//     maximum_pennation_angle, no minimum fibre length).
// References
//   [Thelen2003] D.G. Thelen, J. Biomech. Eng. 125(1):70–77, 2003,
//     doi:10.1115/1.1531112 — Eq. (1) tendon, (2) passive, (3) active,
//     (6)–(7) force–velocity; Eq. (5) activation (here with constant τ).
//   [OpenSim] opensim-core OpenSim/Actuators/Thelen2003Muscle_Deprecated.cpp
//     (calcTendonForce, calcPassiveForce, calcActiveForce, calcFiberVelocity,
//     computeActuation, computeIsometricForce) and
//     OpenSim/Simulation/Model/ActivationFiberLengthMuscle_Deprecated.cpp
//     (calcPennation).
// Std only (no Simbody). Units SI.
#pragma once

namespace sinew::muscles {

/// Thelen2003Muscle_Deprecated properties; defaults are OpenSim's
/// constructProperties() values.
struct ThelenDeprecatedParams {
  double max_isometric_force = 0;          ///< F_iso [N]
  double optimal_fiber_length = 0;         ///< l_opt [m]
  double tendon_slack_length = 0;          ///< l_ts [m]
  double pennation_angle_at_optimal = 0;   ///< α₀ [rad]
  double activation_time_constant = 0.01;  ///< τ_act [s]
  double deactivation_time_constant = 0.04;  ///< τ_deact [s]
  double Vmax = 10.0;                      ///< max shortening velocity at a = 1 [l_opt/s]
  double Vmax0 = 5.0;                      ///< max shortening velocity at a = 0 [l_opt/s]
  double FmaxTendonStrain = 0.033;         ///< ε₀
  double FmaxMuscleStrain = 0.6;           ///< ε₀ᴹ
  double KshapeActive = 0.5;               ///< γ
  double KshapePassive = 4.0;              ///< k_PE
  double damping = 0.05;                   ///< d: normalised parallel damping
  double Af = 0.3;
  double Flen = 1.8;
};

/// Copies the fields a models::MuscleParams-like struct shares with
/// ThelenDeprecatedParams (max_contraction_velocity → Vmax).
template <class P>
ThelenDeprecatedParams thelenDeprecatedParamsFrom(const P& mp) {
  ThelenDeprecatedParams p;
  p.max_isometric_force = mp.max_isometric_force;
  p.optimal_fiber_length = mp.optimal_fiber_length;
  p.tendon_slack_length = mp.tendon_slack_length;
  p.pennation_angle_at_optimal = mp.pennation_angle_at_optimal;
  p.activation_time_constant = mp.activation_time_constant;
  p.deactivation_time_constant = mp.deactivation_time_constant;
  p.Vmax = mp.max_contraction_velocity;
  p.Vmax0 = mp.Vmax0;
  p.FmaxTendonStrain = mp.FmaxTendonStrain;
  p.FmaxMuscleStrain = mp.FmaxMuscleStrain;
  p.KshapeActive = mp.KshapeActive;
  p.KshapePassive = mp.KshapePassive;
  p.damping = mp.damping;
  p.Af = mp.Af;
  p.Flen = mp.Flen;
  return p;
}

namespace deprecated {

/// f_L(l̃) = exp(−(l̃−1)²/γ).  [Thelen2003] Eq. (3); [OpenSim] calcActiveForce.
double activeForceLength(const ThelenDeprecatedParams& p, double norm_fiber_length);
double activeForceLengthDerivative(const ThelenDeprecatedParams& p, double norm_fiber_length);

/// f_PE(l̃) = exp(k_PE(l̃−1)/ε₀ᴹ)/exp(k_PE) for l̃ ≤ 1 + ε₀ᴹ, else
/// 1 + (k_PE/ε₀ᴹ)(l̃ − 1 − ε₀ᴹ).  [Thelen2003] Eq. (2) unshifted; [OpenSim] calcPassiveForce.
double passiveForceLength(const ThelenDeprecatedParams& p, double norm_fiber_length);
double passiveForceLengthDerivative(const ThelenDeprecatedParams& p, double norm_fiber_length);

/// f_T(ε) = 0.001(1+ε) + { 0 (ε ≤ 0); F_toe (e^{3ε/ε_toe} − 1)/(e³ − 1) (0 < ε ≤ ε_toe);
/// k_lin (ε − ε_toe) + F_toe (ε > ε_toe) } with ε_toe = 0.609 ε₀, k_lin = 1.712/ε₀,
/// F_toe = 0.333333.  [Thelen2003] Eq. (1); [OpenSim] calcTendonForce.
double tendonForceStrain(const ThelenDeprecatedParams& p, double tendon_strain);
double tendonForceStrainDerivative(const ThelenDeprecatedParams& p, double tendon_strain);

/// Tendon energy E_t = F_iso l_ts ∫_{−1}^{ε} f_T(e) de [J] (from zero tendon
/// length, since f_T > 0 for ε > −1); dE_t/dl_t = F_iso f_T(ε).
double tendonEnergy(const ThelenDeprecatedParams& p, double tendon_length);

/// v_max(a) = (V0 + a (V − V0)) for a < 1, else V [l_opt/s]  ([OpenSim] computeActuation).
double maxContractionVelocity(const ThelenDeprecatedParams& p, double activation);

/// Normalised fibre velocity ṽ = v_f/(l_opt v_max(a)) from activation a, f_L and
/// the velocity-dependent force F = f_T/cos φ − f_PE  ([Thelen2003] Eqs. (6)–(7)
/// with damping; [OpenSim] calcFiberVelocity), a raised to 1e-6, F_a = a f_L:
///   F < F_a:   ṽ = (F − F_a)/(F_a + F/A_f + d)  (linear for F < 0 through F = 0, 1e-6)
///   F < 0.95 F_a F_len:  ṽ = (F − F_a)/((2 + 2/A_f)(F_a F_len − F)/(F_len − 1) + d)
///   else linear through F = 0.95 F_a F_len and (0.95 + 1e-6) F_a F_len.
double normFiberVelocity(const ThelenDeprecatedParams& p, double activation, double fal, double force);

/// da/dt = (u − a)/τ_act if u ≥ a, else (u − a)/τ_deact  ([OpenSim] computeActuation).
double activationDerivative(const ThelenDeprecatedParams& p, double activation, double excitation);

/// φ = asin(l_opt sin α₀ / l_f), 0 for l_f ≈ 0, π/2 if the ratio ≥ 1 ([OpenSim] calcPennation).
double pennationAngle(const ThelenDeprecatedParams& p, double fiber_length);

/// Fibre and tendon quantities at (l_mt, v_mt, l_f, a).
struct State {
  double cos_pennation = 1;
  double tendon_strain = 0;
  double tendon_force = 0;        ///< F_iso f_T [N]: the tension on the skeleton
  double fal = 0, fpe = 0;
  double norm_fiber_velocity = 0; ///< ṽ
  double fiber_velocity = 0;      ///< dl_f/dt [m/s], + lengthening
};
/// [OpenSim] computeActuation. At φ = 90° (cos φ ≈ 0) the fibre velocity is 0 if the
/// tendon force is ≈ 0, else the rigid-tendon estimate v_mt / cos φ' with φ' from
/// l_f' = sqrt((l_mt − l_ts)² + w²) (OpenSim writes l_mt/l_opt − l_ts there, mixing
/// units; sinew uses metres throughout).
State calcState(const ThelenDeprecatedParams& p, double mt_length, double mt_speed, double fiber_length,
                double activation);

/// Fibre length with F_iso f_T(ε) = F_iso (a f_L + f_PE) cos φ (static equilibrium,
/// no velocity, as [OpenSim] computeIsometricForce, which iterates to 0.01 N; here
/// bisection to 1e-12 m). l_mt < l_ts → the muscle width (OpenSim's value).
double equilibriumFiberLength(const ThelenDeprecatedParams& p, double mt_length, double activation);

}  // namespace deprecated
}  // namespace sinew::muscles
