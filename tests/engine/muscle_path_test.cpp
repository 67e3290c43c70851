// Muscle path kinematics and the muscle force element (straight paths; the
// wrapped cases are in wrapped_path_test.cpp).
#include "engine/fixtures.hpp"
#include "../common/finite_difference.hpp"

#include <sinew/engine/engine.hpp>
#include <sinew/engine/errors.hpp>

#include <gtest/gtest.h>

using namespace sinew::engine;
using sinew::engine::testing::twoLinkArm;

namespace {

double lengthAt(Engine& e, const Eigen::VectorXd& q, int muscle) {
  e.setFrame(0, q, Eigen::VectorXd::Zero(q.size()));
  return e.muscleLengths()[muscle];
}

// Power of the muscle force element's body forces (excluding gravity): sum F.V.
double muscleForcePower(Engine& e) {
  const auto& s = e.state();
  e.system().realize(s, SimTK::Stage::Dynamics);
  const auto& all = e.system().getRigidBodyForces(s, SimTK::Stage::Dynamics);
  const auto& grav = e.assembly().gravity().getBodyForces(s);
  double P = 0;
  for (int b = 0; b < e.matter().getNumBodies(); ++b) {
    const SimTK::SpatialVec F = all[b] - grav[b];
    const SimTK::SpatialVec& V = e.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(b)).getBodyVelocity(s);
    P += ~F[0] * V[0] + ~F[1] * V[1];
  }
  return P;
}

}  // namespace

TEST(MusclePath, StraightLengthIsSumOfSegments) {
  Engine e(twoLinkArm());
  const auto& ps = e.pathState(1);  // ext: 4 points, 3 segments
  ASSERT_EQ(ps.p_G.size(), 4u);
  double L = 0;
  for (int k = 0; k < 3; ++k) L += (ps.p_G[k + 1] - ps.p_G[k]).norm();
  EXPECT_NEAR(e.muscleLengths()[1], L, 1e-15);
  EXPECT_GT(L, 0.1);
}

TEST(MusclePath, MomentArmsMatchFiniteDifferenceOfLength) {
  Engine e(twoLinkArm());
  Eigen::VectorXd q(2);
  q << 0.35, 0.8;
  e.setFrame(0, q, Eigen::VectorXd::Zero(2));
  const Eigen::MatrixXd R = e.momentArms();
  for (int i = 0; i < e.numMuscles(); ++i)
    for (int j = 0; j < 2; ++j) {
      auto L = [&](double x) {
        Eigen::VectorXd qq = q;
        qq[j] = x;
        return lengthAt(e, qq, i);
      };
      if (e.muscleNames()[i] != "biart" && j == 0) {
        // Monoarticular elbow muscles: the shoulder does not change their length.
        EXPECT_NEAR(R(j, i), 0.0, 1e-15);
        continue;
      }
      EXPECT_TRUE(sinew::testing::checkDerivative(L, q[j], -R(j, i), 1e-5, 1e-7, 1e-11))
          << e.muscleNames()[i] << " / " << e.coordinateNames()[j];
    }
}

TEST(MusclePath, LengtheningSpeedIsMinusMomentArmsTimesSpeeds) {
  Engine e(twoLinkArm());
  Eigen::VectorXd q(2), u(2);
  q << -0.2, 1.4;
  u << 0.9, -2.3;
  e.setFrame(0, q, u);
  const Eigen::VectorXd Ldot = e.muscleLengtheningSpeeds();
  const Eigen::VectorXd expected = -e.momentArms().transpose() * u;
  EXPECT_LT((Ldot - expected).norm(), 1e-14);
  // And the time derivative of L along q + u t.
  for (int i = 0; i < e.numMuscles(); ++i) {
    auto L = [&](double t) { return lengthAt(e, q + t * u, i); };
    EXPECT_TRUE(sinew::testing::checkDerivative(L, 0.0, Ldot[i], 1e-6, 1e-7, 1e-11)) << e.muscleNames()[i];
  }
}

