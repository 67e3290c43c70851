// OpenSim check of the Thelen rigid-tendon force per unit activation used by
// static optimization ("physiological" criterion): OpenSim writes SO forces as
// activation × calcInextensibleTendonActiveFiberForce(s, 1.0), so the ratio
// force / activation of its stored tutorial result is that per-activation
// force at every frame. BICshort has no wrap objects, so its musculotendon
// length and lengthening speed follow from the body kinematics alone
// (docs/arm26_model.md §6), with q, q̇ from CoordinateTrajectories (6 Hz, as the
// tutorial's SO setup).
//
// MEASURED DISAGREEMENT, not hidden: the stored result (setup file format
// 20302, i.e. written by OpenSim 3.x) is 4.6–10 % above the OpenSim 4
// Thelen2003Muscle::calcInextensibleTendonActiveFiberForce formula that
// sinew implements (rigid tendon, f_V at a = 1), largest at ṽ ≈ −0.06. Near
// isometric frames it exceeds F_iso·f_L·f_V even with the passive force
// added, so it cannot come from the 4.x rigid-tendon formula with any f_V ≤ 1;
// OpenSim 3.x evidently evaluated it from the compliant-tendon muscle state.
// The bound below (15 %) still catches gross errors: a sign error in the
// lengthening speed or a missing f_V moves the ratio by 20–30 %, and
// f_L/f_V are checked exactly in tests/muscles.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Simbody.h>
#include <gtest/gtest.h>

#include "arm26_two_body.hpp"
#include "sinew/engine/kinematics.hpp"
#include "sinew/models/storage.hpp"
#include "sinew/muscles/thelen2003.hpp"

using SimTK::Vec3;

TEST(Arm26BicShort, PerActivationForceMatchesOpenSimStaticOptimization) {
  const std::string dir = std::string(SINEW_DATA_DIR) + "/arm26/";
  const auto mot = sinew::models::readStorage(dir + "arm26_InverseKinematics_tutorial.mot");
  const std::string so = dir + "reference-opensim-tutorial/StaticOptimization/PhysiologicalResults/";
  const auto force = sinew::models::readStorage(so + "arm26_StaticOptimization_force.sto");
  const auto act = sinew::models::readStorage(so + "arm26_StaticOptimization_activation.sto");
  const int col = force.columnIndex("BICshort");
  ASSERT_GE(col, 0);
  ASSERT_EQ(act.columnIndex("BICshort"), col);
  const sinew::engine::CoordinateTrajectories kin(mot, {"r_shoulder_elev", "r_elbow_flex"},
                                                  {true, true}, true);

  sinew::testing::Arm26TwoBody arm;
  SimTK::State s = arm.system.realizeTopology();

  // BICshort path points (base points are in ground shifted by the base offset)
  struct Point {
    const SimTK::MobilizedBody* body;
    Vec3 p;
  };
  const std::vector<Point> path = {
      {&arm.matter.Ground(), Vec3(0.004675, -0.01231 + 0.8, 0.13475)},
      {&arm.matter.Ground(), Vec3(-0.007075, -0.04004 + 0.8, 0.14507)},
      {&arm.humerus, Vec3(0.01117, -0.07576, -0.01101)},
      {&arm.humerus, Vec3(0.01703, -0.12125, -0.01079)},
      {&arm.humerus, Vec3(0.0228, -0.1754, -0.0063)},
      {&arm.ulna, Vec3(0.00751, -0.04839, 0.02179)}};
  sinew::muscles::ThelenParams p;  // OpenSim 4 defaults + BICshort (docs/arm26_model.md §5)
  p.max_isometric_force = 435.56;
  p.optimal_fiber_length = 0.1321;
  p.tendon_slack_length = 0.1923;

  const std::vector<double> frames = kin.sampleTimes();
  ASSERT_EQ(frames.size(), force.time.size());
  Eigen::VectorXd q, qd, qdd;
  double worst_rel = 0, sum_rel = 0, v_min = 1e9, v_max = -1e9;
  int n = 0;
  for (size_t i = 0; i < frames.size(); ++i) {
    ASSERT_NEAR(frames[i], force.time[i], 1e-12);
    kin.eval(frames[i], q, qd, qdd);
    const double qv[2] = {q[0], q[1]}, uv[2] = {qd[0], qd[1]};
    arm.set(s, qv, uv, SimTK::Stage::Velocity);
    double l_mt = 0, v_mt = 0;
    for (size_t k = 1; k < path.size(); ++k) {
      const Vec3 a = path[k - 1].body->findStationLocationInGround(s, path[k - 1].p);
      const Vec3 b = path[k].body->findStationLocationInGround(s, path[k].p);
      const Vec3 va = path[k - 1].body->findStationVelocityInGround(s, path[k - 1].p);
      const Vec3 vb = path[k].body->findStationVelocityInGround(s, path[k].p);
      const Vec3 d = b - a;
      l_mt += d.norm();
      v_mt += SimTK::dot(d / d.norm(), vb - va);
    }
    const double a_so = act.data[i][static_cast<size_t>(col)];
    if (a_so < 1e-3) continue;  // ratio limited by the 8-decimal print
    const double opensim_per_activation = force.data[i][static_cast<size_t>(col)] / a_so;
    const double ours = sinew::muscles::calcRigidTendonForces(p, l_mt, v_mt).active_per_activation;
    const double rel = std::abs(ours - opensim_per_activation) / opensim_per_activation;
    worst_rel = std::max(worst_rel, rel);
    sum_rel += rel;
    ++n;
    const double v_norm = sinew::muscles::calcRigidTendonKinematics(p, l_mt, v_mt).norm_fiber_velocity;
    v_min = std::min(v_min, v_norm);
    v_max = std::max(v_max, v_norm);
  }
  std::printf("BICshort force/activation vs OpenSim SO: %d frames, max rel. error %.3g, mean %.3g; "
              "normalised fibre velocity %.3f … %.3f\n",
              n, worst_rel, sum_rel / n, v_min, v_max);
  EXPECT_GT(n, 90);                // frames with activation ≥ 1e-3 (got 94)
  EXPECT_LT(worst_rel, 0.15);      // got 0.0915 (mean 0.073), see the note at the top
}
