// arm26 muscle-driven forward dynamics (issue 7): driving the model with the
// tutorial's static-optimization activations reproduces the motion's elbow
// trajectory at first, and the muscles' work equals the change of mechanical energy.
#include <gtest/gtest.h>

#include <sinew/engine/errors.hpp>
#include <sinew/engine/kinematics.hpp>
#include <sinew/engine/simulate_muscles.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace sinew;

const std::string kData = SINEW_DATA_DIR;
const std::string kSO = kData + "/arm26/reference-opensim-tutorial/StaticOptimization/PhysiologicalResults/";

struct Arm26Run {
  engine::MuscleForwardResult res;
  std::vector<double> elbow_error_deg;  // at each output row
  std::vector<double> t;
};

Arm26Run runArm26(bool activation_dynamics, double end, bool so_model = false) {
  const models::Model model = models::readOsim(kData + "/arm26/arm26.osim");
  engine::Engine eng(model);
  const models::Storage mot = models::readStorage(kData + "/arm26/arm26_InverseKinematics.mot");
  const engine::CoordinateTrajectories traj(mot, eng.coordinateNames(), {true, true}, true);
  Eigen::VectorXd q, qd, qdd;
  traj.eval(0.0, q, qd, qdd);
  const engine::MuscleSignals controls =
      engine::MuscleSignals::fromControlsXml(kSO + "arm26_StaticOptimization_controls.xml", eng.muscleNames());
  engine::MuscleForwardOptions opt;
  opt.end_time = end;
  opt.output_interval = 0.01;
  opt.accuracy = 1e-8;
  opt.activation_dynamics = activation_dynamics;
  opt.so_force_model = so_model;
  Arm26Run run;
  run.res = engine::simulateMuscleDriven(eng, controls, q, qd, controls.at(0.0), opt);
  const int elbow = run.res.states.columnIndex("/jointset/r_elbow/r_elbow_flex/value");
  EXPECT_GE(elbow, 0);
  for (std::size_t r = 0; r < run.res.states.rows(); ++r) {
    const double t = run.res.states.time[r];
    traj.eval(t, q, qd, qdd);
    run.t.push_back(t);
    run.elbow_error_deg.push_back((run.res.states.data[r][std::size_t(elbow)] - q[1]) * 180 / M_PI);
  }
  return run;
}

TEST(SimulateArm26, SOActivationsReproduceElbowAtFirst) {
  const Arm26Run thelen = runArm26(false, 0.3, false);
  const Arm26Run run = runArm26(false, 0.3, true);
  ASSERT_EQ(run.t.size(), 31u);
  auto errAt = [&](double t) { return run.elbow_error_deg[std::size_t(std::lround(t / 0.01))]; };
  std::printf("elbow drift (sim - motion) [deg], SO force model: 0.1 s %.4f, 0.2 s %.4f, 0.3 s %.4f; steps %d, "
              "rejected %d\n",
              errAt(0.1), errAt(0.2), errAt(0.3), run.res.steps, run.res.rejected);
  std::printf("elbow drift, Thelen forward model (a clamped, f_V(a)): 0.1 s %.4f, 0.2 s %.4f, 0.3 s %.4f\n",
              thelen.elbow_error_deg[10], thelen.elbow_error_deg[20], thelen.elbow_error_deg[30]);
  for (int k = 0; k <= 30; k += 2) std::printf("  t %.2f  SO-model %.4f  Thelen %.4f\n", run.t[std::size_t(k)],
                                               run.elbow_error_deg[std::size_t(k)], thelen.elbow_error_deg[std::size_t(k)]);
  EXPECT_LT(std::abs(errAt(0.05)), 2.0);
  EXPECT_LT(std::abs(errAt(0.1)), 8.0);
}

TEST(SimulateArm26, MuscleWorkEqualsEnergyChange) {
  const Arm26Run run = runArm26(true, 0.3);
  std::printf("muscle work %.9f J, energy change %.9f J\n", run.res.work, run.res.energy_change);
  EXPECT_GT(std::abs(run.res.work), 1e-3);  // the muscles did something
  EXPECT_NEAR(run.res.energy_change, run.res.work, 1e-5 * (1 + std::abs(run.res.work)));
}

TEST(SimulateArm26, ControlsNameMissingMuscle) {
  const models::Model model = models::readOsim(kData + "/arm26/arm26.osim");
  engine::Engine eng(model);
  try {
    engine::MuscleSignals::fromControlsXml(kSO + "arm26_StaticOptimization_controls.xml", {"NOPE"});
    FAIL();
  } catch (const engine::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("NOPE"), std::string::npos);
  }
}

}  // namespace
