// arm26 muscle-driven forward dynamics: driving the model with the
// tutorial's static-optimization activations reproduces the motion's elbow
// trajectory at first, and the muscles' work equals the change of mechanical energy.
#include <gtest/gtest.h>

#include <sinew/engine/errors.hpp>
#include <sinew/engine/kinematics.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/forward/simulate_muscles.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

using namespace sinew;

const std::string kData = SINEW_DATA_DIR;
const std::string kSO = kData + "/arm26/reference-opensim-tutorial/StaticOptimization/PhysiologicalResults/";

struct Arm26Run {
  forward::MuscleForwardResult res;
  std::vector<double> elbow_error_deg;  // at each output row
  std::vector<double> t;
};

Arm26Run runArm26(bool activation_dynamics, double end, bool so_model = false,
                  forward::TendonModel tendon = forward::TendonModel::Rigid) {
  const models::Model model = models::readOsim(kData + "/arm26/arm26.osim");
  engine::Engine eng(model);
  const models::Storage mot = models::readStorage(kData + "/arm26/arm26_InverseKinematics.mot");
  const engine::CoordinateTrajectories traj(mot, eng.coordinateNames(), {true, true}, true);
  Eigen::VectorXd q, qd, qdd;
  traj.eval(0.0, q, qd, qdd);
  const forward::MuscleSignals controls =
      forward::MuscleSignals::fromControlsXml(kSO + "arm26_StaticOptimization_controls.xml", eng.muscleNames());
  forward::MuscleForwardOptions opt;
  opt.end_time = end;
  opt.output_interval = 0.01;
  opt.accuracy = 1e-8;
  opt.activation_dynamics = activation_dynamics;
  opt.so_force_model = so_model;
  opt.tendon = tendon;
  Arm26Run run;
  run.res = forward::simulateMuscleDriven(eng, controls, q, qd, controls.at(0.0), opt);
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
  // OpenSim's tutorial SO (its own kinematics filtering and no reserves in this
  // table): measured -0.48 / -2.61 / -7.23 deg at 0.1 / 0.2 / 0.3 s.
  EXPECT_LT(std::abs(errAt(0.1)), 1.0);
  EXPECT_LT(std::abs(errAt(0.2)), 4.0);
}

// The self-consistent check: `sinew id` (runPipeline: 6 Hz kinematics, NGV paths,
// SO with the reserve actuators) gives activations a(t) and reserve forces r(t)
// that satisfy inverse dynamics at every frame with the SO force model
// T = a F_active(l, v). Driving the forward model with exactly these (same force
// model, reserves as applied generalized forces, initial q, u of the filtered
// kinematics) must follow the motion until the open-loop instability takes over.
TEST(SimulateArm26, SinewIdActivationsAndReservesFollowMotion) {
  const models::Model model = models::readOsim(kData + "/arm26/arm26.osim");
  const models::Storage mot = models::readStorage(kData + "/arm26/arm26_InverseKinematics.mot");
  engine::PipelineOptions po;
  po.end_time = 0.35;
  po.reserves = models::readActuators(kData + "/arm26/arm26_Reserve_Actuators.xml", model);
  po.reactions.clear();
  const engine::PipelineResult id = engine::runPipeline(model, mot, true, po);
  ASSERT_TRUE(id.so_ran);
  engine::Engine eng(model);
  const engine::CoordinateTrajectories traj(mot, eng.coordinateNames(), {true, true}, true);
  Eigen::VectorXd q, qd, qdd;
  traj.eval(0.0, q, qd, qdd);
  const forward::MuscleSignals act = forward::MuscleSignals::fromStorage(id.so_activation, eng.muscleNames());
  forward::MuscleForwardOptions opt;
  opt.end_time = 0.3;
  opt.output_interval = 0.01;
  opt.accuracy = 1e-9;
  opt.activation_dynamics = false;
  opt.so_force_model = true;
  opt.tendon = forward::TendonModel::Rigid;  // SO assumes rigid tendons
  auto runWith = [&](bool reserves) {
    opt.generalized_forces = reserves ? forward::reserveForcesFromStorage(eng, id.so_force, po.reserves) : nullptr;
    const forward::MuscleForwardResult r = forward::simulateMuscleDriven(eng, act, q, qd, act.at(0.0), opt);
    const int elbow = r.states.columnIndex("/jointset/r_elbow/r_elbow_flex/value");
    std::vector<double> err;
    Eigen::VectorXd qm, qdm, qddm;
    for (std::size_t k = 0; k < r.states.rows(); ++k) {
      traj.eval(r.states.time[k], qm, qdm, qddm);
      err.push_back((r.states.data[k][std::size_t(elbow)] - qm[1]) * 180 / M_PI);
    }
    return err;
  };
  const std::vector<double> with = runWith(true), without = runWith(false);
  ASSERT_EQ(with.size(), 31u);
  std::printf("elbow drift (sim - motion) [deg], sinew id activations + reserves: 0.1 s %.4f, 0.2 s %.4f, "
              "0.3 s %.4f; without reserves: %.4f, %.4f, %.4f\n",
              with[10], with[20], with[30], without[10], without[20], without[30]);
  // Measured: 0.0016 / 0.0074 / 0.0138 deg with reserves, 0.048 / 0.24 / 0.56 without.
  EXPECT_LT(std::abs(with[10]), 0.01);
  EXPECT_LT(std::abs(with[20]), 0.03);
  EXPECT_LT(std::abs(with[30]), 0.06);
  EXPECT_GT(std::abs(without[30]), 5 * std::abs(with[30]));  // the reserves' share is real
  EXPECT_LT(std::abs(without[30]), 2.0);
}

