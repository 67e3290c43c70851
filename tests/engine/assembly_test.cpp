// Model assembly and inverse dynamics on a small two-link arm.
#include "engine/fixtures.hpp"

#include <sinew/engine/engine.hpp>
#include <sinew/engine/errors.hpp>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

using namespace sinew::engine;
using sinew::engine::testing::twoLinkArm;

namespace {

Eigen::Matrix3d toEigen(const SimTK::Rotation& R) {
  Eigen::Matrix3d E;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) E(i, j) = R.asMat33()(i, j);
  return E;
}

// Body-fixed XYZ rotation, written independently of Simbody.
Eigen::Matrix3d xyz(const sinew::models::Vec3& a) {
  return (Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

}  // namespace

TEST(Assembly, NamesAndIndices) {
  Engine e(twoLinkArm());
  ASSERT_EQ(e.numCoordinates(), 2);
  EXPECT_EQ(e.coordinateNames()[0], "q_shoulder");
  EXPECT_EQ(e.coordinateNames()[1], "q_elbow");
  EXPECT_EQ(e.assembly().findCoordinate("q_elbow"), 1);
  EXPECT_EQ(e.assembly().findCoordinate("nope"), -1);
  EXPECT_EQ(e.assembly().bodyName(SimTK::MobilizedBodyIndex(2)), "lower");
  EXPECT_EQ(e.numMuscles(), 3);
  // Defaults are in the state.
  EXPECT_DOUBLE_EQ(e.assembly().defaultState().getQ()[e.assembly().coordinates()[1].q_index], 0.5);
}

TEST(Assembly, PinRotatesChildOffsetFrameAboutJointAxis) {
  const auto model = twoLinkArm();
  Engine e(model);
  Eigen::VectorXd q(2), u = Eigen::VectorXd::Zero(2);
  q << 0.7, -1.1;
  e.setFrame(0, q, u);
  const auto& s = e.state();
  // Ground orientation of each child offset frame: parent's offset frame rotated by q about the axis.
  Eigen::Matrix3d R_G_parent = Eigen::Matrix3d::Identity();  // ground body
  for (int j = 0; j < 2; ++j) {
    const auto& J = model.joints[j];
    const auto& info = e.assembly().joints()[j];
    const Eigen::Vector3d axis(J.axis[0], J.axis[1], J.axis[2]);
    const Eigen::Matrix3d R_G_pof = R_G_parent * xyz(J.parent_frame.orientation);
    const Eigen::Matrix3d expected = R_G_pof * Eigen::AngleAxisd(q[j], axis).toRotationMatrix();
    const SimTK::Rotation R_GB = e.matter().getMobilizedBody(info.mobod).getBodyRotation(s);
    const Eigen::Matrix3d R_G_B = toEigen(R_GB);
    const Eigen::Matrix3d got = R_G_B * xyz(J.child_frame.orientation);
    EXPECT_LT((got - expected).norm(), 1e-12) << J.name;
    // The joint centre coincides on both sides.
    const SimTK::Vec3 pP = e.matter().getMobilizedBody(info.parent_mobod).findStationLocationInGround(
        s, toVec3(J.parent_frame.translation));
    const SimTK::Vec3 pC =
        e.matter().getMobilizedBody(info.mobod).findStationLocationInGround(s, toVec3(J.child_frame.translation));
    EXPECT_LT((pP - pC).norm(), 1e-14) << J.name;
    R_G_parent = R_G_B;
  }
}

TEST(Assembly, MassPropertiesShiftedToBodyOrigin) {
  // Kinetic energy from Simbody vs 1/2 m |v_c|^2 + 1/2 w.I_c w from the COM inertia.
  const auto model = twoLinkArm();
  Engine e(model);
  Eigen::VectorXd q(2), u(2);
  q << 0.3, 0.9;
  u << 1.3, -2.1;
  e.setFrame(0, q, u);
  const auto& s = e.state();
  double ke = 0;
  for (int b = 0; b < 2; ++b) {
    const auto& body = model.bodies[b];
    const auto& mb = e.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(b + 1));
    const SimTK::Vec3 vc = mb.findStationVelocityInGround(s, toVec3(body.com));
    const SimTK::Vec3 w_B = mb.getBodyRotation(s).transpose() * mb.getBodyAngularVelocity(s);
    const auto& I = body.inertia;
    Eigen::Matrix3d Ic;
    Ic << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
    const Eigen::Vector3d w(w_B[0], w_B[1], w_B[2]);
    ke += 0.5 * body.mass * vc.normSqr() + 0.5 * w.dot(Ic * w);
  }
  const double ke_simbody = e.matter().calcKineticEnergy(s);
  EXPECT_GT(ke, 0.1);
  EXPECT_NEAR(ke_simbody, ke, 1e-12 * ke);
}

