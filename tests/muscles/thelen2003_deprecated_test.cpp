// Thelen2003Muscle_Deprecated curves (muscles/thelen2003_deprecated.hpp) against
// values computed by hand from the equations of OpenSim's
// Actuators/Thelen2003Muscle_Deprecated.cpp ([Thelen2003] Eqs. (1)-(3), (6)-(7)),
// and their derivatives against central finite differences.
#include "sinew/muscles/thelen2003_deprecated.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "../common/finite_difference.hpp"

namespace m = sinew::muscles;
namespace d = sinew::muscles::deprecated;
using sinew::testing::checkDerivative;

namespace {

// arm26 TRIlong with the class defaults (Vmax 10, Vmax0 5, damping 0.05, ...).
m::ThelenDeprecatedParams triLong() {
  m::ThelenDeprecatedParams p;
  p.max_isometric_force = 798.52;
  p.optimal_fiber_length = 0.134;
  p.tendon_slack_length = 0.143;
  p.pennation_angle_at_optimal = 0.20943951;
  return p;
}

TEST(ThelenDeprecated, ActiveForceLengthByHand) {
  const auto p = triLong();
  EXPECT_DOUBLE_EQ(d::activeForceLength(p, 1.0), 1.0);
  EXPECT_NEAR(d::activeForceLength(p, 1.2), 0.9231163463866358, 1e-15);  // exp(-0.04/0.5)
  EXPECT_NEAR(d::activeForceLength(p, 0.8), 0.9231163463866358, 1e-15);  // symmetric
  for (double l : {0.5, 0.9, 1.05, 1.3, 1.7})  // not at the peak (zero slope)
    EXPECT_TRUE(checkDerivative([&](double x) { return d::activeForceLength(p, x); }, l,
                                d::activeForceLengthDerivative(p, l), 1e-6))
        << "l " << l;
}

TEST(ThelenDeprecated, PassiveForceLengthByHand) {
  const auto p = triLong();  // k_PE = 4, strain 0.6
  EXPECT_NEAR(d::passiveForceLength(p, 1.0), 0.01831563888873418, 1e-15);  // e^0/e^4: not 0 at l_opt
  EXPECT_NEAR(d::passiveForceLength(p, 1.3), 0.1353352832366127, 1e-15);   // e^2/e^4
  EXPECT_NEAR(d::passiveForceLength(p, 1.6), 1.0, 1e-15);                  // e^4/e^4
  EXPECT_NEAR(d::passiveForceLength(p, 1.7), 1.0 + 4.0 / 0.6 * 0.1, 1e-14);  // linear tail
  EXPECT_GT(d::passiveForceLength(p, 0.8), 0.0);  // the deprecated model never goes slack
  // C1 at the junction l = 1.6: the slopes of both branches are k_PE/strain.
  EXPECT_NEAR(d::passiveForceLengthDerivative(p, 1.6 - 1e-12), d::passiveForceLengthDerivative(p, 1.6 + 1e-12), 1e-9);
  for (double l : {0.7, 1.0, 1.3, 1.59, 1.8})
    EXPECT_TRUE(checkDerivative([&](double x) { return d::passiveForceLength(p, x); }, l,
                                d::passiveForceLengthDerivative(p, l), 1e-6))
        << "l " << l;
}

TEST(ThelenDeprecated, TendonForceStrainByHand) {
  const auto p = triLong();  // eps0 = 0.033: toe strain 0.020097, k_lin 51.878787...
  const double e_toe = 0.609 * 0.033;
  EXPECT_NEAR(d::tendonForceStrain(p, -0.01), 0.001 * 0.99, 1e-15);  // slack: only 0.001 (1 + eps)
  EXPECT_NEAR(d::tendonForceStrain(p, 0.01),
              0.333333 * (std::exp(3 * 0.01 / e_toe) - 1) / (std::exp(3.0) - 1) + 0.001 * 1.01, 1e-15);
  EXPECT_NEAR(d::tendonForceStrain(p, 0.01), 0.06125380114823954, 1e-14);
  EXPECT_NEAR(d::tendonForceStrain(p, 0.033), 1.003758, 1e-12);  // 1.712/0.033 * 0.012903 + 0.333333 + 0.001033
  // Continuous at the toe (the rounded constants make it C0 only approximately C1).
  EXPECT_NEAR(d::tendonForceStrain(p, e_toe - 1e-12), d::tendonForceStrain(p, e_toe + 1e-12), 1e-9);
  for (double e : {-0.02, 0.005, 0.015, 0.03, 0.05})
    EXPECT_TRUE(checkDerivative([&](double x) { return d::tendonForceStrain(p, x); }, e,
                                d::tendonForceStrainDerivative(p, e), 1e-7))
        << "strain " << e;
}

TEST(ThelenDeprecated, TendonEnergyDerivativeIsTendonForce) {
  const auto p = triLong();
  for (double e : {-0.05, 0.005, 0.015, 0.03, 0.05}) {
    const double lt = p.tendon_slack_length * (1 + e);
    EXPECT_TRUE(checkDerivative([&](double x) { return d::tendonEnergy(p, x); }, lt,
                                p.max_isometric_force * d::tendonForceStrain(p, e), 1e-7, 1e-6, 1e-6))
        << "strain " << e;
  }
  EXPECT_NEAR(d::tendonEnergy(p, 0.0), 0.0, 1e-15);
}

TEST(ThelenDeprecated, FiberVelocityByHand) {
  const auto p = triLong();  // Af 0.3, Flen 1.8, damping 0.05
  EXPECT_NEAR(d::normFiberVelocity(p, 1, 1, 1.0), 0.0, 1e-15);  // isometric
  EXPECT_NEAR(d::normFiberVelocity(p, 1, 1, 0.5), -0.5 / (1 + 0.5 / 0.3 + 0.05), 1e-15);
  EXPECT_NEAR(d::normFiberVelocity(p, 1, 1, 0.5), -0.18404907975460122, 1e-15);
  EXPECT_NEAR(d::normFiberVelocity(p, 0.5, 0.8, 0.2), -0.17910447761194026, 1e-15);  // Fa = 0.4
  // Eccentric: b = (2 + 2/0.3)(1.8 - 1.5)/0.8 = 3.25, v = 0.5/(3.25 + 0.05).
  EXPECT_NEAR(d::normFiberVelocity(p, 1, 1, 1.5), 0.1515151515151515, 1e-15);
  // Linear extrapolations are continuous at F = 0 and at F = 0.95 a f_L Flen and monotone.
  const double Fe = 0.95 * 0.7 * 1.8;
  EXPECT_NEAR(d::normFiberVelocity(p, 0.7, 1, -1e-12), d::normFiberVelocity(p, 0.7, 1, 1e-12), 1e-9);
  EXPECT_NEAR(d::normFiberVelocity(p, 0.7, 1, Fe - 1e-12), d::normFiberVelocity(p, 0.7, 1, Fe + 1e-12), 1e-6);
  double prev = -1e300;
  for (double F = -0.5; F < 2.0; F += 0.01) {
    const double v = d::normFiberVelocity(p, 0.7, 1, F);
    EXPECT_GT(v, prev) << "F " << F;
    prev = v;
  }
  // Zero activation is raised to 1e-6 (finite velocity, no division by zero).
  EXPECT_TRUE(std::isfinite(d::normFiberVelocity(p, 0, 1, 0.1)));
}

TEST(ThelenDeprecated, VmaxAndActivationByHand) {
  const auto p = triLong();
  EXPECT_DOUBLE_EQ(d::maxContractionVelocity(p, 0.0), 5.0);
  EXPECT_DOUBLE_EQ(d::maxContractionVelocity(p, 0.5), 7.5);
  EXPECT_DOUBLE_EQ(d::maxContractionVelocity(p, 1.0), 10.0);
  EXPECT_DOUBLE_EQ(d::activationDerivative(p, 0.2, 1.0), 0.8 / 0.01);   // tau_act, constant
  EXPECT_DOUBLE_EQ(d::activationDerivative(p, 0.2, 0.0), -0.2 / 0.04);  // tau_deact, constant
  EXPECT_DOUBLE_EQ(d::activationDerivative(p, 0.9, 0.1), -0.8 / 0.04);
}

TEST(ThelenDeprecated, PennationAndEquilibrium) {
  const auto p = triLong();
  EXPECT_NEAR(d::pennationAngle(p, p.optimal_fiber_length), p.pennation_angle_at_optimal, 1e-12);
  const double w = p.optimal_fiber_length * std::sin(p.pennation_angle_at_optimal);
  EXPECT_DOUBLE_EQ(d::pennationAngle(p, 0.9 * w), M_PI / 2);
  EXPECT_DOUBLE_EQ(d::equilibriumFiberLength(p, 0.9 * p.tendon_slack_length, 0.5), w);  // OpenSim: muscle width
  for (double a : {0.01, 0.3, 1.0})
    for (double lm : {0.9, 1.0, 1.2}) {
      const double l_mt = p.tendon_slack_length + lm * p.optimal_fiber_length;
      const double lf = d::equilibriumFiberLength(p, l_mt, a);
      const d::State s = d::calcState(p, l_mt, 0.0, lf, a);
      // Tendon force = fibre force along the tendon, so the fibre does not move.
      const double fibre = (a * s.fal + s.fpe) * s.cos_pennation * p.max_isometric_force;
      EXPECT_NEAR(s.tendon_force, fibre, 1e-6 * p.max_isometric_force) << "a " << a << " lm " << lm;
      EXPECT_NEAR(s.fiber_velocity, 0.0, 1e-7) << "a " << a << " lm " << lm;
      EXPECT_GT(s.tendon_strain, 0.0);
      // Stretching the tendon (shorter fibre) makes the fibre lengthen, and vice versa.
      EXPECT_GT(d::calcState(p, l_mt, 0.0, lf - 1e-4, a).fiber_velocity, 0.0);
      EXPECT_LT(d::calcState(p, l_mt, 0.0, lf + 1e-4, a).fiber_velocity, 0.0);
    }
}

}  // namespace
