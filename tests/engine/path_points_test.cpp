// ConditionalPathPoint / MovingPathPoint in the engine: lengths by hand, moment
// arms = -dL/dq (central differences, with the conditional point in and out of
// the path and the moving point's coordinate clamped), Ldot = -R^T u, and the
// muscle force element's generalized forces = R T (including the mobility
// forces of the moving point's motion in its body).
#include "engine/fixtures.hpp"
#include "../common/finite_difference.hpp"

#include <sinew/engine/engine.hpp>
#include <sinew/engine/errors.hpp>
#include <sinew/models/function.hpp>

#include <gtest/gtest.h>


using namespace sinew::engine;
namespace models = sinew::models;

namespace {

constexpr double kCondMin = 0.3, kCondMax = 1.0;      // q_elbow range of the conditional point
constexpr double kElbowMin = -1.0, kElbowMax = 2.0;   // q_elbow range (the moving point clamps to it)

models::FunctionPtr ySpline() {
  return models::makeSimmSpline({-1, 0, 1, 2, 3}, {0.0, -0.02, -0.035, -0.04, -0.03});
}

// twoLinkArm with a fourth muscle "cm": origin on upper, a conditional via point
// on upper (q_elbow in [0.3, 1]), a moving point on lower (x, y of q_elbow, z of
// q_shoulder), insertion on lower.
models::PathPoint point(const std::string& name, const std::string& body, const models::Vec3& location) {
  models::PathPoint p;
  p.name = name;
  p.body = body;
  p.location = location;
  return p;
}

models::Model armWithVariablePoints() {
  models::Model m = sinew::engine::testing::twoLinkArm();
  m.joints[1].coordinate->range_min = kElbowMin;
  m.joints[1].coordinate->range_max = kElbowMax;
  models::Muscle mu = m.muscles[0];
  mu.name = "cm";
  models::PathPoint o = point("o", "upper", {0.02, -0.05, 0.01});
  models::PathPoint c = point("c", "upper", {0.045, -0.26, 0.0});
  c.condition_coordinate = "q_elbow";
  c.condition_min = kCondMin;
  c.condition_max = kCondMax;
  models::PathPoint mv = point("mv", "lower", {0, 0, 0});
  mv.location_functions = {models::makeLinear(0.02, 0.01), ySpline(), models::makeLinear(0.06, 0.004)};
  mv.location_coordinates = {"q_elbow", "q_elbow", "q_shoulder"};
  models::PathPoint i = point("i", "lower", {0.01, -0.12, 0.0});
  mu.path = {o, c, mv, i};
  m.muscles.push_back(mu);
  return m;
}

Eigen::VectorXd vec2(double a, double b) {
  Eigen::VectorXd v(2);
  v << a, b;
  return v;
}

double lengthAt(Engine& e, const Eigen::VectorXd& q, int muscle) {
  e.setFrame(0, q, Eigen::VectorXd::Zero(q.size()), false);
  return e.muscleLengths()[muscle];
}

// Length of "cm" by hand: the points' ground positions through Simbody.
double handLength(Engine& e, const Eigen::VectorXd& q) {
  e.setFrame(0, q, Eigen::VectorXd::Zero(2));
  const SimTK::State& s = e.state();
  const double qs = q[0], qe = q[1], qe_c = std::clamp(qe, kElbowMin, kElbowMax);
  auto G = [&](const std::string& body, const SimTK::Vec3& p) {
    return e.matter().getMobilizedBody(e.assembly().bodyIndex(body, "test")).findStationLocationInGround(s, p);
  };
  std::vector<SimTK::Vec3> pts;
  pts.push_back(G("upper", {0.02, -0.05, 0.01}));
  if (qe >= kCondMin && qe <= kCondMax) pts.push_back(G("upper", {0.045, -0.26, 0.0}));
  pts.push_back(G("lower", {0.02 * qe_c + 0.01, ySpline()->value(qe_c), 0.06 * qs + 0.004}));
  pts.push_back(G("lower", {0.01, -0.12, 0.0}));
  double L = 0;
  for (size_t k = 0; k + 1 < pts.size(); ++k) L += (pts[k + 1] - pts[k]).norm();
  return L;
}

// Frames: conditional point in the path, out of it, and the moving point clamped.
const std::vector<Eigen::VectorXd>& frames() {
  static const std::vector<Eigen::VectorXd> f{vec2(0.35, 0.6), vec2(-0.3, 1.4), vec2(0.2, 2.3), vec2(0.1, -0.2)};
  return f;
}

}  // namespace

