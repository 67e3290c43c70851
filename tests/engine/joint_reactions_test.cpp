// Joint reactions: Newton-Euler balance of every body with inertia, gravity,
// muscle forces, reactions and the separately reported mobility forces.
#include "engine/fixtures.hpp"

#include <sinew/engine/errors.hpp>
#include <sinew/engine/joint_reactions.hpp>

#include <gtest/gtest.h>

using namespace sinew::engine;
using sinew::engine::testing::twoLinkArm;

namespace {

SimTK::Vec3 v3(const Eigen::VectorXd& x, int at) { return {x[at], x[at + 1], x[at + 2]}; }

}  // namespace

TEST(JointReactions, EveryBodyBalances) {
  const auto model = twoLinkArm();
  Engine e(model);
  Eigen::VectorXd q(2), u(2), T(3), tau(2);
  q << 0.4, 1.1;
  u << -0.7, 2.0;
  T << 150, 80, 260;
  tau << 3.5, -1.25;  // reserve-like generalized forces
  e.setFrame(0, q, u);
  e.setMuscleTensions(T);
  e.setMobilityForces(tau);
  const auto reactions = resolveReactions(e, {{"all", ReactionBody::Child, ReactionFrame::Ground}});
  ASSERT_EQ(reactions.size(), 2u);
  Eigen::VectorXd out;
  calcJointReactions(e, reactions, out);
  ASSERT_EQ(out.size(), 18);

  const auto& s = e.state();
  const auto& matter = e.matter();
  const auto& all = e.system().getRigidBodyForces(s, SimTK::Stage::Dynamics);  // gravity + muscles
  const auto& joints = e.assembly().joints();
  double scale = 0, worst = 0;
  for (int b = 0; b < 2; ++b) {
    const SimTK::MobilizedBodyIndex mbx(b + 1);
    const auto& mb = matter.getMobilizedBody(mbx);
    const auto& body = model.bodies[b];
    const SimTK::Vec3 c_G = mb.findStationLocationInGround(s, toVec3(body.com));
    const SimTK::Vec3 o_G = mb.getBodyOriginLocation(s);
    // Applied body forces (gravity + muscles) about the COM.
    SimTK::Vec3 f = all[mbx][1];
    SimTK::Vec3 m = all[mbx][0] - (c_G - o_G) % all[mbx][1];
    // Reactions (plus the mobility torques, which the reported reaction excludes).
    for (int j = 0; j < 2; ++j) {
      const JointInfo& J = joints[j];
      const double sign = J.mobod == mbx ? 1 : (J.parent_mobod == mbx ? -1 : 0);
      if (sign == 0) continue;
      const SimTK::Vec3 fr = v3(out, 9 * j), mr = v3(out, 9 * j + 3), pr = v3(out, 9 * j + 6);
      const SimTK::Vec3 axis_G =
          matter.getMobilizedBody(J.mobod).getBodyRotation(s) * SimTK::Vec3(J.X_BM.R().z());
      f += sign * fr;
      m += sign * (mr + tau[J.coordinate] * axis_G + (pr - c_G) % fr);
    }
    // Inertia: m a_c and I_c alpha + w x I_c w, in G.
    const SimTK::Vec3 a_c = mb.findStationAccelerationInGround(s, toVec3(body.com));
    const SimTK::Vec3 w = mb.getBodyAngularVelocity(s), alpha = mb.getBodyAngularAcceleration(s);
    const auto& I = body.inertia;
    const SimTK::Mat33 Ic_B(I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2]);
    const SimTK::Mat33 R = mb.getBodyRotation(s).asMat33();
    const SimTK::Mat33 Ic_G = R * Ic_B * ~R;
    const SimTK::Vec3 df = body.mass * a_c - f;
    const SimTK::Vec3 dm = Ic_G * alpha + w % (Ic_G * w) - m;
    scale = std::max({scale, f.norm(), m.norm(), body.mass * a_c.norm()});
    worst = std::max({worst, df.norm(), dm.norm()});
  }
  EXPECT_GT(scale, 10.0);
  EXPECT_LT(worst, 1e-9) << "scale " << scale;
}

TEST(JointReactions, ParentSideIsEqualAndOppositeAndFramesRotate) {
  Engine e(twoLinkArm());
  Eigen::VectorXd q(2), u(2), T(3);
  q << -0.3, 0.9;
  u << 0.5, -1.0;
  T << 100, 50, 20;
  e.setFrame(0, q, u);
  e.setMuscleTensions(T);
  const auto child_g = resolveReactions(e, {{"elbow", ReactionBody::Child, ReactionFrame::Ground}});
  const auto parent_g = resolveReactions(e, {{"elbow", ReactionBody::Parent, ReactionFrame::Ground}});
  // OpenSim's express_in_frame: "child" = the base body of the joint's child frame,
  // a joint-owned frame by path or name = that offset frame.
  const auto child_c = resolveReactions(e, {{"elbow", ReactionBody::Child, ReactionFrame::Child}});
  const auto child_o = resolveReactions(e, {{"elbow", ReactionBody::Child, ReactionFrame::Named, "elbow/lower_offset"}});
  const auto child_b = resolveReactions(e, {{"elbow", ReactionBody::Child, ReactionFrame::Named, "lower"}});
  EXPECT_EQ(child_g[0].label_prefix, "elbow_on_lower_in_ground");
  EXPECT_EQ(parent_g[0].label_prefix, "elbow_on_upper_in_ground");
  EXPECT_EQ(child_c[0].label_prefix, "elbow_on_lower_in_lower");
  EXPECT_EQ(child_o[0].label_prefix, "elbow_on_lower_in_lower_offset");
  EXPECT_EQ(child_b[0].label_prefix, "elbow_on_lower_in_lower");
  Eigen::VectorXd a, b, c, o, cb;
  calcJointReactions(e, child_g, a);
  calcJointReactions(e, parent_g, b);
  calcJointReactions(e, child_c, c);
  calcJointReactions(e, child_o, o);
  calcJointReactions(e, child_b, cb);
  EXPECT_GT(a.head<3>().norm(), 1.0);
  EXPECT_LT((a.head<6>() + b.head<6>()).norm(), 1e-12);  // pin: same centre on both sides
  EXPECT_LT((a.tail<3>() - b.tail<3>()).norm(), 1e-14);
  EXPECT_NEAR(a.head<3>().norm(), c.head<3>().norm(), 1e-12);
  EXPECT_NEAR(a.head<3>().norm(), o.head<3>().norm(), 1e-12);
  EXPECT_LT(o.tail<3>().norm(), 1e-14);  // the child offset frame's origin is the joint centre
  EXPECT_LT((c - cb).norm(), 1e-14);     // "child" = the child body by name
  // In the body, p is the offset frame's origin in the body (the joint centre, body-fixed).
  const auto& J = e.assembly().joints()[e.assembly().findJoint("elbow")];
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(c[6 + i], J.X_B_offset.p()[i], 1e-14);
  EXPECT_THROW(resolveReactions(e, {{"elbow", ReactionBody::Child, ReactionFrame::Named, "nowhere"}}), InputError);
  EXPECT_THROW(resolveReactions(e, {{"knee", ReactionBody::Child, ReactionFrame::Ground}}), InputError);
}
