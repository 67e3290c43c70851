// Thelen 2003 curves, activation dynamics and rigid-tendon kinematics.
#include "sinew/muscles/thelen2003.hpp"

#include "sinew/models/model.hpp"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "../common/finite_difference.hpp"

namespace m = sinew::muscles;
using sinew::testing::checkDerivative;

namespace {

// arm26 TRIlong (docs/arm26_model.md §5) with the OpenSim 4 defaults.
m::ThelenParams triLong() {
  m::ThelenParams p;
  p.max_isometric_force = 798.52;
  p.optimal_fiber_length = 0.134;
  p.tendon_slack_length = 0.143;
  p.pennation_angle_at_optimal = 0.20943951;
  return p;
}
// arm26 BICshort: not pennated.
m::ThelenParams bicShort() {
  m::ThelenParams p;
  p.max_isometric_force = 435.56;
  p.optimal_fiber_length = 0.1321;
  p.tendon_slack_length = 0.1923;
  return p;
}

constexpr double kTight = 1e-14;  // identities hold to rounding

}  // namespace

// ---------------------------------------------------------------- identities
TEST(Thelen2003Curves, Identities) {
  const m::ThelenParams p = triLong();
  EXPECT_NEAR(m::calcActiveForceLength(p, 1.0), 1.0, kTight);
  EXPECT_NEAR(m::calcActiveForceLengthDerivative(p, 1.0), 0.0, kTight);
  EXPECT_EQ(m::calcPassiveForceLength(p, 1.0), 0.0);
  EXPECT_EQ(m::calcPassiveForceLength(p, 0.7), 0.0);
  EXPECT_NEAR(m::calcPassiveForceLength(p, 1.0 + p.FmaxMuscleStrain), 1.0, kTight);
  EXPECT_EQ(m::calcTendonForceStrain(p, 0.0), 0.0);
  EXPECT_EQ(m::calcTendonForceStrain(p, -0.01), 0.0);
  EXPECT_NEAR(m::calcTendonForceStrain(p, p.FmaxTendonStrain), 1.0, kTight);
  EXPECT_NEAR(m::calcTendonForceStrain(p, m::tendonToeStrain(p)), 0.33, kTight);
  for (double a : {0.01, 0.3, 1.0}) {
    EXPECT_NEAR(m::calcForceVelocity(p, a, 0.0), 1.0, kTight) << "a = " << a;
    // ṽ(F = a f_L) = 0 in Thelen's native form
    EXPECT_NEAR(m::calcNormFiberVelocity(p, a, 0.8, a * 0.8), 0.0, kTight);
    // maximum shortening speed (0.25 + 0.75a) v_max gives zero force
    EXPECT_NEAR(m::calcForceVelocity(p, a, -(0.25 + 0.75 * a)), 0.0, kTight);
    EXPECT_EQ(m::calcForceVelocity(p, a, -2.0), 0.0);  // clamped like OpenSim's max(0, fv)
  }
}

// --------------------------------------------------------- hand-computed values
// Reference numbers evaluated by hand (Python) from the formulas in thelen2003.hpp.
TEST(Thelen2003Curves, HandComputedValues) {
  const m::ThelenParams p = triLong();  // γ = 0.5, k_PE = 4, ε₀ᴹ = 0.6, ε₀ = 0.033, A_f = 0.3, F_len = 1.8
  EXPECT_NEAR(m::calcActiveForceLength(p, 1.5), 0.6065306597126334, 1e-15);
  EXPECT_NEAR(m::calcActiveForceLength(p, 0.7), 0.835270211411272, 1e-15);
  EXPECT_NEAR(m::calcPassiveForceLength(p, 1.3), 0.11920292202211756, 1e-15);
  EXPECT_NEAR(m::tendonToeStrain(p), 0.02008431274990403, 1e-15);
  EXPECT_NEAR(m::tendonLinearStiffness(p), 51.874901197767976, 1e-11);
  EXPECT_NEAR(m::calcTendonForceStrain(p, 0.01), 0.059714002009785425, 1e-15);
  EXPECT_NEAR(m::calcTendonForceStrain(p, 0.03), 0.844375296406696, 1e-13);
  EXPECT_NEAR(m::calcForceVelocity(p, 1.0, -0.5), 0.1875, 1e-15);
  EXPECT_NEAR(m::calcForceVelocity(p, 1.0, 0.1), 1.416, 1e-14);
  EXPECT_NEAR(m::calcForceVelocity(p, 0.5, -0.3), 0.2, 1e-15);
}