TEST(PathPoints, LengthEqualsHandComputation) {
  Engine e(armWithVariablePoints());
  ASSERT_EQ(e.numMuscles(), 4);
  ASSERT_TRUE(e.paths()[3].hasVariablePoints());
  EXPECT_FALSE(e.paths()[0].hasVariablePoints());
  for (const auto& q : frames()) {
    const double L = handLength(e, q);
    EXPECT_NEAR(e.muscleLengths()[3], L, 1e-15) << "q = " << q.transpose();
    const bool present = q[1] >= kCondMin && q[1] <= kCondMax;
    EXPECT_EQ(e.pathState(3).p_G.size(), present ? 4u : 3u);
  }
  // OpenSim's ConditionalPathPoint::isActive: the range widened by 1e-5.
  e.setFrame(0, vec2(0.1, kCondMax + 0.9e-5), Eigen::VectorXd::Zero(2));
  EXPECT_EQ(e.pathState(3).p_G.size(), 4u);
  e.setFrame(0, vec2(0.1, kCondMax + 1.1e-5), Eigen::VectorXd::Zero(2));
  EXPECT_EQ(e.pathState(3).p_G.size(), 3u);
}

TEST(PathPoints, MomentArmsMatchFiniteDifferenceOfLength) {
  Engine e(armWithVariablePoints());
  for (const auto& q : frames()) {
    e.setFrame(0, q, Eigen::VectorXd::Zero(2));
    const Eigen::MatrixXd R = e.momentArms();
    for (int i = 0; i < e.numMuscles(); ++i)
      for (int j = 0; j < 2; ++j) {
        auto L = [&](double x) {
          Eigen::VectorXd qq = q;
          qq[j] = x;
          return lengthAt(e, qq, i);
        };
        if ((i == 1 || i == 2) && j == 0) {  // monoarticular elbow muscles at the shoulder
          EXPECT_NEAR(R(j, i), 0.0, 1e-15);
          continue;
        }
        EXPECT_TRUE(sinew::testing::checkDerivative(L, q[j], -R(j, i), 1e-5, 1e-7, 1e-11))
            << e.muscleNames()[i] << " / " << e.coordinateNames()[j] << " at q = " << q.transpose();
      }
    // The moving point's z follows the shoulder: "cm" (on upper and lower only)
    // still has a shoulder moment arm.
    EXPECT_GT(std::abs(R(0, 3)), 1e-6);
  }
}

TEST(PathPoints, LengtheningSpeedIsMinusMomentArmsTimesSpeeds) {
  Engine e(armWithVariablePoints());
  const Eigen::VectorXd u = vec2(0.9, -2.3);
  for (const auto& q : frames()) {
    e.setFrame(0, q, u);
    const Eigen::VectorXd Ldot = e.muscleLengtheningSpeeds();
    const Eigen::VectorXd expected = -e.momentArms().transpose() * u;
    EXPECT_LT((Ldot - expected).norm(), 1e-14) << "q = " << q.transpose();
    auto L = [&](double t) { return lengthAt(e, q + t * u, 3); };
    EXPECT_TRUE(sinew::testing::checkDerivative(L, 0.0, Ldot[3], 1e-6, 1e-7, 1e-11)) << "q = " << q.transpose();
  }
}

TEST(PathPoints, GeneralizedForcesAreMomentArmsTimesTension) {
  Engine e(armWithVariablePoints());
  for (const auto& q : frames()) {
    e.setFrame(0, q, vec2(0.4, -0.7));
    const Eigen::VectorXd T = (Eigen::VectorXd(4) << 200, 0, 90, 310).finished();
    e.setMuscleTensions(T);
    const SimTK::State& s = e.state();
    e.system().realize(s, SimTK::Stage::Dynamics);
    SimTK::Vector_<SimTK::SpatialVec> F = e.system().getRigidBodyForces(s, SimTK::Stage::Dynamics);
    const auto& grav = e.assembly().gravity().getBodyForces(s);
    for (int b = 0; b < F.size(); ++b) F[b] -= grav[b];
    SimTK::Vector tau;
    e.matter().multiplyBySystemJacobianTranspose(s, F, tau);
    tau += e.system().getMobilityForces(s, SimTK::Stage::Dynamics);
    const Eigen::VectorXd expected = e.momentArms() * T;
    for (int j = 0; j < 2; ++j)
      EXPECT_NEAR(tau[e.assembly().coordinates()[j].u_index], expected[j], 1e-12) << "q = " << q.transpose();

    // Same through inverse dynamics: residual without tensions minus with = R T.
    SimTK::Vector udot(s.getNU(), 0.0), r1, r0;
    const auto& all = e.system().getRigidBodyForces(s, SimTK::Stage::Dynamics);
    e.matter().calcResidualForceIgnoringConstraints(s, e.system().getMobilityForces(s, SimTK::Stage::Dynamics), all,
                                                    udot, r1);
    e.setMuscleTensions(Eigen::VectorXd::Zero(4));
    e.system().realize(s, SimTK::Stage::Dynamics);
    e.matter().calcResidualForceIgnoringConstraints(s, e.system().getMobilityForces(s, SimTK::Stage::Dynamics),
                                                    e.system().getRigidBodyForces(s, SimTK::Stage::Dynamics), udot, r0);
    for (int j = 0; j < 2; ++j) {
      const int ui = e.assembly().coordinates()[j].u_index;
      EXPECT_NEAR(r0[ui] - r1[ui], expected[j], 1e-12) << "q = " << q.transpose();
    }
  }
}