TEST(MuscleForce, PowerEqualsMinusTensionTimesLengtheningSpeed) {
  Engine e(twoLinkArm());
  Eigen::VectorXd q(2), u(2), T(3);
  q << 0.5, 0.6;
  u << -1.1, 1.7;
  T << 120, 340, 75;
  e.setFrame(0, q, u);
  e.setMuscleTensions(T);
  const double P = muscleForcePower(e);
  const double expected = -T.dot(e.muscleLengtheningSpeeds());
  EXPECT_GT(std::abs(expected), 1.0);
  EXPECT_NEAR(P, expected, 1e-11 * std::abs(expected));
}

TEST(MuscleForce, GeneralizedForcesAreMomentArmsTimesTension) {
  Engine e(twoLinkArm());
  Eigen::VectorXd q(2), T(3);
  q << 0.2, 1.0;
  T << 200, 0, 90;
  e.setFrame(0, q, Eigen::VectorXd::Zero(2));
  e.setMuscleTensions(T);
  const auto& s = e.state();
  e.system().realize(s, SimTK::Stage::Dynamics);
  SimTK::Vector_<SimTK::SpatialVec> F = e.system().getRigidBodyForces(s, SimTK::Stage::Dynamics);
  const auto& grav = e.assembly().gravity().getBodyForces(s);
  for (int b = 0; b < F.size(); ++b) F[b] -= grav[b];
  SimTK::Vector tau;
  e.matter().multiplyBySystemJacobianTranspose(s, F, tau);
  const Eigen::VectorXd expected = e.momentArms() * T;
  for (int j = 0; j < 2; ++j) EXPECT_NEAR(tau[e.assembly().coordinates()[j].u_index], expected[j], 1e-12);
  // Changing the tensions invalidates the cached forces.
  T.setZero();
  e.setMuscleTensions(T);
  e.system().realize(s, SimTK::Stage::Dynamics);
  const auto& F0 = e.system().getRigidBodyForces(s, SimTK::Stage::Dynamics);
  for (int b = 0; b < F0.size(); ++b) EXPECT_EQ((F0[b] - grav[b]).norm(), 0.0);
}

TEST(MusclePath, ObstacleGoesToRangeSegmentOrNearestSegment) {
  auto m = twoLinkArm();
  // Cylinder on the upper arm next to the ext muscle's middle segment (points 2-3).
  sinew::models::WrapObject w;
  w.name = "cyl";
  w.shape = sinew::models::WrapShape::Cylinder;
  w.body = "upper";
  w.translation = {-0.045, -0.24, 0.0};
  w.radius = 0.01;
  w.quadrant = "-x";
  m.wrap_objects.push_back(w);
  m.muscles[1].wraps.push_back({"ext_wrap", "cyl", "hybrid", {-1, -1}});
  m.muscles[0].wraps.push_back({"biart_wrap", "cyl", "hybrid", {1, 2}});
  EngineOptions opt;
  opt.path_solver = nullptr;  // assignment only
  Engine e(m, opt);
  ASSERT_EQ(e.wrapAssignments().size(), 2u);
  for (const auto& a : e.wrapAssignments()) {
    if (a.muscle == "ext") {
      EXPECT_EQ(a.segment, 1) << a.describe();
      EXPECT_FALSE(a.from_range);
    } else {
      EXPECT_EQ(a.segment, 0) << a.describe();
      EXPECT_TRUE(a.from_range);
    }
  }
  const auto& def = e.paths()[1];
  ASSERT_EQ(def.obstacles.size(), 1u);
  ASSERT_TRUE(def.obstacles[0].hint_S.has_value());
  EXPECT_DOUBLE_EQ((*def.obstacles[0].hint_S)[0], -0.01);

  // Bad range and unknown wrap object are named.
  auto bad = m;
  bad.muscles[0].wraps[0].range = {2, 7};
  EXPECT_THROW(Engine(bad, opt), ModelError);
  auto bad2 = m;
  bad2.muscles[0].wraps[0].wrap_object = "nope";
  try {
    Engine e2(bad2, opt);
    FAIL();
  } catch (const ModelError& err) {
    EXPECT_NE(std::string(err.what()).find("nope"), std::string::npos);
    EXPECT_NE(std::string(err.what()).find("biart"), std::string::npos);
  }
}