// f_V is the exact inverse of Thelen's native ṽ(F) (OpenSim calcdlceN), which is
// an independent implementation of the same relation.
TEST(Thelen2003Curves, ForceVelocityInvertsNativeForm) {
  const m::ThelenParams p = triLong();
  int checked = 0;
  for (double a : {0.01, 0.2, 0.6, 1.0})
    for (double fal : {0.3, 1.0})
      for (double v = -0.99 * (0.25 + 0.75 * a); v < 1.5; v += 0.037) {
        const double fv = m::calcForceVelocity(p, a, v);
        ASSERT_GT(fv, 0.0);
        EXPECT_NEAR(m::calcNormFiberVelocity(p, a, fal, a * fal * fv), v, 1e-12)
            << "a = " << a << " fal = " << fal << " v = " << v;
        ++checked;
      }
  EXPECT_GT(checked, 200);
}

// ---------------------------------------------------------------- continuity
TEST(Thelen2003Curves, ContinuityAtJunctions) {
  const m::ThelenParams p = triLong();
  const double d = 1e-9;
  // Tendon toe/linear junction: value and slope (C¹)
  const double e_toe = m::tendonToeStrain(p);
  EXPECT_NEAR(m::calcTendonForceStrain(p, e_toe - d), m::calcTendonForceStrain(p, e_toe + d),
              1e-6);
  EXPECT_NEAR(m::calcTendonForceStrainDerivative(p, e_toe * (1 - 1e-12)),
              m::calcTendonForceStrainDerivative(p, e_toe * (1 + 1e-12)), 1e-8);
  // Force–velocity linear-extrapolation threshold: value and slope (C¹)
  for (double a : {0.05, 1.0}) {
    const double c = 0.25 + 0.75 * a;
    const double K = c * (p.Flen - 1) / (2 + 2 / p.Af);
    const double f_th = p.fv_linear_extrap_threshold * p.Flen;
    const double v_th = K * (f_th - 1) / (p.Flen - f_th);
    EXPECT_NEAR(m::calcForceVelocity(p, a, v_th), f_th, 1e-12);
    EXPECT_NEAR(m::calcForceVelocity(p, a, v_th - d), m::calcForceVelocity(p, a, v_th + d), 1e-6);
    EXPECT_NEAR(m::calcForceVelocityDerivative(p, a, v_th * (1 - 1e-10)),
                m::calcForceVelocityDerivative(p, a, v_th * (1 + 1e-10)), 1e-6);
    // native form: slope continuous at the threshold force too
    const double F_th = f_th * a * 0.9;
    EXPECT_NEAR(m::calcNormFiberVelocityDerivative(p, a, 0.9, F_th * (1 - 1e-12)),
                m::calcNormFiberVelocityDerivative(p, a, 0.9, F_th * (1 + 1e-12)), 1e-6);
    // isometric point: value continuous, slopes differ (Thelen Eq. (7) branches):
    // concentric c/(1+1/A_f) vs eccentric c/(2+2/A_f), i.e. exactly a factor 2
    EXPECT_NEAR(m::calcForceVelocity(p, a, -d), m::calcForceVelocity(p, a, d), 1e-7);  // slope ≤ 10/c
    const double s_con = m::calcForceVelocityDerivative(p, a, -1e-14);
    const double s_ecc = m::calcForceVelocityDerivative(p, a, 0.0);
    EXPECT_NEAR(s_con, (1 + 1 / p.Af) / c, 1e-9);
    EXPECT_NEAR(s_ecc, 2 * (1 + 1 / p.Af) / c, 1e-9);
  }
  // Passive curve starts at zero with zero slope from the left, k_PE/ε₀ᴹ/(e^k−1) from the right
  EXPECT_NEAR(m::calcPassiveForceLength(p, 1 + d), 0.0, 1e-9);
}