TEST(PathPoints, ObstacleOfADroppedPointsSegmentWrapsTheMergedSegment) {
  // A sphere assigned (range 2 3) to segment c -> mv; with c out of the path it
  // belongs to o -> mv, which passes through it.
  models::Model m = armWithVariablePoints();
  models::WrapObject w;
  w.name = "ball";
  w.body = "upper";
  w.shape = models::WrapShape::Sphere;
  w.radius = 0.012;
  m.wrap_objects.push_back(w);
  models::PathWrap pw;
  pw.name = "pw";
  pw.wrap_object = "ball";
  pw.range = {2, 3};
  Engine e0(m);  // without the obstacle
  m.muscles[3].wraps.push_back(pw);
  Engine e(m);
  ASSERT_EQ(e.wrapAssignments().size(), 1u);
  EXPECT_EQ(e.wrapAssignments()[0].segment, 1);
  // Put the ball on the straight line o -> mv at q = (0.1, 1.5), where c is out.
  const Eigen::VectorXd q = vec2(0.1, 1.5);
  e0.setFrame(0, q, Eigen::VectorXd::Zero(2));
  const auto& ps0 = e0.pathState(3);
  ASSERT_EQ(ps0.p_G.size(), 3u);
  const SimTK::Vec3 mid_G = 0.5 * (ps0.p_G[0] + ps0.p_G[1]);
  const auto& mb = e0.matter().getMobilizedBody(e0.assembly().bodyIndex("upper", "test"));
  const SimTK::Vec3 mid_B = mb.findStationAtGroundPoint(e0.state(), mid_G);
  // Offset the centre a little off the line so the wrap is well defined.
  const SimTK::Vec3 off = SimTK::UnitVec3(SimTK::cross(ps0.p_G[1] - ps0.p_G[0], SimTK::Vec3(0, 0, 1)));
  const SimTK::Vec3 centre_B = mid_B + mb.getBodyRotation(e0.state()).transpose() * (0.004 * off);
  m.wrap_objects.back().translation = {centre_B[0], centre_B[1], centre_B[2]};
  Engine e2(m);
  e2.setFrame(0, q, Eigen::VectorXd::Zero(2));
  ASSERT_TRUE(e2.pathDiagnostics(3).converged) << e2.pathDiagnostics(3).message;
  EXPECT_TRUE(e2.pathDiagnostics(3).in_contact.at(0));
  EXPECT_GT(e2.muscleLengths()[3], e0.muscleLengths()[3] + 1e-5);
  // Moment arms stay exact with the wrap on the merged segment.
  const Eigen::MatrixXd R = e2.momentArms();
  for (int j = 0; j < 2; ++j) {
    auto L = [&](double x) {
      Eigen::VectorXd qq = q;
      qq[j] = x;
      return lengthAt(e2, qq, 3);
    };
    EXPECT_TRUE(sinew::testing::checkDerivative(L, q[j], -R(j, 3), 1e-6, 1e-5, 1e-9)) << e2.coordinateNames()[j];
  }
}

TEST(PathPoints, UnknownCoordinateIsAModelError) {
  models::Model m = armWithVariablePoints();
  m.muscles[3].path[1].condition_coordinate = "knee";
  try {
    Engine e(m);
    ADD_FAILURE() << "expected ModelError";
  } catch (const ModelError& err) {
    EXPECT_NE(std::string(err.what()).find("unknown coordinate 'knee'"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("path point 2 ('c')"), std::string::npos) << err.what();
  }
}

TEST(PathPoints, Gait10dof18muscKneeMuscles) {
  const std::string file = std::string(SINEW_DATA_DIR) + "/gait/gait10dof18musc/subject01.osim";
  Engine e(models::readOsim(file));
  const int knee = e.assembly().findCoordinate("knee_angle_r");
  ASSERT_GE(knee, 0);
  Eigen::VectorXd q(e.numCoordinates());
  for (int j = 0; j < e.numCoordinates(); ++j) q[j] = e.assembly().coordinates()[j].default_value;
  for (const double qk : {-0.2, -1.2}) {  // in and out of the conditional ranges
    q[knee] = qk;
    e.setFrame(0, q, Eigen::VectorXd::Zero(q.size()));
    const Eigen::MatrixXd R = e.momentArms();
    for (int i = 0; i < e.numMuscles(); ++i) {
      const std::string& name = e.muscleNames()[static_cast<size_t>(i)];
      if (!e.paths()[static_cast<size_t>(i)].hasVariablePoints() || name.substr(name.size() - 2) != "_r") continue;
      auto L = [&](double x) {
        Eigen::VectorXd qq = q;
        qq[knee] = x;
        return lengthAt(e, qq, i);
      };
      if (R(knee, i) == 0) {  // does not cross the knee
        EXPECT_NEAR(L(qk + 1e-4), L(qk - 1e-4), 1e-13) << name;
        continue;
      }
      EXPECT_TRUE(sinew::testing::checkDerivative(L, qk, -R(knee, i), 1e-6, 1e-5, 1e-9))
          << name << " at knee " << qk;
    }
  }
}
