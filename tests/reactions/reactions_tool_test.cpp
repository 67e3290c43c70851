// `sinew reactions` core on arm26: Newton–Euler balance of every body with the
// tutorial SO forces, equality with the pipeline's JointReaction output given
// the ID-consistent forces, and bad-input messages.
#include <sinew/engine/errors.hpp>
#include <sinew/engine/kinematics.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/engine/reactions_tool.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>

using namespace sinew;
using namespace sinew::engine;

namespace {

const std::string kArm26 = std::string(SINEW_DATA_DIR) + "/arm26/";
const std::string kSOForce =
    kArm26 + "reference-opensim-tutorial/StaticOptimization/PhysiologicalResults/arm26_StaticOptimization_force.sto";

SimTK::Vec3 v3(const Eigen::VectorXd& x, Eigen::Index at) { return {x[at], x[at + 1], x[at + 2]}; }

template <class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

}  // namespace

// Every body: child-side reaction of its own joint + parent-side reactions of its
// children's joints + gravity + muscle forces (+ generalized forces, which the
// reported reactions exclude) = m a_c and I_c alpha + w x I_c w.
TEST(Reactions, NewtonEulerBalanceWithTutorialSOForces) {
  const auto model = models::readOsim(kArm26 + "arm26.osim");
  Engine e(model);
  const auto motion = models::readStorage(kArm26 + "arm26_InverseKinematics_tutorial.mot");
  const FrameKinematics kin = kinematicsFromMotion(e, motion, /*in_degrees=*/true, std::nullopt);
  ASSERT_EQ(kin.time.size(), motion.rows());
  const ActuatorForces forces(e, models::readStorage(kSOForce));
  const auto& joints = e.assembly().joints();
  std::vector<ReactionRequest> req;
  for (const auto& J : joints) {
    req.push_back({J.name, ReactionBody::Child, ReactionFrame::Ground});
    req.push_back({J.name, ReactionBody::Parent, ReactionFrame::Ground});
  }
  const auto reactions = resolveReactions(e, req);

  double scale = 0, worst = 0;
  for (size_t k = 0; k < kin.time.size(); k += 12) {
    FrameKinematics one;
    one.time = {kin.time[k]};
    one.q = {kin.q[k]};
    one.u = {kin.u[k]};
    const auto r = runReactions(e, one, forces, reactions);
    ASSERT_EQ(r.reactions.rows(), 1u);
    Eigen::VectorXd out = Eigen::Map<const Eigen::VectorXd>(r.reactions.data[0].data(),
                                                            static_cast<Eigen::Index>(r.reactions.data[0].size()));
    const auto& s = e.state();
    const auto& matter = e.matter();
    const auto& applied = e.system().getRigidBodyForces(s, SimTK::Stage::Dynamics);  // gravity + muscles
    for (const auto& body : model.bodies) {
      const SimTK::MobilizedBodyIndex mbx = e.assembly().bodyIndex(body.name, "test");
      const auto& mb = matter.getMobilizedBody(mbx);
      const SimTK::Vec3 c_G = mb.findStationLocationInGround(s, toVec3(body.com));
      const SimTK::Vec3 o_G = mb.getBodyOriginLocation(s);
      SimTK::Vec3 f = applied[mbx][1];
      SimTK::Vec3 m = applied[mbx][0] - (c_G - o_G) % applied[mbx][1];
      for (size_t j = 0; j < joints.size(); ++j) {
        const JointInfo& J = joints[j];
        // reactions[2j] is on the child, reactions[2j+1] on the parent.
        Eigen::Index at = -1;
        if (J.mobod == mbx) at = 9 * static_cast<Eigen::Index>(2 * j);
        if (J.parent_mobod == mbx) at = 9 * static_cast<Eigen::Index>(2 * j + 1);
        if (at < 0) continue;
        const SimTK::Vec3 fr = v3(out, at), mr = v3(out, at + 3), pr = v3(out, at + 6);
        f += fr;
        m += mr + (pr - c_G) % fr;
        scale = std::max(scale, fr.norm());  // size of the terms that must cancel
      }
      const SimTK::Vec3 a_c = mb.findStationAccelerationInGround(s, toVec3(body.com));
      const SimTK::Vec3 w = mb.getBodyAngularVelocity(s), alpha = mb.getBodyAngularAcceleration(s);
      const auto& I = body.inertia;
      const SimTK::Mat33 Ic_B(I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2]);
      const SimTK::Mat33 R = mb.getBodyRotation(s).asMat33();
      const SimTK::Mat33 Ic_G = R * Ic_B * ~R;
      const SimTK::Vec3 df = body.mass * a_c - f;
      const SimTK::Vec3 dm = Ic_G * alpha + w % (Ic_G * w) - m;
      scale = std::max({scale, applied[mbx][1].norm()});
      worst = std::max({worst, df.norm(), dm.norm()});
    }
    // Forward dynamics really moved the arm (the SO forces are not the ID ones
    // for these unfiltered kinematics): accelerations are finite and nonzero.
    EXPECT_GT(r.udot[0].norm(), 0.0);
  }
  std::printf("Newton-Euler: worst residual %.3e N / N m, largest reaction or applied force %.3f N\n", worst, scale);
  EXPECT_GT(scale, 10.0);
  EXPECT_LT(worst, 1e-9) << "scale " << scale;
}

