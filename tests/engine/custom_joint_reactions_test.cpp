// Joint reactions with reserves on the Custom (FunctionBased) joints of
// gait2392 (6-coordinate pelvis, 3-rotation hips and lumbar, knees whose
// translations are SimmSplines of the knee angle): every joint's total
// mobilizer load is found by Newton-Euler, body by body from the leaves
// (inertia, gravity, muscle tensions, the children's loads); the reported
// reaction plus the removed reserve load must equal it, the removed load must do
// the reserves' power (H^T D = tau) and the reported reaction none (H^T F = 0),
// with H the joint's hinge columns by finite differences of its transform
// (except the MovingPathPoints' generalized forces: muscle loads, kept).
// Rotation-only joints lose a pure moment, the 6-coordinate pelvis everything.
#include <sinew/engine/engine.hpp>
#include <sinew/engine/joint_reactions.hpp>
#include <sinew/models/model.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using namespace sinew;
using namespace sinew::engine;

namespace {

const std::string kModel = std::string(SINEW_DATA_DIR) + "/gait/gait2392/subject01_simbody.osim";

// (moment about p_to, force) of a load given as (moment about p_from, force).
SimTK::SpatialVec shift(const SimTK::SpatialVec& F, const SimTK::Vec3& p_from, const SimTK::Vec3& p_to) {
  return {F[0] + (p_from - p_to) % F[1], F[1]};
}

}  // namespace