// ----------------------------------------------------- finite-difference derivatives
TEST(Thelen2003Curves, DerivativesMatchFiniteDifferences) {
  const m::ThelenParams p = triLong();
  const double h = 1e-6;
  for (double l : {0.4, 0.8, 1.05, 1.3, 1.7}) {
    EXPECT_TRUE(checkDerivative([&](double x) { return m::calcActiveForceLength(p, x); }, l,
                                m::calcActiveForceLengthDerivative(p, l), h));
  }
  for (double l : {1.05, 1.3, 1.7}) {
    EXPECT_TRUE(checkDerivative([&](double x) { return m::calcPassiveForceLength(p, x); }, l,
                                m::calcPassiveForceLengthDerivative(p, l), h));
  }
  for (double e : {0.005, 0.015, 0.025, 0.033, 0.05}) {  // toe and linear region
    EXPECT_TRUE(checkDerivative([&](double x) { return m::calcTendonForceStrain(p, x); }, e,
                                m::calcTendonForceStrainDerivative(p, e), 1e-7));
  }
  for (double a : {0.05, 0.5, 1.0}) {
    // concentric, eccentric and both extrapolated branches (v_th ≈ 0.73 c)
    for (double v : {-0.7, -0.2, 0.05, 0.3, 0.9, 2.0}) {
      const double vv = v * (0.25 + 0.75 * a);
      EXPECT_TRUE(checkDerivative([&](double x) { return m::calcForceVelocity(p, a, x); }, vv,
                                  m::calcForceVelocityDerivative(p, a, vv), 1e-7))
          << "a = " << a;
    }
    for (double fv : {-0.3, 0.4, 1.3, 1.75, 2.2}) {
      const double fal = 0.7, F = a * fal * fv;
      EXPECT_TRUE(checkDerivative(
          [&](double x) { return m::calcNormFiberVelocity(p, a, fal, x); }, F,
          m::calcNormFiberVelocityDerivative(p, a, fal, F), 1e-7 * a))
          << "a = " << a << " fv = " << fv;
    }
  }
}

// ---------------------------------------------------------------- activation
TEST(Thelen2003Activation, OpenSim4FirstOrderModel) {
  const m::ThelenParams p = triLong();  // τ_act 0.01, τ_deact 0.04, a_min 0.01
  // activating: τ = τ_act (0.5 + 1.5 a)
  EXPECT_NEAR(m::calcActivationDerivative(p, 0.2, 0.8), 0.6 / (0.01 * (0.5 + 0.3)), 1e-10);
  // deactivating: τ = τ_deact / (0.5 + 1.5 a)
  EXPECT_NEAR(m::calcActivationDerivative(p, 0.8, 0.2), -0.6 * (0.5 + 1.2) / 0.04, 1e-10);
  // steady state, clamping of excitation and activation to [a_min, 1]
  EXPECT_EQ(m::calcActivationDerivative(p, 0.4, 0.4), 0.0);
  EXPECT_EQ(m::calcActivationDerivative(p, p.minimum_activation, 0.0), 0.0);
  EXPECT_EQ(m::calcActivationDerivative(p, 1.0, 1.5), 0.0);
  EXPECT_NEAR(m::calcActivationDerivative(p, 0.0, 0.5),
              m::calcActivationDerivative(p, p.minimum_activation, 0.5), 1e-12);
  EXPECT_EQ(m::clampActivation(p, -1.0), p.minimum_activation);
  EXPECT_EQ(m::clampActivation(p, 2.0), 1.0);
  // Deactivation is slower than activation for the same |u − a| at a = 0.5
  EXPECT_GT(std::abs(m::calcActivationDerivative(p, 0.5, 0.9)),
            std::abs(m::calcActivationDerivative(p, 0.5, 0.1)));
}

