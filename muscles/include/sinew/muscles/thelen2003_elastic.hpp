// Thelen 2003 muscle with an elastic tendon, fibre length as the state (OpenSim 4
// Thelen2003Muscle with ignore_tendon_compliance = false): given the
// musculotendon length l_mt, the fibre length l_f and the activation a,
//   sin φ = h / l_f,  l_t = l_mt − l_f cos φ,  ε = l_t / l_ts − 1       (fixed width)
//   F_T = F_iso f_T(ε)                                  [Thelen2003] Eq. (1)
//   F̃ = F_T / (F_iso cos φ) − f_PE(l̃)                  (active fibre force, normalised)
//   ṽ = calcNormFiberVelocity(â, f_L(l̃), F̃)            [Thelen2003] Eqs. (6)–(7)
//   dl_f/dt = ṽ v_max l_opt                             (OpenSim calcdlceN)
// The fibre is clamped at minimumFiberLength(): there, dl_f/dt is not allowed
// to be negative (OpenSim isFiberStateClamped).
// References: thelen2003.hpp.
#pragma once

#include <sinew/muscles/thelen2003.hpp>

namespace sinew::muscles {

/// Quantities of an elastic-tendon muscle at (l_mt, l_f, a).
struct ElasticTendonState {
  double fiber_length = 0;      ///< l_f [m] (clamped at minimumFiberLength())
  double cos_pennation = 1;
  double tendon_length = 0;     ///< l_t [m]
  double tendon_strain = 0;     ///< ε
  double tendon_force = 0;      ///< F_T [N]: the musculotendon tension on the skeleton
  double fal = 0, fpe = 0;      ///< f_L(l̃), f_PE(l̃)
  double active_force = 0;      ///< F̃ = â f_L f_V (normalised)
  double norm_fiber_velocity = 0;  ///< ṽ
  double fiber_velocity = 0;    ///< dl_f/dt [m/s], + lengthening
  bool clamped = false;
};

ElasticTendonState calcElasticTendonState(const ThelenParams& p, double mt_length, double fiber_length,
                                          double activation);

/// Tendon elastic energy E_t = F_iso l_ts ∫₀^ε f_T(e) de [J] (closed form of the
/// toe exponential and the linear branch of [Thelen2003] Eq. (1)); 0 for ε ≤ 0.
/// dE_t/dl_t = F_T.
double calcTendonElasticEnergy(const ThelenParams& p, double tendon_length);

/// Fibre length at which the fibre and tendon forces balance,
///   F_T(l_f) = cos φ F_iso (â f_L f_V(ṽ) + f_PE)   with ṽ from the velocity split
///   v_f = v_mt k_T / (k_F cos φ + k_T)   (tendon / fibre stiffness, as OpenSim's
/// Thelen2003Muscle::computeInitialFiberEquilibrium), by bisection between the
/// minimum fibre length and the slack-tendon length (tolerance 1e-12 m).
double calcEquilibriumFiberLength(const ThelenParams& p, double mt_length, double mt_speed, double activation);

}  // namespace sinew::muscles
