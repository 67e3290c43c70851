// Thelen 2003 normalised curves as OpenSim 4's Thelen2003Muscle evaluates them.
#include <cmath>
#include <sstream>

#include "sinew/muscles/thelen2003.hpp"

namespace sinew::muscles {
namespace {

constexpr double kHalfPi = 1.5707963267948966;
constexpr double kToe = 3.0;   // [Thelen2003] Eq. (1): exponential shape of the toe region
constexpr double kFToe = 0.33; // [Thelen2003] Eq. (1): normalised force at the toe/linear junction

// Concentric-or-eccentric branch of [Thelen2003] Eq. (7): b and db/dF.
struct Branch {
  double b, db;
};
Branch branchAt(const ThelenParams& p, double afl, double F) {
  const double af = p.Af, flen = p.Flen;
  if (F <= afl) return {afl + F / af, 1.0 / af};                     // concentric
  return {(2.0 + 2.0 / af) * (afl * flen - F) / (flen - 1.0),         // eccentric
          -(2.0 + 2.0 / af) / (flen - 1.0)};
}

}  // namespace

bool ThelenParams::isValid(std::string* why) const {
  std::ostringstream msg;
  auto fail = [&](const char* what) {
    if (why) *why = msg.str().empty() ? what : msg.str();
    return false;
  };
  auto check = [&](bool ok, const char* name, const char* expected, double got) {
    if (!ok) msg << name << ": expected " << expected << ", got " << got;
    return ok;
  };
  if (!check(std::isfinite(max_isometric_force) && max_isometric_force >= 0,
             "max_isometric_force", ">= 0", max_isometric_force) ||
      !check(std::isfinite(optimal_fiber_length) && optimal_fiber_length > 0,
             "optimal_fiber_length", "> 0", optimal_fiber_length) ||
      !check(std::isfinite(tendon_slack_length) && tendon_slack_length >= 0,
             "tendon_slack_length", ">= 0", tendon_slack_length) ||
      !check(pennation_angle_at_optimal >= 0 && pennation_angle_at_optimal < kHalfPi,
             "pennation_angle_at_optimal", "in [0, pi/2)", pennation_angle_at_optimal) ||
      !check(maximum_pennation_angle >= 0 && maximum_pennation_angle <= kHalfPi,
             "maximum_pennation_angle", "in [0, pi/2]", maximum_pennation_angle) ||
      !check(max_contraction_velocity > 0, "max_contraction_velocity", "> 0",
             max_contraction_velocity) ||
      !check(activation_time_constant > 0, "activation_time_constant", "> 0",
             activation_time_constant) ||
      !check(deactivation_time_constant > 0, "deactivation_time_constant", "> 0",
             deactivation_time_constant) ||
      !check(FmaxTendonStrain > 0, "FmaxTendonStrain", "> 0", FmaxTendonStrain) ||
      !check(FmaxMuscleStrain > 0, "FmaxMuscleStrain", "> 0", FmaxMuscleStrain) ||
      !check(KshapeActive > 0, "KshapeActive", "> 0", KshapeActive) ||
      !check(KshapePassive > 0, "KshapePassive", "> 0", KshapePassive) ||
      !check(Af > 0, "Af", "> 0", Af) || !check(Flen > 1, "Flen", "> 1", Flen) ||
      !check(fv_linear_extrap_threshold > 1.0 / Flen && fv_linear_extrap_threshold < 1.0,
             "fv_linear_extrap_threshold", "in (1/Flen, 1)", fv_linear_extrap_threshold) ||
      !check(minimum_activation >= 0 && minimum_activation < 1, "minimum_activation",
             "in [0, 1)", minimum_activation))
    return fail("invalid");
  return true;
}

void validate(const ThelenParams& p, const std::string& muscle_name) {
  std::string why;
  if (!p.isValid(&why))
    throw MuscleParameterError("Thelen2003 muscle '" + muscle_name + "': " + why);
}

// [Thelen2003] Eq. (3)
double calcActiveForceLength(const ThelenParams& p, double l) {
  const double x = l - 1.0;
  return std::exp(-x * x / p.KshapeActive);
}
double calcActiveForceLengthDerivative(const ThelenParams& p, double l) {
  const double x = l - 1.0;
  return -2.0 * x / p.KshapeActive * std::exp(-x * x / p.KshapeActive);
}

// [Thelen2003] Eq. (2), zero below optimal length as in OpenSim
double calcPassiveForceLength(const ThelenParams& p, double l) {
  if (l <= 1.0) return 0.0;
  return (std::exp(p.KshapePassive * (l - 1.0) / p.FmaxMuscleStrain) - 1.0) /
         (std::exp(p.KshapePassive) - 1.0);
}
double calcPassiveForceLengthDerivative(const ThelenParams& p, double l) {
  if (l <= 1.0) return 0.0;
  const double k = p.KshapePassive / p.FmaxMuscleStrain;
  return k * std::exp(k * (l - 1.0)) / (std::exp(p.KshapePassive) - 1.0);
}

// [Thelen2003] Eq. (1) with OpenSim's exact toe strain and linear stiffness
double tendonToeStrain(const ThelenParams& p) {
  const double e3 = std::exp(3.0);
  return 99.0 * p.FmaxTendonStrain * e3 / (166.0 * e3 - 67.0);
}
double tendonLinearStiffness(const ThelenParams& p) {
  return 0.67 / (p.FmaxTendonStrain - tendonToeStrain(p));
}
double calcTendonForceStrain(const ThelenParams& p, double e) {
  const double e_toe = tendonToeStrain(p);
  if (e > e_toe) return tendonLinearStiffness(p) * (e - e_toe) + kFToe;
  if (e > 0.0) return kFToe / (std::exp(kToe) - 1.0) * (std::exp(kToe * e / e_toe) - 1.0);
  return 0.0;
}
double calcTendonForceStrainDerivative(const ThelenParams& p, double e) {
  const double e_toe = tendonToeStrain(p);
  if (e > e_toe) return tendonLinearStiffness(p);
  if (e > 0.0) return kFToe / (std::exp(kToe) - 1.0) * (kToe / e_toe) * std::exp(kToe * e / e_toe);
  return 0.0;
}

// [Thelen2003] Eqs. (6)-(7), OpenSim calcdlceN: ṽ(F) with linear extrapolation
double calcNormFiberVelocity(const ThelenParams& p, double a, double fal, double F) {
  const double afl = a * fal;
  const double c = 0.25 + 0.75 * a;
  const double F_ecc = p.fv_linear_extrap_threshold * afl * p.Flen;
  if (F > 0.0 && F < F_ecc) {
    const Branch br = branchAt(p, afl, F);
    return c * (F - afl) / br.b;
  }
  const double F0 = (F <= 0.0) ? 0.0 : F_ecc;  // last point where Eq. (6) holds
  const Branch br = branchAt(p, afl, F0);
  const double v0 = c * (F0 - afl) / br.b;
  const double slope = c / br.b - c * (F0 - afl) / (br.b * br.b) * br.db;
  return v0 + slope * (F - F0);
}

double calcNormFiberVelocityDerivative(const ThelenParams& p, double a, double fal, double F) {
  const double afl = a * fal;
  const double c = 0.25 + 0.75 * a;
  const double F_ecc = p.fv_linear_extrap_threshold * afl * p.Flen;
  const double Fe = (F > 0.0 && F < F_ecc) ? F : (F <= 0.0 ? 0.0 : F_ecc);
  const Branch br = branchAt(p, afl, Fe);
  return c / br.b - c * (Fe - afl) / (br.b * br.b) * br.db;
}

// Closed-form inverse of calcNormFiberVelocity in f_V = F/(a f_L), per branch:
//   concentric  ṽ = c(f−1)/(1 + f/A_f)            ⇒ f = (c + ṽ)/(c − ṽ/A_f)
//   eccentric   ṽ = K(f−1)/(F_len − f), K = c(F_len−1)/(2+2/A_f)
//                                                  ⇒ f = (ṽ F_len + K)/(ṽ + K)
//   beyond f_th = threshold·F_len: ṽ = ṽ_th + K(F_len−1)/(F_len−f_th)² (f − f_th)
//   below ṽ = −c (f ≤ 0): clamped to 0 (OpenSim calcfvInv returns max(0, f)).
double calcForceVelocity(const ThelenParams& p, double a, double v) {
  const double c = 0.25 + 0.75 * a;
  if (v <= -c) return 0.0;
  if (v <= 0.0) return (c + v) / (c - v / p.Af);
  const double K = c * (p.Flen - 1.0) / (2.0 + 2.0 / p.Af);
  const double f_th = p.fv_linear_extrap_threshold * p.Flen;
  const double v_th = K * (f_th - 1.0) / (p.Flen - f_th);
  if (v < v_th) return (v * p.Flen + K) / (v + K);
  const double slope = K * (p.Flen - 1.0) / ((p.Flen - f_th) * (p.Flen - f_th));  // dṽ/df at f_th
  return f_th + (v - v_th) / slope;
}

double calcForceVelocityDerivative(const ThelenParams& p, double a, double v) {
  const double c = 0.25 + 0.75 * a;
  if (v <= -c) return 0.0;
  if (v < 0.0) {
    const double d = c - v / p.Af;
    return (d + (c + v) / p.Af) / (d * d);
  }
  const double K = c * (p.Flen - 1.0) / (2.0 + 2.0 / p.Af);
  const double f_th = p.fv_linear_extrap_threshold * p.Flen;
  const double v_th = K * (f_th - 1.0) / (p.Flen - f_th);
  if (v < v_th) return K * (p.Flen - 1.0) / ((v + K) * (v + K));
  return (p.Flen - f_th) * (p.Flen - f_th) / (K * (p.Flen - 1.0));
}

}  // namespace sinew::muscles