// ------------------------------------------------------- rigid-tendon kinematics
TEST(Thelen2003RigidTendon, PennationIdentities) {
  const m::ThelenParams p = triLong();
  const double h = m::muscleWidth(p);
  EXPECT_NEAR(h, p.optimal_fiber_length * std::sin(p.pennation_angle_at_optimal), kTight);
  for (double l_mt : {0.20, 0.25, 0.27, 0.30, 0.36}) {
    for (double v_mt : {-0.4, 0.0, 0.25}) {
      const m::RigidTendonKinematics k = m::calcRigidTendonKinematics(p, l_mt, v_mt);
      ASSERT_FALSE(k.clamped);
      EXPECT_NEAR(k.fiber_length * k.sin_pennation, h, 1e-15);                             // w = l_f sin φ
      EXPECT_NEAR(k.fiber_length * k.cos_pennation + p.tendon_slack_length, l_mt, 1e-15);  // l_mt
      EXPECT_NEAR(k.fiber_velocity, v_mt * k.cos_pennation, 1e-15);
      EXPECT_NEAR(k.norm_fiber_length, k.fiber_length / p.optimal_fiber_length, 1e-15);
      // time derivatives by finite differences along l_mt(t) = l_mt + v_mt t
      if (v_mt != 0.0) {
        auto lf = [&](double t) {
          return m::calcRigidTendonKinematics(p, l_mt + v_mt * t, v_mt).fiber_length;
        };
        auto phi = [&](double t) {
          return m::calcRigidTendonKinematics(p, l_mt + v_mt * t, v_mt).pennation_angle;
        };
        EXPECT_TRUE(checkDerivative(lf, 0.0, k.fiber_velocity, 1e-5));
        EXPECT_TRUE(checkDerivative(phi, 0.0, k.pennation_angular_velocity, 1e-5));
      }
    }
  }
  // at optimal fibre length the pennation is the optimal angle
  const double l_opt_mt = p.tendon_slack_length +
                          p.optimal_fiber_length * std::cos(p.pennation_angle_at_optimal);
  const m::RigidTendonKinematics k0 = m::calcRigidTendonKinematics(p, l_opt_mt, 0.0);
  EXPECT_NEAR(k0.pennation_angle, p.pennation_angle_at_optimal, 1e-12);
  EXPECT_NEAR(k0.norm_fiber_length, 1.0, 1e-12);
}

TEST(Thelen2003RigidTendon, ClampAtMaximumPennation) {
  const m::ThelenParams p = triLong();
  const double l_min = m::minimumFiberLength(p);
  EXPECT_NEAR(l_min * std::sin(p.maximum_pennation_angle), m::muscleWidth(p), 1e-15);
  // musculotendon shorter than tendon + l_min cos φ_max: fibre clamped
  const m::RigidTendonKinematics k = m::calcRigidTendonKinematics(p, p.tendon_slack_length, -0.1);
  EXPECT_TRUE(k.clamped);
  EXPECT_EQ(k.fiber_length, l_min);
  EXPECT_EQ(k.pennation_angle, p.maximum_pennation_angle);
  EXPECT_EQ(m::calcActiveFiberForceAlongTendon(p, k, 1.0), 0.0);
  const m::RigidTendonForces f = m::calcRigidTendonForces(p, p.tendon_slack_length, -0.1);
  EXPECT_EQ(f.active_per_activation, 0.0);
  EXPECT_EQ(f.passive, 0.0);
  // just above the clamp: pennation below but close to the maximum
  const double l_edge = p.tendon_slack_length + l_min * std::cos(p.maximum_pennation_angle);
  const m::RigidTendonKinematics k2 = m::calcRigidTendonKinematics(p, l_edge + 1e-6, 0.0);
  EXPECT_FALSE(k2.clamped);
  EXPECT_LT(k2.pennation_angle, p.maximum_pennation_angle);
  EXPECT_GT(k2.pennation_angle, p.maximum_pennation_angle - 1e-3);
}