TEST(InverseDynamics, SinglePendulumMatchesClosedForm) {
  // One link about ground z through its origin, COM at (0, -d, 0): tau = I_o qdd + m g d sin q.
  sinew::models::Model m;
  m.name = "pendulum";
  const double mass = 1.7, d = 0.3, Izz = 0.02, g = 9.81;
  m.gravity = {0, -g, 0};
  m.bodies = {{"link", mass, {0, -d, 0}, {0.015, 0.005, Izz, 0, 0, 0}}};
  sinew::models::Joint j;
  j.name = "pin";
  j.type = sinew::models::JointType::Pin;
  j.parent_frame = {"ground_offset", "ground", {0, 1, 0}, {0, 0, 0}};
  j.child_frame = {"link_offset", "link", {0, 0, 0}, {0, 0, 0}};
  j.axis = {0, 0, 1};
  j.coordinate = sinew::models::Coordinate{};
  j.coordinate->name = "theta";
  m.joints = {j};
  Engine e(m);
  for (double q : {0.0, 0.4, -1.2, 2.5}) {
    Eigen::VectorXd Q(1), U(1), A(1), tau;
    Q << q;
    U << 3.0;  // no Coriolis term for a single pin
    A << -4.0;
    e.setFrame(0, Q, U);
    e.calcInverseDynamics(A, tau);
    const double expected = (Izz + mass * d * d) * A[0] + mass * g * d * std::sin(q);
    EXPECT_NEAR(tau[0], expected, 1e-12) << "q = " << q;
  }
}

TEST(InverseDynamics, ForwardDynamicsReproducesAccelerations) {
  // Independent check: applying tau as mobility forces with gravity gives back udot.
  Engine e(twoLinkArm());
  Eigen::VectorXd q(2), u(2), udot(2), tau;
  q << -0.4, 1.2;
  u << 0.8, -1.5;
  udot << 2.0, -3.0;
  e.setFrame(0, q, u);
  e.calcInverseDynamics(udot, tau);
  const auto& s = e.state();
  e.system().realize(s, SimTK::Stage::Dynamics);
  SimTK::Vector f(s.getNU(), 0.0), udot_fd;
  SimTK::Vector_<SimTK::SpatialVec> A_GB;
  for (int j = 0; j < 2; ++j) f[e.assembly().coordinates()[j].u_index] = tau[j];
  e.matter().calcAccelerationIgnoringConstraints(s, f, e.assembly().gravity().getBodyForces(s), udot_fd, A_GB);
  for (int j = 0; j < 2; ++j)
    EXPECT_NEAR(udot_fd[e.assembly().coordinates()[j].u_index], udot[j], 1e-10);
}

TEST(Assembly, BadModelsNameTheCulprit) {
  auto m = twoLinkArm();
  m.joints[1].parent_frame.body = "nowhere";
  try {
    Engine e(m);
    FAIL() << "expected ModelError";
  } catch (const ModelError& err) {
    EXPECT_NE(std::string(err.what()).find("joint 'elbow'"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("nowhere"), std::string::npos) << err.what();
  }
  auto m2 = twoLinkArm();
  m2.muscles[1].path[2].body = "ghost";
  try {
    Engine e(m2);
    FAIL() << "expected ModelError";
  } catch (const ModelError& err) {
    EXPECT_NE(std::string(err.what()).find("muscle 'ext'"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("path point 3"), std::string::npos) << err.what();
  }
}
