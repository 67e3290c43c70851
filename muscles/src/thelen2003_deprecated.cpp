// Thelen2003Muscle_Deprecated curves and fibre dynamics (see thelen2003_deprecated.hpp).
#include <sinew/muscles/thelen2003_deprecated.hpp>

#include <algorithm>
#include <cmath>

namespace sinew::muscles::deprecated {

namespace {
// [Thelen2003] Eq. (1) with the paper's rounded constants, as [OpenSim] calcTendonForce.
constexpr double kToe = 3.0, kFToe = 0.333333, kToeStrainRatio = 0.609, kLinTimesStrain = 1.712;
constexpr double kSlackStiffness = 0.001;  // f_T += 0.001 (1 + ε)
constexpr double kEps = 1e-6;              // [OpenSim] calcFiberVelocity epsilon
constexpr double kPi = 3.14159265358979323846;
}  // namespace

double activeForceLength(const ThelenDeprecatedParams& p, double l) {
  return std::exp(-(l - 1.0) * (l - 1.0) / p.KshapeActive);
}
double activeForceLengthDerivative(const ThelenDeprecatedParams& p, double l) {
  return -2.0 * (l - 1.0) / p.KshapeActive * activeForceLength(p, l);
}

double passiveForceLength(const ThelenDeprecatedParams& p, double l) {
  const double k = p.KshapePassive, e0 = p.FmaxMuscleStrain;
  if (l > 1.0 + e0) return 1.0 + (k / e0) * (l - (1.0 + e0));  // exp(k)/exp(k) = 1 at the junction
  return std::exp(k * (l - 1.0) / e0) / std::exp(k);
}
double passiveForceLengthDerivative(const ThelenDeprecatedParams& p, double l) {
  const double k = p.KshapePassive, e0 = p.FmaxMuscleStrain;
  if (l > 1.0 + e0) return k / e0;
  return (k / e0) * std::exp(k * (l - 1.0) / e0) / std::exp(k);
}

double tendonForceStrain(const ThelenDeprecatedParams& p, double e) {
  const double e_toe = kToeStrainRatio * p.FmaxTendonStrain, klin = kLinTimesStrain / p.FmaxTendonStrain;
  double f = 0;
  if (e > e_toe) f = klin * (e - e_toe) + kFToe;
  else if (e > 0) f = kFToe * (std::exp(kToe * e / e_toe) - 1.0) / (std::exp(kToe) - 1.0);
  return f + kSlackStiffness * (1.0 + e);
}
double tendonForceStrainDerivative(const ThelenDeprecatedParams& p, double e) {
  const double e_toe = kToeStrainRatio * p.FmaxTendonStrain, klin = kLinTimesStrain / p.FmaxTendonStrain;
  double d = 0;
  if (e > e_toe) d = klin;
  else if (e > 0) d = kFToe * kToe / e_toe * std::exp(kToe * e / e_toe) / (std::exp(kToe) - 1.0);
  return d + kSlackStiffness;
}

double tendonEnergy(const ThelenDeprecatedParams& p, double tendon_length) {
  const double e = tendon_length / p.tendon_slack_length - 1.0;
  const double e_toe = kToeStrainRatio * p.FmaxTendonStrain, klin = kLinTimesStrain / p.FmaxTendonStrain;
  const double c = kFToe / (std::exp(kToe) - 1.0);
  auto toe = [&](double x) { return c * (e_toe / kToe * (std::exp(kToe * x / e_toe) - 1.0) - x); };
  double integral = 0.5 * kSlackStiffness * (1.0 + e) * (1.0 + e);  // ∫_{-1}^{ε} 0.001(1+x) dx
  if (e > e_toe) integral += toe(e_toe) + 0.5 * klin * (e - e_toe) * (e - e_toe) + kFToe * (e - e_toe);
  else if (e > 0) integral += toe(e);
  return p.max_isometric_force * p.tendon_slack_length * integral;
}

double maxContractionVelocity(const ThelenDeprecatedParams& p, double a) {
  return a < 1.0 ? p.Vmax0 + a * (p.Vmax - p.Vmax0) : p.Vmax;
}

double normFiberVelocity(const ThelenDeprecatedParams& p, double activation, double fal, double F) {
  const double a = std::max(activation, kEps);
  const double Fa = a * fal, d = p.damping, Af = p.Af, Flen = p.Flen;
  auto concentric = [&](double f) { return (f - Fa) / (Fa + f / Af + d); };
  auto eccentric = [&](double f) { return (f - Fa) / ((2.0 + 2.0 / Af) * (Fa * Flen - f) / (Flen - 1.0) + d); };
  if (F < Fa) {
    if (F >= 0) return concentric(F);
    const double v0 = concentric(0.0), v1 = concentric(kEps);  // chord slope, as OpenSim
    return v0 + F * (v1 - v0) / kEps;
  }
  const double F0 = 0.95 * Fa * Flen;
  if (F < F0) return eccentric(F);
  const double F1 = (0.95 + kEps) * Fa * Flen;
  const double v0 = eccentric(F0), v1 = eccentric(F1);
  return v0 + (v1 - v0) / (F1 - F0) * (F - F0);
}

double activationDerivative(const ThelenDeprecatedParams& p, double a, double u) {
  return (u - a) / (u >= a ? p.activation_time_constant : p.deactivation_time_constant);
}

double pennationAngle(const ThelenDeprecatedParams& p, double fiber_length) {
  if (fiber_length < 2.220446049250313e-16) return 0.0;
  const double v = p.optimal_fiber_length * std::sin(p.pennation_angle_at_optimal) / fiber_length;
  if (!(v > 0.0)) return 0.0;
  if (v >= 1.0) return kPi / 2.0;
  return std::asin(v);
}

State calcState(const ThelenDeprecatedParams& p, double mt_length, double mt_speed, double fiber_length,
                double activation) {
  State s;
  const double lo = p.optimal_fiber_length;
  const double ln = fiber_length / lo;
  s.cos_pennation = std::cos(pennationAngle(p, fiber_length));
  const double tendon_length = mt_length - fiber_length * s.cos_pennation;
  s.tendon_strain = tendon_length / p.tendon_slack_length - 1.0;
  const double ft = tendonForceStrain(p, s.tendon_strain);
  s.tendon_force = p.max_isometric_force * ft;
  s.fal = activeForceLength(p, ln);
  s.fpe = passiveForceLength(p, ln);
  const double vmax = maxContractionVelocity(p, activation) * lo;  // [m/s]
  constexpr double kRoundoff = 1e-12;
  if (std::abs(s.cos_pennation) < kRoundoff) {
    if (std::abs(ft) < kRoundoff) {
      s.norm_fiber_velocity = 0;
    } else {
      const double h = mt_length - p.tendon_slack_length, w = lo * std::sin(p.pennation_angle_at_optimal);
      const double ca = std::cos(pennationAngle(p, std::sqrt(h * h + w * w)));
      s.norm_fiber_velocity = mt_speed / (vmax * ca);
    }
  } else {
    s.norm_fiber_velocity = normFiberVelocity(p, activation, s.fal, ft / s.cos_pennation - s.fpe);
  }
  s.fiber_velocity = s.norm_fiber_velocity * vmax;
  return s;
}

double equilibriumFiberLength(const ThelenDeprecatedParams& p, double mt_length, double activation) {
  const double w = p.optimal_fiber_length * std::sin(p.pennation_angle_at_optimal);
  const double along = mt_length - p.tendon_slack_length;
  if (along <= 0) return w;  // OpenSim: length < tendon slack length → fibre length = muscle width
  auto residual = [&](double l) {
    const double ca = std::cos(pennationAngle(p, l));
    const double e = (mt_length - l * ca) / p.tendon_slack_length - 1.0;
    const double ln = l / p.optimal_fiber_length;
    return tendonForceStrain(p, e) - (activation * activeForceLength(p, ln) + passiveForceLength(p, ln)) * ca;
  };
  double lo = std::max(w, 1e-9 * p.optimal_fiber_length);   // φ = 90°: the tendon takes l_mt, r > 0
  double hi = std::sqrt(w * w + along * along);              // slack tendon
  if (residual(hi) >= 0) return hi;
  if (residual(lo) <= 0) return lo;
  for (int it = 0; it < 200 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace sinew::muscles::deprecated