TEST(Thelen2003RigidTendon, NonPennatedMuscle) {
  const m::ThelenParams p = bicShort();
  const m::RigidTendonKinematics k = m::calcRigidTendonKinematics(p, 0.33, 0.12);
  EXPECT_EQ(k.pennation_angle, 0.0);
  EXPECT_NEAR(k.fiber_length, 0.33 - p.tendon_slack_length, 1e-15);
  EXPECT_EQ(k.fiber_velocity, 0.12);
  EXPECT_EQ(k.pennation_angular_velocity, 0.0);
  EXPECT_TRUE(m::calcRigidTendonKinematics(p, p.tendon_slack_length - 0.01, 0.0).clamped);
}

// ----------------------------------------------------------------- forces
TEST(Thelen2003RigidTendon, ActiveAndPassiveForces) {
  const m::ThelenParams p = triLong();
  const double cos0 = std::cos(p.pennation_angle_at_optimal);
  const double l_opt_mt = p.tendon_slack_length + p.optimal_fiber_length * cos0;
  // isometric at optimal length: F_iso cos α₀, no passive force
  const m::RigidTendonForces f0 = m::calcRigidTendonForces(p, l_opt_mt, 0.0);
  EXPECT_NEAR(f0.active_per_activation, p.max_isometric_force * cos0, 1e-9);
  EXPECT_EQ(f0.passive, 0.0);
  EXPECT_EQ(m::calcRigidTendonForces(p, l_opt_mt, 0.3, false).active_per_activation,
            p.max_isometric_force);
  // per-activation force equals OpenSim's calcInextensibleTendonActiveFiberForce(s, 1.0)
  for (double l_mt : {0.22, 0.27, 0.33})
    for (double v_mt : {-0.5, 0.0, 0.4}) {
      const auto k = m::calcRigidTendonKinematics(p, l_mt, v_mt);
      const auto f = m::calcRigidTendonForces(p, l_mt, v_mt);
      EXPECT_NEAR(f.active_per_activation, m::calcActiveFiberForceAlongTendon(p, k, 1.0), 1e-10);
      EXPECT_NEAR(f.passive,
                  p.max_isometric_force * m::calcPassiveForceLength(p, k.norm_fiber_length) *
                      k.cos_pennation,
                  1e-10);
    }
  // shortening lowers, lengthening raises the force (f_V)
  EXPECT_LT(m::calcRigidTendonForces(p, l_opt_mt, -0.3).active_per_activation,
            f0.active_per_activation);
  EXPECT_GT(m::calcRigidTendonForces(p, l_opt_mt, 0.3).active_per_activation,
            f0.active_per_activation);
  // activation enters OpenSim's force through a and through f_V(ṽ; a)
  const auto k = m::calcRigidTendonKinematics(p, l_opt_mt, -0.3);
  const double fal = m::calcActiveForceLength(p, k.norm_fiber_length);
  EXPECT_NEAR(m::calcActiveFiberForceAlongTendon(p, k, 0.5),
              p.max_isometric_force * 0.5 * fal *
                  m::calcForceVelocity(p, 0.5, k.norm_fiber_velocity) * k.cos_pennation,
              1e-10);
}