// With forces = the ID-consistent ones (SO muscle forces + the residual
// tau_ID - R T as generalized forces) and the pipeline's own q, u, the tool
// reproduces the pipeline's JointReaction table and the ID accelerations.
TEST(Reactions, EqualsPipelineWithIDConsistentForces) {
  const auto model = models::readOsim(kArm26 + "arm26.osim");
  const auto motion = models::readStorage(kArm26 + "arm26_InverseKinematics_tutorial.mot");
  PipelineOptions opt;  // 6 Hz, SO physiological, reactions all / child / ground
  const PipelineResult p = runPipeline(model, motion, /*in_degrees=*/true, opt);
  ASSERT_TRUE(p.so_ran);
  ASSERT_EQ(p.so_force.rows(), p.reactions.rows()) << "SO failed on some frames";

  Engine e(model);
  const int nc = e.numCoordinates(), nm = e.numMuscles();
  std::vector<bool> rotational;
  for (const auto& c : e.assembly().coordinates()) rotational.push_back(c.rotational);
  KinematicsOptions kopt;
  kopt.lowpass_hz = opt.lowpass_hz;
  const CoordinateTrajectories traj(motion, e.coordinateNames(), rotational, true, kopt);

  // States table: OpenSim 4 names for values, plain <coord>_u for speeds.
  models::Storage states;
  states.name = "states";
  states.source_file = "pipeline_states";
  for (const auto& c : e.assembly().coordinates()) states.labels.push_back("/jointset/" + c.joint + "/" + c.name + "/value");
  for (const auto& c : e.assembly().coordinates()) states.labels.push_back(c.name + "_u");
  models::Storage forces = p.so_force;
  forces.source_file = "pipeline_forces";
  for (const auto& c : e.assembly().coordinates()) forces.labels.push_back(c.name + "_moment");
  std::vector<Eigen::VectorXd> qdd_id;
  for (size_t k = 0; k < p.reactions.rows(); ++k) {
    const double t = p.reactions.time[k];
    ASSERT_EQ(p.so_force.time[k], t);
    Eigen::VectorXd q, qd, qdd;
    traj.eval(t, q, qd, qdd);
    qdd_id.push_back(qdd);
    states.time.push_back(t);
    std::vector<double> row(q.data(), q.data() + nc);
    row.insert(row.end(), qd.data(), qd.data() + nc);
    states.data.push_back(row);
    for (int j = 0; j < nc; ++j) {
      double tau = p.inverse_dynamics.data[k][j];
      for (int i = 0; i < nm; ++i) tau -= p.moment_arms[j].data[k][i] * p.so_force.data[k][i];
      forces.data[k].push_back(tau);
    }
  }

  const FrameKinematics kin = kinematicsFromStates(e, states);
  const auto reactions = resolveReactions(e, parseReactionRequests(e, "all", "child", "ground"));
  const ReactionsResult r = runReactions(e, kin, ActuatorForces(e, forces), reactions);
  ASSERT_EQ(r.reactions.labels, p.reactions.labels);
  ASSERT_EQ(r.reactions.rows(), p.reactions.rows());
  double worst = 0, scale = 0, worst_udot = 0;
  for (size_t k = 0; k < r.reactions.rows(); ++k) {
    EXPECT_EQ(r.reactions.time[k], p.reactions.time[k]);
    for (size_t c = 0; c < r.reactions.labels.size(); ++c) {
      worst = std::max(worst, std::abs(r.reactions.data[k][c] - p.reactions.data[k][c]));
      scale = std::max(scale, std::abs(p.reactions.data[k][c]));
    }
    worst_udot = std::max(worst_udot, (r.udot[k] - qdd_id[k]).cwiseAbs().maxCoeff());
  }
  std::printf("vs pipeline: max |diff| %.3e (largest entry %.3f), max |udot - qdd_ID| %.3e\n", worst, scale, worst_udot);
  EXPECT_GT(scale, 10.0);
  EXPECT_LT(worst, 1e-9 * scale) << "scale " << scale;
  EXPECT_LT(worst_udot, 1e-8);
}

TEST(Reactions, BadInputNamesFileAndColumn) {
  const auto model = models::readOsim(kArm26 + "arm26.osim");
  Engine e(model);
  EXPECT_NE(messageOf([&] { resolveReactions(e, parseReactionRequests(e, "r_knee", "child", "ground")); })
                .find("r_knee"),
            std::string::npos);
  EXPECT_THROW(parseReactionRequests(e, "r_shoulder,r_elbow", "child,parent,child", "ground"), InputError);
  EXPECT_THROW(parseReactionRequests(e, "all", "middle", "ground"), InputError);

  auto forces = models::readStorage(kSOForce);
  forces.labels[2] = "DELT1";
  const std::string fm = messageOf([&] { ActuatorForces(e, forces); });
  EXPECT_NE(fm.find("DELT1"), std::string::npos) << fm;
  EXPECT_NE(fm.find("arm26_StaticOptimization_force.sto"), std::string::npos) << fm;

  models::Storage states;
  states.source_file = "my_states.sto";
  states.labels = {"r_shoulder_elev", "r_shoulder_elev_u", "r_elbow_flex_speed"};
  states.time = {0};
  states.data = {{0, 0, 0}};
  const std::string sm = messageOf([&] { kinematicsFromStates(e, states); });
  EXPECT_NE(sm.find("my_states.sto"), std::string::npos) << sm;
  EXPECT_NE(sm.find("r_elbow_flex"), std::string::npos) << sm;
  EXPECT_THROW(kinematicsFromStates(e, states), InputError);

  // Forces file not covering the kinematics' times.
  const ActuatorForces af(e, models::readStorage(kSOForce));
  Eigen::VectorXd T, tau;
  EXPECT_THROW(af.at(2.0, T, tau), InputError);
  af.at(0.5, T, tau);  // interpolated between rows
  EXPECT_EQ(T.size(), e.numMuscles());
  EXPECT_GT(T.norm(), 0.0);
}
