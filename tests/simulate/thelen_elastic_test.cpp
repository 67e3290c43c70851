// Elastic-tendon Thelen 2003 muscle (muscles/thelen2003_elastic.hpp): the tendon
// energy's derivative is the tendon force (finite differences, shared helper),
// the equilibrium fibre length balances fibre and tendon, and its state
// derivative equals the velocity split it was solved for.
#include <gtest/gtest.h>

#include <sinew/models/model.hpp>
#include <sinew/muscles/thelen2003_elastic.hpp>

#include <cmath>
#include <string>

#include "../common/finite_difference.hpp"

namespace {

using namespace sinew;

muscles::ThelenParams biclong() {
  const models::Model model = models::readOsim(std::string(SINEW_DATA_DIR) + "/arm26/arm26.osim");
  for (const auto& m : model.muscles)
    if (m.name == "BIClong") return muscles::thelenParamsFrom(m.params);
  ADD_FAILURE() << "no BIClong";
  return {};
}

TEST(ThelenElastic, TendonEnergyDerivativeIsTendonForce) {
  const muscles::ThelenParams p = biclong();
  const double e_toe = muscles::tendonToeStrain(p);
  for (double strain : {0.3 * e_toe, 0.9 * e_toe, 1.5 * e_toe, 0.05}) {
    const double lt = p.tendon_slack_length * (1 + strain);
    const double force = p.max_isometric_force * muscles::calcTendonForceStrain(p, strain);
    EXPECT_TRUE(sinew::testing::checkDerivative(
        [&](double x) { return muscles::calcTendonElasticEnergy(p, x); }, lt, force, 1e-7, 1e-6, 1e-6))
        << "strain " << strain;
  }
  EXPECT_EQ(muscles::calcTendonElasticEnergy(p, 0.9 * p.tendon_slack_length), 0.0);
}

TEST(ThelenElastic, EquilibriumBalancesFibreAndTendon) {
  const muscles::ThelenParams p = biclong();
  const double l_mt = p.tendon_slack_length + 0.95 * p.optimal_fiber_length;
  for (double a : {0.05, 0.5, 1.0})
    for (double v_mt : {0.0, -0.2, 0.3}) {
      const double lf = muscles::calcEquilibriumFiberLength(p, l_mt, v_mt, a);
      const muscles::ElasticTendonState st = muscles::calcElasticTendonState(p, l_mt, lf, a);
      EXPECT_GT(st.tendon_strain, 0) << "a " << a;
      // Isometric (v_mt = 0): the fibre does not move; otherwise it takes its share of v_mt.
      if (v_mt == 0) {
        EXPECT_NEAR(st.fiber_velocity, 0, 1e-6) << "a " << a;
      } else {
        EXPECT_GT(st.fiber_velocity * v_mt, 0) << "a " << a << " v " << v_mt;
        EXPECT_LT(std::abs(st.fiber_velocity), std::abs(v_mt) / st.cos_pennation + 1e-9);
      }
      // The fibre force along the tendon equals the tendon force.
      const double fv = muscles::calcForceVelocity(p, muscles::clampActivation(p, a), st.norm_fiber_velocity);
      const double fibre = st.cos_pennation * p.max_isometric_force *
                           (muscles::clampActivation(p, a) * st.fal * fv + st.fpe);
      EXPECT_NEAR(fibre, st.tendon_force, 1e-6 * p.max_isometric_force) << "a " << a << " v " << v_mt;
    }
}

TEST(ThelenElastic, FibreVelocityFollowsForceImbalance) {
  // Shortening the fibre (stretching the tendon) at fixed l_mt raises the tendon
  // force above the fibre's isometric force: the fibre must lengthen, and vice versa.
  const muscles::ThelenParams p = biclong();
  const double l_mt = p.tendon_slack_length + 0.95 * p.optimal_fiber_length, a = 0.5;
  const double lf = muscles::calcEquilibriumFiberLength(p, l_mt, 0, a);
  EXPECT_GT(muscles::calcElasticTendonState(p, l_mt, lf - 1e-4, a).fiber_velocity, 0);
  EXPECT_LT(muscles::calcElasticTendonState(p, l_mt, lf + 1e-4, a).fiber_velocity, 0);
}

}  // namespace
