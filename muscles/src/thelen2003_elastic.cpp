// Elastic-tendon Thelen 2003 muscle (see thelen2003_elastic.hpp).
#include <sinew/muscles/thelen2003_elastic.hpp>

#include <algorithm>
#include <cmath>

namespace sinew::muscles {

namespace {
constexpr double kToe = 3.0, kFToe = 0.33;  // [Thelen2003] Eq. (1) (as thelen2003_curves.cpp)
}

ElasticTendonState calcElasticTendonState(const ThelenParams& p, double mt_length, double fiber_length,
                                          double activation) {
  ElasticTendonState s;
  const double l_min = minimumFiberLength(p);
  s.clamped = fiber_length <= l_min;
  s.fiber_length = std::max(fiber_length, l_min);
  const double h = muscleWidth(p);
  const double sin_phi = std::min(h / s.fiber_length, std::sin(p.maximum_pennation_angle));
  s.cos_pennation = std::sqrt(1.0 - sin_phi * sin_phi);
  s.tendon_length = mt_length - s.fiber_length * s.cos_pennation;
  s.tendon_strain = s.tendon_length / p.tendon_slack_length - 1.0;
  s.tendon_force = p.max_isometric_force * calcTendonForceStrain(p, s.tendon_strain);
  const double l_norm = s.fiber_length / p.optimal_fiber_length;
  s.fal = calcActiveForceLength(p, l_norm);
  s.fpe = calcPassiveForceLength(p, l_norm);
  const double a = clampActivation(p, activation);
  s.active_force = s.tendon_force / (p.max_isometric_force * s.cos_pennation) - s.fpe;
  s.norm_fiber_velocity = calcNormFiberVelocity(p, a, s.fal, s.active_force);  // OpenSim calcdlceN
  s.fiber_velocity = s.norm_fiber_velocity * p.max_contraction_velocity * p.optimal_fiber_length;
  if (s.clamped && s.fiber_velocity < 0) s.fiber_velocity = 0;
  return s;
}

double calcTendonElasticEnergy(const ThelenParams& p, double tendon_length) {
  const double e = tendon_length / p.tendon_slack_length - 1.0;
  if (e <= 0) return 0;
  const double e_toe = tendonToeStrain(p);
  const double c = kFToe / (std::exp(kToe) - 1.0);
  auto toe = [&](double x) { return c * (e_toe / kToe * (std::exp(kToe * x / e_toe) - 1.0) - x); };
  double integral;
  if (e <= e_toe) {
    integral = toe(e);
  } else {
    const double d = e - e_toe;
    integral = toe(e_toe) + 0.5 * tendonLinearStiffness(p) * d * d + kFToe * d;
  }
  return p.max_isometric_force * p.tendon_slack_length * integral;
}

double calcEquilibriumFiberLength(const ThelenParams& p, double mt_length, double mt_speed, double activation) {
  const double h = muscleWidth(p);
  const double l_min = minimumFiberLength(p);
  const double a = clampActivation(p, activation);
  // Slack tendon: l_f cos φ = l_mt − l_ts.
  const double along = mt_length - p.tendon_slack_length;
  double hi = along > 0 ? std::sqrt(h * h + along * along) : l_min;
  double lo = l_min;
  if (hi <= lo) return l_min;
  // Residual F_T − cos φ F_iso (â f_L f_V + f_PE) at fibre length l.
  auto residual = [&](double l) {
    const double sin_phi = std::min(h / l, std::sin(p.maximum_pennation_angle));
    const double cos_phi = std::sqrt(1.0 - sin_phi * sin_phi);
    const double lt = mt_length - l * cos_phi;
    const double e = lt / p.tendon_slack_length - 1.0;
    const double ln = l / p.optimal_fiber_length;
    const double fal = calcActiveForceLength(p, ln), fpe = calcPassiveForceLength(p, ln);
    // Velocity split by stiffness (tendon k_T along the tendon, fibre k_F along the fibre).
    const double kT = p.max_isometric_force * calcTendonForceStrainDerivative(p, e) / p.tendon_slack_length;
    const double kF = p.max_isometric_force *
                      (a * calcActiveForceLengthDerivative(p, ln) + calcPassiveForceLengthDerivative(p, ln)) /
                      p.optimal_fiber_length;
    const double den = kF * cos_phi + kT;
    const double vf = (e > 0 && std::abs(den) > 1e-12) ? mt_speed * kT / den : mt_speed;
    const double fv = calcForceVelocity(p, a, vf / (p.max_contraction_velocity * p.optimal_fiber_length));
    return p.max_isometric_force * calcTendonForceStrain(p, e) -
           cos_phi * p.max_isometric_force * (a * fal * fv + fpe);
  };
  // residual(lo) > 0 (stretched tendon) and residual(hi) <= 0 (slack tendon) bracket the root.
  if (residual(lo) <= 0) return lo;
  for (int it = 0; it < 200 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace sinew::muscles
