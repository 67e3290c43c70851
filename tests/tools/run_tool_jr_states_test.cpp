// JointReaction without a forces_file (issue 21, semantic 2): OpenSim's
// AnalyzeTool sets q and u (u from the quintic spline of q) and realizes
// accelerations by forward dynamics with the model's own forces — the muscles'
// tendon forces at their default states (Thelen2003Muscle: default_fiber_length,
// elastic tendon) — one row per recorded frame (step_interval on the row number,
// first and last always). Checked against a run with a forces_file holding those
// forces computed here from the muscles module, against the zero-force run, and
// by inverse dynamics of the forward accelerations (M udot + C − g = R T).
#include <sinew/engine/engine.hpp>
#include <sinew/engine/errors.hpp>
#include <sinew/engine/reactions_tool.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>
#include <sinew/muscles/millard2012.hpp>
#include <sinew/muscles/thelen2003.hpp>
#include <sinew/muscles/thelen2003_elastic.hpp>
#include <sinew/tools/run_tool.hpp>
#include <sinew/tools/setup.hpp>

#include <gtest/gtest.h>

#include "stage.hpp"
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace {

namespace fs = std::filesystem;
using sinew::models::Storage;
const std::string kData = SINEW_DATA_DIR;

using sinew::tools::test::Stage;

// An arm26 AnalyzeTool with one JointReaction over [0.1, 0.3] s of the tutorial
// motion (6 Hz), optionally naming a forces_file.
std::string jrSetup(const Stage& st, const std::string& name, const std::string& forces_file, int step = 1) {
  return st.write(name + ".xml", R"(<?xml version="1.0"?>
<OpenSimDocument Version="40000"><AnalyzeTool name=")" + name + R"(">
  <model_file>arm26.osim</model_file><results_directory>out</results_directory>
  <initial_time>0.1</initial_time><final_time>0.3</final_time>
  <AnalysisSet name="Analyses"><objects><JointReaction name="JointReaction">
    <on>true</on><step_interval>)" + std::to_string(step) + R"(</step_interval>
    <forces_file>)" + forces_file + R"(</forces_file>
    <joint_names>r_shoulder r_elbow</joint_names>
    <apply_on_bodies>child</apply_on_bodies><express_in_frame>ground</express_in_frame>
  </JointReaction></objects></AnalysisSet>
  <coordinates_file>arm26_InverseKinematics.mot</coordinates_file>
  <lowpass_cutoff_frequency_for_coordinates>6</lowpass_cutoff_frequency_for_coordinates>
</AnalyzeTool></OpenSimDocument>)");
}

Storage runJr(const Stage& st, const std::string& setup, std::vector<std::string>* notes = nullptr) {
  const auto r = sinew::tools::runTool(sinew::tools::readSetup(setup), {}, [&](const std::string& n) {
    if (notes) notes->push_back(n);
  });
  EXPECT_EQ(r.files.size(), 1u);
  return sinew::models::readStorage((st.dir / "out" / r.files.at(0)).string());
}

// Largest |a - b| over all cells (same rows and columns required).
double maxDiff(const Storage& a, const Storage& b) {
  EXPECT_EQ(a.labels, b.labels);
  EXPECT_EQ(a.time.size(), b.time.size());
  double d = 0;
  for (size_t i = 0; i < std::min(a.rows(), b.rows()); ++i) {
    EXPECT_NEAR(a.time[i], b.time[i], 1e-12);
    for (size_t j = 0; j < a.labels.size(); ++j) d = std::max(d, std::abs(a.data[i][j] - b.data[i][j]));
  }
  return d;
}

// Tendon force of a Thelen2003Muscle at (L, l_f) by the paper's steps: fixed-width
// pennation sin φ = l_opt sin α₀ / l_f, l_t = L − l_f cos φ, F = F_iso f_T(ε).
double handTendonForce(const sinew::muscles::ThelenParams& p, double L, double lf) {
  const double sin_phi = p.optimal_fiber_length * std::sin(p.pennation_angle_at_optimal) / lf;
  const double eps = (L - lf * std::sqrt(1 - sin_phi * sin_phi)) / p.tendon_slack_length - 1;
  return p.max_isometric_force * sinew::muscles::calcTendonForceStrain(p, eps);
}

TEST(RunToolJointReaction, WithoutForcesFileUsesTheMusclesDefaultStateForces) {
  Stage st("default");
  st.put("arm26/arm26.osim", "arm26.osim");
  st.put("arm26/arm26_InverseKinematics_tutorial.mot", "arm26_InverseKinematics.mot");
  std::vector<std::string> notes;
  const Storage jr = runJr(st, jrSetup(st, "states", ""), &notes);
  ASSERT_GT(jr.rows(), 20u);
  EXPECT_TRUE(std::any_of(notes.begin(), notes.end(), [](const std::string& n) {
    return n.find("no forces_file: muscle forces = the tendon forces at the model's default fibre lengths") !=
           std::string::npos;
  }));

  // The default-state tensions, computed here at the same q (the engine's NGV
  // lengths L; the muscles module's elastic-tendon force at default_fiber_length).
  const sinew::models::Model model = sinew::models::readOsim((st.dir / "arm26.osim").string());
  sinew::engine::Engine e(model);
  const sinew::models::Motion m = sinew::models::readMotion((st.dir / "arm26_InverseKinematics.mot").string());
  const auto all = sinew::engine::kinematicsFromMotion(e, m.table, m.in_degrees, 6.0);
  Storage forces;
  forces.name = "default-state muscle forces";
  forces.labels = e.muscleNames();
  double peak = 0;
  for (size_t k = 0; k < all.time.size(); ++k) {
    if (all.time[k] < jr.time.front() - 1e-12 || all.time[k] > jr.time.back() + 1e-12) continue;
    e.setFrame(all.time[k], all.q[k], all.u[k]);
    std::vector<double> row;
    for (int i = 0; i < e.numMuscles(); ++i) {
      const auto p = sinew::muscles::thelenParamsFrom(model.muscles[size_t(i)].params);
      EXPECT_DOUBLE_EQ(p.default_fiber_length, 0.1);  // arm26 omits it: OpenSim's class default
      const double L = e.muscleLengths()[i];
      const double T = sinew::muscles::calcElasticTendonState(p, L, p.default_fiber_length, p.default_activation)
                           .tendon_force;
      EXPECT_NEAR(T, handTendonForce(p, L, p.default_fiber_length), 1e-9 * (1 + T));
      row.push_back(T);
      peak = std::max(peak, T);
    }
    forces.time.push_back(all.time[k]);
    forces.data.push_back(row);
  }
  ASSERT_EQ(forces.rows(), jr.rows());  // one JR row per motion row in the range (step_interval 1)
  EXPECT_GT(peak, 100.0);               // the default states stretch the tendons: large forces
  sinew::models::writeStorage(forces, (st.dir / "forces.sto").string());

  const Storage given = runJr(st, jrSetup(st, "given", "forces.sto"));
  double zero_peak = 0;
  {
    Storage zeros = forces;
    for (auto& r : zeros.data) std::fill(r.begin(), r.end(), 0.0);
    sinew::models::writeStorage(zeros, (st.dir / "zeros.sto").string());
  }
  const Storage zero = runJr(st, jrSetup(st, "zero", "zeros.sto"));
  for (const auto& r : zero.data)
    for (double v : r) zero_peak = std::max(zero_peak, std::abs(v));
  // A forces_file without a column for one muscle is not used (OpenSim's
  // JointReaction::loadForcesFromFile): the default-state forces again.
  {
    Storage partial = forces;
    partial.labels.pop_back();
    for (auto& r : partial.data) r.pop_back();
    sinew::models::writeStorage(partial, (st.dir / "partial.sto").string());
  }
  std::vector<std::string> partial_notes;
  const Storage partial = runJr(st, jrSetup(st, "partial", "partial.sto"), &partial_notes);
  EXPECT_LT(maxDiff(jr, partial), 1e-6 * (1 + zero_peak));
  EXPECT_TRUE(std::any_of(partial_notes.begin(), partial_notes.end(), [&](const std::string& n) {
    return n.find("has no column for 1 actuator(s) (" + forces.labels.back() + ")") != std::string::npos;
  }));
  const double d_given = maxDiff(jr, given), d_zero = maxDiff(jr, zero);
  RecordProperty("max_diff_vs_forces_file", std::to_string(d_given));
  RecordProperty("max_diff_vs_zero", std::to_string(d_zero));
  RecordProperty("peak_tension", std::to_string(peak));
  RecordProperty("rows", std::to_string(jr.rows()));
  EXPECT_LT(d_given, 1e-6 * (1 + zero_peak)) << "default-state run vs the same forces from a forces_file";
  EXPECT_GT(d_zero, 10.0) << "default-state run vs zero muscle force";
}

TEST(RunToolJointReaction, ForwardAccelerationsBalanceTheDefaultStateMuscleForces) {
  // Inverse dynamics of the accelerations runReactions realized, muscles
  // excluded, equals the muscles' generalized forces R T (Newton–Euler of the
  // arm with the default-state tensions along the paths).
  const sinew::models::Model model = sinew::models::readOsim(kData + "/arm26/arm26.osim");
  sinew::engine::Engine e(model);
  const sinew::models::Motion m = sinew::models::readMotion(kData + "/arm26/arm26_InverseKinematics_tutorial.mot");
  const auto kin = sinew::engine::selectAnalysisFrames(
      sinew::engine::kinematicsFromMotion(e, m.table, m.in_degrees, 6.0), 0.2, 0.4, 5);
  ASSERT_GE(kin.time.size(), 4u);
  const auto reactions = sinew::engine::resolveReactions(e, sinew::engine::parseReactionRequests(e, "all", "child", "ground"));
  const auto r = sinew::engine::runReactions(e, kin, {}, reactions);
  const auto r0 = sinew::engine::runReactions(e, kin, {}, reactions, sinew::engine::MuscleForces::Zero);
  ASSERT_EQ(r.udot.size(), kin.time.size());
  for (size_t k = 0; k < kin.time.size(); ++k) {
    e.setFrame(kin.time[k], kin.q[k], kin.u[k]);
    const Eigen::VectorXd T = sinew::engine::calcStateTensions(e, Eigen::VectorXd());
    Eigen::VectorXd tau, tau0;
    e.calcInverseDynamics(r.udot[k], tau);
    e.calcInverseDynamics(r0.udot[k], tau0);
    const Eigen::VectorXd RT = e.momentArms() * T;
    EXPECT_GT(RT.norm(), 1.0);
    EXPECT_LT((tau - RT).norm(), 1e-6 * (1 + RT.norm())) << "t = " << kin.time[k];
    EXPECT_LT(tau0.norm(), 1e-6) << "zero muscle force: gravity alone drives the arm";
  }
}

TEST(RunToolJointReaction, AnalysisFramesFollowAnalyzeToolStepping) {
  // AnalyzeTool::run: begin() at the last row at or before t0, step(s, row) for
  // rows with row % step_interval == 0, end() at the last row at or before t1.
  sinew::engine::FrameKinematics all;
  for (int i = 0; i < 10; ++i) {
    all.time.push_back(0.125 * i);  // exact binary times: findIndex compares exactly
    all.q.push_back(Eigen::VectorXd::Constant(1, i));
    all.u.push_back(Eigen::VectorXd::Zero(1));
    all.row.push_back(i + 5);  // e.g. five padded rows before the motion
  }
  auto times = [](const sinew::engine::FrameKinematics& k) {
    std::vector<int> r;
    for (const auto& q : k.q) r.push_back(static_cast<int>(q[0]));
    return r;
  };
  EXPECT_EQ(times(sinew::engine::selectAnalysisFrames(all, 0.15, 0.9, 3)), (std::vector<int>{1, 4, 7}));
  EXPECT_EQ(times(sinew::engine::selectAnalysisFrames(all, std::nullopt, std::nullopt, 1)).size(), 10u);
  EXPECT_EQ(times(sinew::engine::selectAnalysisFrames(all, std::nullopt, std::nullopt, 4)),
            (std::vector<int>{0, 3, 7, 9}));  // rows 5, 8, 12, 14
  EXPECT_EQ(times(sinew::engine::selectAnalysisFrames(all, 0.375, 0.375, 2)), (std::vector<int>{3}));
  EXPECT_EQ(times(sinew::engine::selectAnalysisFrames(all, -1.0, 0.4, 4)), (std::vector<int>{0, 3}));
  EXPECT_THROW(sinew::engine::selectAnalysisFrames(all, 0.0, 1.0, 0), sinew::engine::InputError);
}

TEST(RunToolJointReaction, StatesFileFibreLengthsAreTheMuscleStates) {
  // A states file's fiber_length columns are the muscles' states (OpenSim
  // formStateStorage); a muscle without a column keeps its default.
  const sinew::models::Model model = sinew::models::readOsim(kData + "/arm26/arm26.osim");
  sinew::engine::Engine e(model);
  Storage states;
  states.labels = {"/jointset/r_shoulder/r_shoulder_elev/value", "/jointset/r_shoulder/r_shoulder_elev/speed",
                   "/jointset/r_elbow/r_elbow_flex/value", "/jointset/r_elbow/r_elbow_flex/speed",
                   "/forceset/BIClong/fiber_length"};
  states.time = {0.0};
  states.data = {{0.1, 0.0, 1.2, 0.0, 0.12}};
  const auto kin = sinew::engine::kinematicsFromStates(e, states);
  ASSERT_EQ(kin.fiber_length.size(), 1u);
  const int bic = static_cast<int>(std::find(e.muscleNames().begin(), e.muscleNames().end(), "BIClong") -
                                   e.muscleNames().begin());
  for (int i = 0; i < e.numMuscles(); ++i)
    EXPECT_EQ(std::isnan(kin.fiber_length[0][i]), i != bic) << e.muscleNames()[size_t(i)];
  e.setFrame(0.0, kin.q[0], kin.u[0]);
  const Eigen::VectorXd T = sinew::engine::calcStateTensions(e, kin.fiber_length[0]);
  const Eigen::VectorXd T0 = sinew::engine::calcStateTensions(e, Eigen::VectorXd());
  const auto p = sinew::muscles::thelenParamsFrom(model.muscles[size_t(bic)].params);
  EXPECT_NEAR(T[bic], handTendonForce(p, e.muscleLengths()[bic], 0.12), 1e-9 * (1 + T[bic]));
  EXPECT_GT(std::abs(T[bic] - T0[bic]), 1.0);  // the file's 0.12 m, not the default 0.1 m
  for (int i = 0; i < e.numMuscles(); ++i) {
    if (i == bic) continue;
    EXPECT_EQ(T[i], T0[i]) << e.muscleNames()[size_t(i)];
  }
}

TEST(RunToolJointReaction, MillardMusclesGiveTheirTendonCurveForceAtTheDefaultFibreLength) {
  // gait10dof18musc: Millard2012EquilibriumMuscle with elastic tendons. The state
  // force is F_iso f_T(l_t / l_ts), l_t = L − l_f cos φ, with the muscle's own
  // Bézier tendon curve, rebuilt here from its properties.
  const sinew::models::Model model = sinew::models::readOsim(kData + "/gait/gait10dof18musc/subject01.osim");
  sinew::engine::Engine e(model);
  EXPECT_TRUE(sinew::engine::musclesWithoutStateForce(model).empty());
  Eigen::VectorXd q = Eigen::VectorXd::Zero(e.numCoordinates()), u = q;
  for (int j = 0; j < e.numCoordinates(); ++j)
    if (e.coordinateNames()[size_t(j)].rfind("knee_angle", 0) == 0) q[j] = -1.0;  // knees flexed 57°
  e.setFrame(0.0, q, u);
  const Eigen::VectorXd T = sinew::engine::calcStateTensions(e, Eigen::VectorXd());
  int stretched = 0;
  for (int i = 0; i < e.numMuscles(); ++i) {
    const auto& mp = model.muscles[size_t(i)].params;
    const auto curve = sinew::muscles::buildTendonForceLengthCurve(
        sinew::muscles::millardParamsFrom(mp).curves.tendon_force_length);
    const sinew::muscles::Millard2012Muscle mm(sinew::muscles::millardParamsFrom(mp), model.muscles[size_t(i)].name);
    const double lf = std::max(mp.default_fiber_length, mm.minimumFiberLength());
    const double sin_phi = mp.optimal_fiber_length * std::sin(mp.pennation_angle_at_optimal) / lf;
    const double lt = e.muscleLengths()[i] - lf * std::sqrt(1 - sin_phi * sin_phi);
    const double expected = lt > mp.tendon_slack_length ? mp.max_isometric_force * curve.value(lt / mp.tendon_slack_length) : 0.0;
    EXPECT_NEAR(T[i], expected, 1e-9 * (1 + expected)) << model.muscles[size_t(i)].name;
    stretched += T[i] > 1.0;
  }
  EXPECT_GT(stretched, 0);  // the check is not vacuous: some tendons carry force
}

}  // namespace