TEST(Thelen2003RigidTendon, ForceDerivativesMatchFiniteDifferences) {
  const m::ThelenParams p = triLong();
  for (double l_mt : {0.23, 0.27, 0.34, 0.37})   // short, near optimal, passive region
    for (double v_mt : {-0.6, -0.1, 0.2, 1.3}) {  // concentric, eccentric, extrapolated
      const auto f = m::calcRigidTendonForces(p, l_mt, v_mt);
      auto active_l = [&](double x) {
        return m::calcRigidTendonForces(p, x, v_mt).active_per_activation;
      };
      auto active_v = [&](double x) {
        return m::calcRigidTendonForces(p, l_mt, x).active_per_activation;
      };
      EXPECT_TRUE(checkDerivative(active_l, l_mt, f.d_active_d_length, 1e-7, 1e-6, 1e-6))
          << "l_mt = " << l_mt << " v_mt = " << v_mt;
      EXPECT_TRUE(checkDerivative(active_v, v_mt, f.d_active_d_speed, 1e-7, 1e-6, 1e-6))
          << "l_mt = " << l_mt << " v_mt = " << v_mt;
      if (f.passive > 0) {
        auto passive_l = [&](double x) { return m::calcRigidTendonForces(p, x, v_mt).passive; };
        EXPECT_TRUE(checkDerivative(passive_l, l_mt, f.d_passive_d_length, 1e-7, 1e-6, 1e-6));
      }
    }
  EXPECT_GT(m::calcRigidTendonForces(p, 0.37, 0.0).passive, 0.0);  // passive branch was exercised
}

// ----------------------------------------------------------------- validation
TEST(Thelen2003Params, ValidationNamesMuscleAndProperty) {
  m::ThelenParams p = triLong();
  EXPECT_TRUE(p.isValid());
  EXPECT_NO_THROW(m::validate(p, "TRIlong"));
  p.optimal_fiber_length = -0.1;
  std::string why;
  EXPECT_FALSE(p.isValid(&why));
  EXPECT_NE(why.find("optimal_fiber_length"), std::string::npos) << why;
  try {
    m::validate(p, "TRIlong");
    FAIL() << "expected MuscleParameterError";
  } catch (const m::MuscleParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("TRIlong"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("optimal_fiber_length"), std::string::npos) << e.what();
  }
  m::ThelenParams q = triLong();
  q.fv_linear_extrap_threshold = 0.5;  // must exceed 1/Flen = 0.556
  EXPECT_FALSE(q.isValid(&why));
  EXPECT_NE(why.find("fv_linear_extrap_threshold"), std::string::npos) << why;
}

// ThelenParams mirrors models::MuscleParams: defaults and a full copy agree.
TEST(Thelen2003Params, CopiedFromModelDescription) {
  const sinew::models::MuscleParams defaults;
  const m::ThelenParams d = m::thelenParamsFrom(defaults);
  const m::ThelenParams own;
  EXPECT_EQ(d.max_contraction_velocity, own.max_contraction_velocity);
  EXPECT_EQ(d.activation_time_constant, own.activation_time_constant);
  EXPECT_EQ(d.deactivation_time_constant, own.deactivation_time_constant);
  EXPECT_EQ(d.FmaxTendonStrain, own.FmaxTendonStrain);
  EXPECT_EQ(d.FmaxMuscleStrain, own.FmaxMuscleStrain);
  EXPECT_EQ(d.KshapeActive, own.KshapeActive);
  EXPECT_EQ(d.KshapePassive, own.KshapePassive);
  EXPECT_EQ(d.Af, own.Af);
  EXPECT_EQ(d.Flen, own.Flen);
  EXPECT_EQ(d.fv_linear_extrap_threshold, own.fv_linear_extrap_threshold);
  EXPECT_EQ(d.maximum_pennation_angle, own.maximum_pennation_angle);
  EXPECT_EQ(d.minimum_activation, own.minimum_activation);
  sinew::models::MuscleParams mp;
  mp.max_isometric_force = 798.52;
  mp.optimal_fiber_length = 0.134;
  mp.tendon_slack_length = 0.143;
  mp.pennation_angle_at_optimal = 0.20943951;
  mp.Af = 0.25;
  mp.ignore_tendon_compliance = true;
  const m::ThelenParams p = m::thelenParamsFrom(mp);
  EXPECT_EQ(p.max_isometric_force, 798.52);
  EXPECT_EQ(p.optimal_fiber_length, 0.134);
  EXPECT_EQ(p.tendon_slack_length, 0.143);
  EXPECT_EQ(p.pennation_angle_at_optimal, 0.20943951);
  EXPECT_EQ(p.Af, 0.25);
  EXPECT_TRUE(p.ignore_tendon_compliance);
}