TEST(SimulateArm26, MuscleWorkEqualsEnergyChange) {
  const Arm26Run run = runArm26(true, 0.3);
  std::printf("muscle work %.9f J, energy change %.9f J\n", run.res.work, run.res.energy_change);
  EXPECT_GT(std::abs(run.res.work), 1e-3);  // the muscles did something
  EXPECT_NEAR(run.res.energy_change, run.res.work, 1e-5 * (1 + std::abs(run.res.work)));
}

// Elastic tendons (arm26 omits ignore_tendon_compliance: elastic, as OpenSim):
// fibre lengths are states, tendon-fibre equilibrium at t0, and the bookkeeping
// closes: muscle work on the skeleton = change of mechanical energy, fibre work =
// that plus the change of the tendons' elastic energy.
TEST(SimulateArm26, ElasticTendonEnergyBookkeeping) {
  const Arm26Run run = runArm26(true, 0.3, false, forward::TendonModel::AsModel);
  const forward::MuscleForwardResult& r = run.res;
  EXPECT_EQ(r.elastic_muscles, 6);
  for (const char* m : {"BIClong", "TRIlong"})
    EXPECT_GE(r.states.columnIndex(std::string("/forceset/") + m + "/fiber_length"), 0) << m;
  std::printf("elastic: muscle work %.9f J, dE_mech %.9f J; fibre work %.9f J, dE_mech + dE_tendon %.9f J "
              "(dE_tendon %.3g J); %d steps, %d rejected\n",
              r.work, r.energy_change, r.fiber_work, r.energy_change + r.tendon_energy_change, r.tendon_energy_change,
              r.steps, r.rejected);
  EXPECT_GT(std::abs(r.work), 1e-3);
  EXPECT_GT(std::abs(r.tendon_energy_change), 1e-6);  // the tendons did stretch/recoil
  EXPECT_NEAR(r.energy_change, r.work, 1e-5 * (1 + std::abs(r.work)));
  EXPECT_NEAR(r.fiber_work, r.energy_change + r.tendon_energy_change, 1e-5 * (1 + std::abs(r.fiber_work)));
  // Rigid and elastic runs differ, but not wildly (arm26 tendons are stiff).
  const Arm26Run rigid = runArm26(true, 0.3);
  const double d = std::abs(run.elbow_error_deg.back() - rigid.elbow_error_deg.back());
  std::printf("elbow at 0.3 s: elastic - rigid = %.4f deg\n", d);
  EXPECT_GT(d, 1e-6);
  EXPECT_LT(d, 20.0);
}

// InitialStates files carry fibre lengths (3.x names <m>.fiber_length): read, and
// used as the elastic-tendon initial state instead of the equilibrium.
TEST(SimulateArm26, InitialStatesFiberLengths) {
  const models::Model model = models::readOsim(kData + "/arm26/arm26.osim");
  engine::Engine eng(model);
  const models::Storage s = models::readStorage(kData + "/arm26/arm26_InitialStates.sto");
  Eigen::VectorXd q, u, a, lf;
  forward::initialStateFromStorage(eng, s, s.time.front(), q, u, a, &lf);
  ASSERT_EQ(lf.size(), eng.numMuscles());
  for (int i = 0; i < eng.numMuscles(); ++i) {
    const int c = s.columnIndex(eng.muscleNames()[std::size_t(i)] + ".fiber_length");
    ASSERT_GE(c, 0);
    EXPECT_EQ(lf[i], s.data.front()[std::size_t(c)]);
  }
  const forward::MuscleSignals controls = forward::MuscleSignals::fromControlsXml(
      kSO + "arm26_StaticOptimization_controls.xml", eng.muscleNames());
  forward::MuscleForwardOptions opt;
  opt.end_time = s.time.front() + 0.01;
  opt.initial_fiber_lengths = lf;
  const forward::MuscleForwardResult r = forward::simulateMuscleDriven(eng, controls, q, u, a, opt);
  const int c = r.states.columnIndex("/forceset/BIClong/fiber_length");
  ASSERT_GE(c, 0);
  const auto& names = eng.muscleNames();
  const auto bic = std::size_t(std::find(names.begin(), names.end(), "BIClong") - names.begin());
  ASSERT_LT(bic, names.size());
  EXPECT_EQ(r.states.data.front()[std::size_t(c)], lf[Eigen::Index(bic)]);
}

TEST(SimulateArm26, ControlsNameMissingMuscle) {
  const models::Model model = models::readOsim(kData + "/arm26/arm26.osim");
  engine::Engine eng(model);
  try {
    forward::MuscleSignals::fromControlsXml(kSO + "arm26_StaticOptimization_controls.xml", {"NOPE"});
    FAIL();
  } catch (const engine::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("NOPE"), std::string::npos);
  }
}

}  // namespace