TEST(CustomJointReactions, ReservesAreExcludedAndEveryBodyBalancesOnGait2392) {
  const models::Model model = models::readOsim(kModel);
  Engine e(model);
  const int nc = e.numCoordinates();
  const auto& coords = e.assembly().coordinates();
  Eigen::VectorXd q(nc), qd(nc), tau(nc);
  for (int j = 0; j < nc; ++j) {
    const auto& c = coords[size_t(j)];
    const double amp = c.rotational ? 0.3 : 0.02;
    q[j] = std::clamp(c.default_value + amp * std::sin(1.3 * j + 0.2), c.range_min, c.range_max);
    qd[j] = (c.rotational ? 1.5 : 0.2) * std::cos(0.7 * j + 0.4);
    tau[j] = (c.rotational ? 25.0 : 80.0) * std::sin(0.9 * j + 1.0);  // reserves / residuals
  }
  e.setFrame(0, q, qd);
  e.setMuscleTensions(Eigen::VectorXd::Constant(e.numMuscles(), 150.0));
  e.setMobilityForces(tau);
  const auto reactions = resolveReactions(e, {{"all", ReactionBody::Child, ReactionFrame::Ground}});
  Eigen::VectorXd out;
  calcJointReactions(e, reactions, out);

  const SimTK::State& s = e.state();
  const auto& matter = e.matter();
  const auto& joints = e.assembly().joints();
  const auto& applied = e.system().getRigidBodyForces(s, SimTK::Stage::Dynamics);
  // MovingPathPoints' generalized forces (knees) are muscle loads: they stay in the reaction.
  const SimTK::Vector& mobility = e.system().getMobilityForces(s, SimTK::Stage::Dynamics);
  Eigen::VectorXd muscle_mobility(nc);
  for (int j = 0; j < nc; ++j) muscle_mobility[j] = mobility[coords[size_t(j)].u_index] - tau[j];
  EXPECT_GT(muscle_mobility.cwiseAbs().maxCoeff(), 1.0) << "the moving points of the knees act";
  const int nj = static_cast<int>(joints.size());
  // Newton-Euler from the leaves: the total load of joint j on its child at Mo, in G.
  std::vector<SimTK::SpatialVec> total(static_cast<size_t>(nj));
  std::vector<SimTK::Vec3> Mo(static_cast<size_t>(nj));
  for (int j = 0; j < nj; ++j) Mo[size_t(j)] = matter.getMobilizedBody(joints[size_t(j)].mobod).getBodyTransform(s) * joints[size_t(j)].X_BM.p();
  for (int j = nj - 1; j >= 0; --j) {
    const JointInfo& J = joints[size_t(j)];
    const auto& mb = matter.getMobilizedBody(J.mobod);
    const models::Body& body = *model.findBody(J.child_body);
    const SimTK::Vec3 c_G = mb.findStationLocationInGround(s, toVec3(body.com));
    const SimTK::Vec3 a_c = mb.findStationAccelerationInGround(s, toVec3(body.com));
    const SimTK::Vec3 w = mb.getBodyAngularVelocity(s), alpha = mb.getBodyAngularAcceleration(s);
    const auto& I = body.inertia;
    const SimTK::Mat33 R = mb.getBodyRotation(s).asMat33();
    const SimTK::Mat33 Ic_G = R * SimTK::Mat33(I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2]) * ~R;
    SimTK::SpatialVec F(Ic_G * alpha + w % (Ic_G * w), body.mass * a_c);  // about c_G
    F -= shift(applied[J.mobod], mb.getBodyOriginLocation(s), c_G);
    for (int i = j + 1; i < nj; ++i)
      if (joints[size_t(i)].parent_mobod == J.mobod) F += shift(total[size_t(i)], Mo[size_t(i)], c_G);
    total[size_t(j)] = shift(F, c_G, Mo[size_t(j)]);
  }

  double worst_power = 0, worst_structure = 0, scale = 0;
  int checked = 0;
  for (int j = 0; j < nj; ++j) {
    const JointInfo& J = joints[size_t(j)];
    if (J.num_coordinates == 0) continue;
    const SimTK::SpatialVec rep(SimTK::Vec3(out[9 * j + 3], out[9 * j + 4], out[9 * j + 5]),
                                SimTK::Vec3(out[9 * j], out[9 * j + 1], out[9 * j + 2]));
    const SimTK::SpatialVec D = total[size_t(j)] - rep;  // what the reported reaction left out
    // Hinge columns by central differences of X_GB about q_k (u = q̇ on Custom joints).
    bool rotational = false, translational = false;
    for (int k = 0; k < J.num_coordinates; ++k) {
      const int jc = J.coordinate + k;
      (coords[size_t(jc)].rotational ? rotational : translational) = true;
      const double h = 1e-6;
      auto pose = [&](double d) {
        Eigen::VectorXd qq = q;
        qq[jc] += d;
        e.setFrame(0, qq, qd, /*with_kinematics=*/false);
        const auto& mb = e.matter().getMobilizedBody(J.mobod);
        const auto& parent = e.matter().getMobilizedBody(J.parent_mobod);
        // M relative to F, in G at the unperturbed parent pose.
        return std::make_pair(parent.getBodyTransform(e.state()), mb.getBodyTransform(e.state()) * J.X_BM);
      };
      const auto [X_GP0, X_GM0] = pose(0);
      const auto [X_GPp, X_GMp] = pose(h);
      const auto [X_GPm, X_GMm] = pose(-h);
      const SimTK::Transform X_PMp = ~X_GPp * X_GMp, X_PMm = ~X_GPm * X_GMm, X_PM0 = ~X_GP0 * X_GM0;
      const SimTK::Mat33 W = (X_PMp.R().asMat33() - X_PMm.R().asMat33()) / (2 * h) * ~X_PM0.R().asMat33();
      const SimTK::Vec3 hw = X_GP0.R() * SimTK::Vec3((W(2, 1) - W(1, 2)) / 2, (W(0, 2) - W(2, 0)) / 2, (W(1, 0) - W(0, 1)) / 2);
      const SimTK::Vec3 hv = X_GP0.R() * ((X_PMp.p() - X_PMm.p()) / (2 * h));
      const double pD = ~hw * D[0] + ~hv * D[1], pR = ~hw * rep[0] + ~hv * rep[1];
      worst_power = std::max({worst_power, std::abs(pD - tau[jc]), std::abs(pR - muscle_mobility[jc])});
    }
    if (!translational) worst_structure = std::max(worst_structure, D[1].norm());  // rotations: a pure moment
    if (rotational && translational && J.num_coordinates == 6)
      worst_structure = std::max(worst_structure, rep[0].norm() + rep[1].norm());  // 6 dof: nothing left
    scale = std::max({scale, rep[1].norm(), D[0].norm()});
    ++checked;
  }
  e.setFrame(0, q, qd, false);
  EXPECT_GE(checked, 10);
  EXPECT_GT(scale, 10.0);
  EXPECT_LT(worst_power, 1e-4 * (1 + scale)) << "finite-difference hinge columns, h = 1e-6";
  EXPECT_LT(worst_structure, 1e-8 * (1 + scale));
}
