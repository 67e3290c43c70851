// End-to-end check of the kinematics pipeline against OpenSim: inverse
// dynamics of arm26 (muscles excluded, gravity on) with q, q̇, q̈ from
// CoordinateTrajectories must reproduce OpenSim's stored tutorial result
// (InverseDynamics/FilteredResults, 6 Hz) — any error in padding, resampling,
// filtering, degree conversion or spline derivatives shows up in the moments.
// The two-body system is built by hand (arm26_two_body.hpp); Simbody computes
// τ = M q̈ + c(q, q̇) − g(q) (calcResidualForceIgnoringConstraints).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>

#include <Simbody.h>
#include <gtest/gtest.h>

#include "arm26_two_body.hpp"
#include "sinew/engine/kinematics.hpp"
#include "sinew/models/storage.hpp"

namespace {

// RMS and max |τ − τ_OpenSim| per coordinate over the reference's frames.
struct IdError {
  double rms[2] = {0, 0}, max[2] = {0, 0};
};

IdError compareWithOpenSim(std::optional<double> lowpass_hz, const std::string& ref_folder) {
  const std::string dir = std::string(SINEW_DATA_DIR) + "/arm26/";
  const auto mot = sinew::models::readStorage(dir + "arm26_InverseKinematics_tutorial.mot");
  const auto ref = sinew::models::readStorage(
      dir + "reference-opensim-tutorial/InverseDynamics/" + ref_folder + "/arm26_InverseDynamics.sto");
  const sinew::engine::CoordinateTrajectories kin(mot, {"r_shoulder_elev", "r_elbow_flex"},
                                                  {true, true}, true,
                                                  sinew::engine::KinematicsOptions{lowpass_hz});

  sinew::testing::Arm26TwoBody arm;
  SimTK::State s = arm.system.realizeTopology();

  const std::vector<double> frames = kin.sampleTimes();
  EXPECT_EQ(frames.size(), ref.time.size());
  IdError e;
  Eigen::VectorXd q, qd, qdd;
  const size_t n = std::min(frames.size(), ref.time.size());
  for (size_t i = 0; i < n; ++i) {
    kin.eval(frames[i], q, qd, qdd);
    const double qv[2] = {q[0], q[1]}, uv[2] = {qd[0], qd[1]};
    arm.set(s, qv, uv, SimTK::Stage::Dynamics);
    SimTK::Vector udot(2), tau;
    udot[0] = qdd[0];
    udot[1] = qdd[1];
    arm.matter.calcResidualForceIgnoringConstraints(s, arm.system.getMobilityForces(s, SimTK::Stage::Dynamics),
                                                arm.system.getRigidBodyForces(s, SimTK::Stage::Dynamics),
                                                udot, tau);
    for (int c = 0; c < 2; ++c) {
      const double err = tau[c] - ref.data[i][c];
      e.rms[c] += err * err;
      e.max[c] = std::max(e.max[c], std::abs(err));
    }
  }
  for (double& r : e.rms) r = std::sqrt(r / static_cast<double>(n));
  return e;
}

}  // namespace

// The reference is printed with 8 decimals (±5e-9 N·m); the target is ≤ 1e-2 N·m RMS.
constexpr double kPrintPrecisionBound = 1e-7;

TEST(KinematicsArm26, InverseDynamicsMatchesOpenSimFiltered) {
  const IdError e = compareWithOpenSim(6.0, "FilteredResults");
  std::printf("arm26 ID vs OpenSim, 6 Hz: RMS shoulder %.3g, elbow %.3g N·m; max %.3g, %.3g\n",
              e.rms[0], e.rms[1], e.max[0], e.max[1]);
  EXPECT_LT(e.max[0], kPrintPrecisionBound);  // got 4.9e-9 (RMS 2.7e-9)
  EXPECT_LT(e.max[1], kPrintPrecisionBound);  // got 5.0e-9 (RMS 3.0e-9)
}

TEST(KinematicsArm26, InverseDynamicsMatchesOpenSimUnfiltered) {
  const IdError e = compareWithOpenSim(std::nullopt, "UnfilteredResults");
  std::printf("arm26 ID vs OpenSim, unfiltered: RMS shoulder %.3g, elbow %.3g N·m; max %.3g, %.3g\n",
              e.rms[0], e.rms[1], e.max[0], e.max[1]);
  EXPECT_LT(e.max[0], kPrintPrecisionBound);  // got 4.9e-9 (RMS 2.9e-9)
  EXPECT_LT(e.max[1], kPrintPrecisionBound);  // got 5.0e-9 (RMS 2.9e-9)
}
