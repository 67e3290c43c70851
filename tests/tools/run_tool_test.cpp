// `sinew run-tool`: OpenSim's own setup files, unchanged, staged in the folder
// layout they expect, run through readSetup + runTool and compared with
// OpenSim's stored results and with the equivalent `sinew id` pipeline runs.
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/errors.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>
#include <sinew/tools/run_tool.hpp>
#include <sinew/tools/setup.hpp>

#include <gtest/gtest.h>

#include "stage.hpp"
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace {

namespace fs = std::filesystem;
using sinew::models::Storage;
const std::string kData = SINEW_DATA_DIR;

using sinew::tools::test::Stage;

int column(const Storage& s, const std::string& label) {
  const auto it = std::find(s.labels.begin(), s.labels.end(), label);
  return it == s.labels.end() ? -1 : static_cast<int>(it - s.labels.begin());
}

// Per column of `ref`: RMS of (got - ref) over ref's rows, matched by time (1e-6 s).
struct Rms {
  double worst = 0;
  std::string worst_column;
  int columns = 0, rows = 0;
};
Rms rmsAgainst(const Storage& got, const Storage& ref, double relative_floor_pct = 0, double abs_floor = 0,
               bool* within = nullptr) {
  Rms r;
  bool ok = true;
  for (size_t c = 0; c < ref.labels.size(); ++c) {
    const int g = column(got, ref.labels[c]);
    EXPECT_GE(g, 0) << "column " << ref.labels[c] << " missing";
    if (g < 0) continue;
    double ss = 0, peak = 0;
    int n = 0;
    size_t k = 0;
    for (size_t i = 0; i < ref.time.size(); ++i) {
      while (k < got.time.size() && got.time[k] < ref.time[i] - 1e-6) ++k;
      if (k == got.time.size() || std::abs(got.time[k] - ref.time[i]) > 1e-6) continue;
      const double d = got.data[k][g] - ref.data[i][c];
      ss += d * d;
      peak = std::max(peak, std::abs(ref.data[i][c]));
      ++n;
    }
    if (n == 0) continue;
    r.rows = std::max(r.rows, n);
    ++r.columns;
    const double rms = std::sqrt(ss / n);
    const double tol = std::max(abs_floor, relative_floor_pct / 100 * peak);
    if (rms > tol) ok = false;
    if (rms > r.worst) {
      r.worst = rms;
      r.worst_column = ref.labels[c];
    }
  }
  if (within) *within = ok;
  return r;
}

sinew::tools::RunToolResult runSetup(const std::string& setup, std::vector<std::string>* notes = nullptr) {
  const auto s = sinew::tools::readSetup(setup);
  return sinew::tools::runTool(s, {}, [&](const std::string& n) {
    if (notes) notes->push_back(n);
  });
}

TEST(RunTool, Arm26InverseDynamicsSetupMatchesOpenSim) {
  // OpenSim's ID tool test setup (Applications/ID): model, motion and results folder beside it.
  Stage st("arm26-id");
  st.put("arm26/arm26.osim", "arm26.osim");
  st.put("arm26/arm26_InverseKinematics_tutorial.mot", "arm26_InverseKinematics.mot");
  const std::string setup = st.put("arm26/setups/core_ID_tests_arm26_Setup_InverseDynamics.xml", "setup.xml");
  const auto r = runSetup(setup);
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_EQ(r.files[0], "arm26_InverseDynamics.sto");
  const Storage got = sinew::models::readStorage((st.dir / "Results" / "arm26_InverseDynamics.sto").string());
  const Storage ref = sinew::models::readStorage(
      kData + "/arm26/reference-opensim-tutorial/InverseDynamics/FilteredResults/arm26_InverseDynamics.sto");
  bool ok = false;
  const Rms e = rmsAgainst(got, ref, 0, 1e-2, &ok);  // OpenSim's ID test tolerance: 1e-2 N·m RMS
  EXPECT_TRUE(ok) << e.worst_column << " RMS " << e.worst;
  EXPECT_EQ(e.columns, 2);
  EXPECT_GT(e.rows, 100);
}

TEST(RunTool, Arm26StaticOptimizationSetupMatchesOpenSim) {
  // The tutorial's SO setup: <tool>_StaticOptimization_{activation,force}.sto in results_directory.
  // The stored results go below 0.01 (TRIlong 2e-5): OpenSim ran them with a
  // model of min_control 0, as this copy of arm26 (docs/arm26_model.md §10).
  Stage st("arm26-so");
  st.put("arm26/versions/core_Tests_shared_v20303.osim", "arm26.osim");
  st.put("arm26/arm26_InverseKinematics_tutorial.mot", "arm26_InverseKinematics.mot");
  const std::string setup = st.put("arm26/setups/tutorial_arm26_Setup_StaticOptimization.xml", "setup.xml");
  const auto r = runSetup(setup);
  EXPECT_EQ(r.so_failed_frames, 0);
  const std::string ref_dir = kData + "/arm26/reference-opensim-tutorial/StaticOptimization/PhysiologicalResults/";
  const fs::path out = st.dir / "PhysiologicalResults";
  bool ok_a = false, ok_f = false;
  const Rms a = rmsAgainst(sinew::models::readStorage((out / "arm26_StaticOptimization_activation.sto").string()),
                           sinew::models::readStorage(ref_dir + "arm26_StaticOptimization_activation.sto"), 0,
                           0.025, &ok_a);
  const Rms f = rmsAgainst(sinew::models::readStorage((out / "arm26_StaticOptimization_force.sto").string()),
                           sinew::models::readStorage(ref_dir + "arm26_StaticOptimization_force.sto"), 0, 4.0, &ok_f);
  EXPECT_TRUE(ok_a) << a.worst_column << " activation RMS " << a.worst;  // OpenSim's SO test: 0.025
  EXPECT_TRUE(ok_f) << f.worst_column << " force RMS " << f.worst;       // and 4 N
  EXPECT_GE(a.columns, 6);
  EXPECT_GT(a.rows, 100);
}

TEST(RunTool, Gait10dofIdSetupInItsFolderLayoutMatchesOpenSim) {
  // walk_Setup_ID.xml names ../subject01.osim, ../IK/..., ../ExperimentalData/...: staged so.
  Stage st("gait10dof");
  const std::string G = "gait/gait10dof18musc/";
  st.put(G + "subject01.osim", "subject01.osim");
  st.put(G + "subject01_walk_IK.mot", "IK/subject01_walk_IK.mot");
  st.put(G + "subject01_walk_grf.xml", "ExperimentalData/subject01_walk_grf.xml");
  st.put(G + "subject01_walk_grf.mot", "ExperimentalData/subject01_walk_grf.mot");
  const std::string setup = st.put(G + "walk_Setup_ID.xml", "ID/walk_Setup_ID.xml");
  const auto r = runSetup(setup);
  ASSERT_EQ(r.files.size(), 1u);
  const Storage got = sinew::models::readStorage((st.dir / "ID/Results/subject01_walk_ID.sto").string());
  const Storage ref = sinew::models::readStorage(kData + "/" + G + "subject01_walk_ID.sto");
  bool ok = false;
  const Rms e = rmsAgainst(got, ref, 0.5, 0.1, &ok);  // the gait issue's target: max(0.1, 0.5 % of peak)
  EXPECT_TRUE(ok) << e.worst_column << " RMS " << e.worst;
  EXPECT_EQ(e.columns, 10);
}

TEST(RunTool, Gait2392IdSetupEqualsSinewId) {
  // OpenSim's gait2392 ID setup unchanged (paths beside it) = the same run through runPipeline.
  const std::string G = kData + "/gait/gait2392/";
  Stage st("gait2392");
  const auto s = sinew::tools::readSetup(G + "subject01_Setup_InverseDynamics.xml");
  EXPECT_EQ(s.name, "subject01_walk1");
  ASSERT_TRUE(s.initial_time && s.final_time && s.lowpass_hz);
  EXPECT_DOUBLE_EQ(*s.initial_time, 0.4);
  EXPECT_DOUBLE_EQ(*s.lowpass_hz, 6.0);
  sinew::tools::RunToolOptions o;
  o.results_directory = (st.dir / "out").string();
  const auto r = sinew::tools::runTool(s, o, [](const std::string&) {});
  const Storage got = sinew::models::readStorage((st.dir / "out" / "InverseDynamicsOutput.sto").string());

  sinew::engine::PipelineOptions opt;
  opt.start_time = 0.5;  // the setup's 0.4 clamped to the motion's first row, as OpenSim's ID tool does
  opt.end_time = 1.6;
  opt.run_static_optimization = false;
  opt.reactions.clear();
  opt.external_loads = sinew::models::readExternalLoads(G + "subject01_walk1_grf.xml");
  const auto model = sinew::models::readOsim(G + "subject01_simbody.osim");
  const auto m = sinew::models::readMotion(G + "subject01_walk1_ik.mot");
  const auto p = sinew::engine::runPipeline(model, m.table, m.in_degrees, opt);
  ASSERT_EQ(got.rows(), p.inverse_dynamics.rows());
  EXPECT_EQ(r.frames, static_cast<int>(got.rows()));
  EXPECT_EQ(got.labels, p.inverse_dynamics.labels);
  double worst = 0;
  for (size_t i = 0; i < got.rows(); ++i)
    for (size_t c = 0; c < got.labels.size(); ++c)
      worst = std::max(worst, std::abs(got.data[i][c] - p.inverse_dynamics.data[i][c]));
  EXPECT_LT(worst, 1e-9);
}

TEST(RunTool, JointReactionExpressInFrameKeywordsAreBaseBodies) {
  // An AnalyzeTool with one JointReaction analysis, express_in_frame of each kind
  // (OpenSim: ground, a body, a joint-owned frame path, the keyword child).
  Stage st("arm26-jr");
  st.put("arm26/arm26.osim", "arm26.osim");
  st.put("arm26/arm26_InverseKinematics_tutorial.mot", "arm26_InverseKinematics.mot");
  const std::string setup = st.write("jr.xml", R"(<?xml version="1.0"?>
<OpenSimDocument Version="40000"><AnalyzeTool name="arm26">
  <model_file>arm26.osim</model_file><results_directory>JR</results_directory>
  <initial_time>0.1</initial_time><final_time>0.3</final_time>
  <AnalysisSet name="Analyses"><objects><JointReaction name="JointReaction">
    <on>true</on><step_interval>2</step_interval>
    <joint_names>r_elbow r_elbow r_elbow r_elbow r_elbow</joint_names>
    <apply_on_bodies>child</apply_on_bodies>
    <express_in_frame>ground r_ulna_radius_hand r_elbow/r_ulna_radius_hand_offset child parent</express_in_frame>
  </JointReaction></objects></AnalysisSet>
  <coordinates_file>arm26_InverseKinematics.mot</coordinates_file>
  <lowpass_cutoff_frequency_for_coordinates>6</lowpass_cutoff_frequency_for_coordinates>
</AnalyzeTool></OpenSimDocument>)");
  const auto r = runSetup(setup);
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_EQ(r.files[0], "arm26_JointReaction_ReactionLoads.sto");
  const Storage jr = sinew::models::readStorage((st.dir / "JR" / r.files[0]).string());
  const std::string pre = "r_elbow_on_r_ulna_radius_hand_in_";
  const int g = column(jr, pre + "ground_fx"), b = column(jr, pre + "r_ulna_radius_hand_fx");
  const int o = column(jr, pre + "r_ulna_radius_hand_offset_fx");
  ASSERT_GE(g, 0);
  ASSERT_GE(b, 0);
  ASSERT_GE(o, 0);
  const int h = column(jr, pre + "r_humerus_fx");  // "parent" = the parent's base body
  ASSERT_GE(h, 0);
  ASSERT_EQ(jr.labels.size(), 45u);  // "child" = the same body as column group 2
  ASSERT_GT(jr.rows(), 5u);
  const double dt = jr.time[1] - jr.time[0];
  EXPECT_GT(dt, 0.015);  // step_interval 2 on 100 Hz rows
  for (size_t i = 0; i < jr.rows(); ++i) {
    const auto& row = jr.data[i];
    // From the last processed row at or before initial_time (OpenSim's findIndex:
    // the filtered rows sit 2e-7 s early) to the last at or before final_time.
    EXPECT_GE(jr.time[i], 0.1 - 1e-6);
    EXPECT_LE(jr.time[i], 0.3 + 1e-9);
    auto norm3 = [&](int c) { return std::sqrt(row[c] * row[c] + row[c + 1] * row[c + 1] + row[c + 2] * row[c + 2]); };
    EXPECT_NEAR(norm3(g), norm3(b), 1e-9 * (1 + norm3(g)));  // one force, three frames
    EXPECT_NEAR(norm3(g), norm3(o), 1e-9 * (1 + norm3(g)));
    EXPECT_LT(norm3(o + 6), 1e-12);                          // p from the offset frame's origin = 0
    EXPECT_NEAR(norm3(g), norm3(h), 1e-9 * (1 + norm3(g)));
    EXPECT_GT(norm3(h + 6), 0.2);  // p from the humerus origin: the elbow centre, ~0.29 m below the shoulder
    for (int k = 0; k < 9; ++k) EXPECT_DOUBLE_EQ(row[b + k], row[27 + k]);  // "child" = the child body
  }
}

TEST(RunTool, Gait2392StaticOptimizationThenJointReactionSetups) {
  // The joint-reaction tutorial's two setups (adapted to the files here, see their
  // comments): SO writes the force file the JR setup names by a Windows path.
  Stage st("gait2392-so-jr");
  const std::string G = "gait/gait2392/";
  for (const char* f : {"subject01_simbody.osim", "subject01_walk1_ik.mot", "subject01_walk1_grf.xml",
                        "subject01_walk1_grf.mot", "gait2392_SO_Residual_Actuators.xml"})
    st.put(G + f, f);
  const std::string so_setup = st.put(G + "run_tool/setup_static_optimization.xml", "run_tool/so.xml");
  const std::string jr_setup = st.put(G + "run_tool/setup_JointReaction.xml", "run_tool/jr.xml");
  const auto so = runSetup(so_setup);
  EXPECT_EQ(so.so_failed_frames, 0);  // every frame solved with the tutorial's residuals
  const fs::path so_dir = st.dir / "run_tool" / "ResultsStaticOptimization";
  const Storage force = sinew::models::readStorage((so_dir / "subject01_StaticOptimization_force.sto").string());
  // OpenSim's AnalyzeTool rows: the last frame at or before 0.5 s, every frame
  // whose row is a multiple of 10 (0.51 .. 1.47 s), and the last frame (1.598 s).
  ASSERT_EQ(force.rows(), 9u);
  EXPECT_LE(force.time.front(), 0.5);
  EXPECT_NEAR(force.time[1], 0.51, 1e-9);
  EXPECT_NEAR(force.time.back(), 1.598, 1e-9);
  for (const char* residual : {"FX", "FY", "FZ", "MX", "MY", "MZ"}) EXPECT_GE(column(force, residual), 0) << residual;
  std::vector<std::string> notes;
  const auto jr = runSetup(jr_setup, &notes);
  ASSERT_EQ(jr.files.size(), 1u);
  const Storage loads = sinew::models::readStorage((st.dir / "run_tool/ResultsJointReaction" / jr.files[0]).string());
  EXPECT_EQ(loads.time, force.time);  // the SO frames
  const int hr = column(loads, "hip_r_on_femur_r_in_femur_r_fx"), hl = column(loads, "hip_l_on_pelvis_in_pelvis_fx");
  ASSERT_GE(hr, 0);
  ASSERT_GE(hl, 0);
  ASSERT_GE(column(loads, "ground_pelvis_on_pelvis_in_ground_fx"), 0);
  for (const auto& row : loads.data) {
    const double fr = std::hypot(row[hr], row[hr + 1], row[hr + 2]), fl = std::hypot(row[hl], row[hl + 1], row[hl + 2]);
    EXPECT_GT(fr + fl, 300.0);  // the hips carry at least half the body weight (~720 N) in walking
    EXPECT_LT(fr, 20000.0);
    EXPECT_LT(fl, 20000.0);
  }
}

TEST(RunTool, Arm26ForwardSetupKeepsTheInitialStatesAsTheyAre) {
  // OpenSim's forward test setup: controls from a ControlSetController, the initial
  // states file's fibre lengths used as they are (solve_for_equilibrium... false).
  Stage st("arm26-forward");
  st.put("arm26/versions/core_Forward_tests_v20302.osim", "arm26.osim");
  st.put("arm26/arm26_InitialStates.sto", "arm26_InitialStates.sto");
  st.put("arm26/reference-opensim-tutorial/StaticOptimization/PhysiologicalResults/arm26_StaticOptimization_controls.xml",
         "arm26_StaticOptimization_controls.xml");
  std::string xml;
  {
    std::ifstream in(kData + "/arm26/setups/core_Forward_tests_arm26_Setup_Forward.xml");
    std::stringstream ss;
    ss << in.rdbuf();
    xml = ss.str();
  }
  // 0.1 s of the 1 s run keeps the test short; everything else unchanged.
  const std::string key = "<final_time>";
  const size_t a = xml.find(key), b = xml.find("</final_time>");
  ASSERT_NE(a, std::string::npos);
  xml = xml.substr(0, a + key.size()) + "0.1" + xml.substr(b);
  const std::string setup = st.write("setup.xml", xml);
  std::vector<std::string> notes;
  const auto r = runSetup(setup, &notes);
  ASSERT_EQ(r.files.size(), 1u);
  EXPECT_EQ(r.files[0], "arm26_states.sto");
  const Storage states = sinew::models::readStorage((st.dir / "Results" / "arm26_states.sto").string());
  const Storage init = sinew::models::readStorage(kData + "/arm26/arm26_InitialStates.sto");
  ASSERT_GT(states.rows(), 5u);
  EXPECT_NEAR(states.time.back(), 0.1, 1e-9);
  for (const char* m : {"TRIlong", "TRIlat", "BIClong", "BRA"}) {
    const int c = column(states, std::string("/forceset/") + m + "/fiber_length");
    const int f = column(init, std::string(m) + ".fiber_length");
    ASSERT_GE(c, 0) << m;
    ASSERT_GE(f, 0) << m;
    EXPECT_NEAR(states.data[0][c], init.data[0][f], 1e-12) << m;  // TRIlat 0.1138 m, not the equilibrium 0.0707
  }
  bool said = false;
  for (const auto& n : notes) said |= n.find("fibre lengths as they are") != std::string::npos;
  EXPECT_TRUE(said);
}

// Every arm26 setup of opensim-core's tests and the tutorial, each staged with the
// model copy and motion it was written for (docs/arm26_model.md §10), runs.
struct SetupCase {
  const char* setup;
  const char* model;      ///< file in data/arm26 staged as the setup's model_file
  const char* model_as;
  const char* motion;     ///< staged as arm26_InverseKinematics.mot
  std::vector<std::string> files;
};

TEST(RunTool, EveryPublicArm26SetupRuns) {
  const std::vector<SetupCase> cases = {
      {"core_ID_tests_arm26_Setup_InverseDynamics.xml", "versions/core_ID_tests_v10901.osim", "arm26.osim",
       "arm26_InverseKinematics.mot", {"arm26_InverseDynamics.sto"}},
      {"core_Analyze_tests_arm26_Setup_InverseDynamics.xml", "versions/core_Analyze_tests_v30000.osim", "arm26.osim",
       "arm26_InverseKinematics.mot", {"arm26_InverseDynamics.sto"}},
      {"core_Analyze_tests_arm26_Setup_StaticOptimization.xml", "versions/core_Analyze_tests_v30000.osim",
       "arm26.osim", "arm26_InverseKinematics.mot",
       {"arm26_StaticOptimization_activation.sto", "arm26_StaticOptimization_force.sto"}},
      {"core_Analyze_tests_arm26_bounds_Setup_StaticOptimization.xml", "versions/core_Analyze_tests_bounds_v20300.osim",
       "arm26_bounds.osim", "arm26_InverseKinematics.mot",  // the tool is named arm26_bounds
       {"arm26_bounds_StaticOptimization_activation.sto", "arm26_bounds_StaticOptimization_force.sto"}},
      {"tutorial_arm26_Setup_InverseDynamics.xml", "arm26.osim", "arm26.osim", "arm26_InverseKinematics_tutorial.mot",
       {"arm26_InverseDynamics.sto"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.setup);
    Stage st("all");
    st.put(std::string("arm26/") + c.model, c.model_as);
    st.put(std::string("arm26/") + c.motion, "arm26_InverseKinematics.mot");
    const std::string setup = st.put(std::string("arm26/setups/") + c.setup, "setup.xml");
    std::vector<std::string> notes;
    sinew::tools::RunToolResult r;
    ASSERT_NO_THROW(r = runSetup(setup, &notes));
    EXPECT_EQ(r.files, c.files);
    EXPECT_EQ(r.so_failed_frames, 0);
    EXPECT_GT(r.frames, 20);
    for (const auto& f : r.files) {
      const Storage t = sinew::models::readStorage(r.results_directory + "/" + f);
      EXPECT_GT(t.rows(), 20u) << f;
    }
  }
  // CMC: a clear error, not a crash.
  try {
    sinew::tools::readSetup(kData + "/arm26/setups/core_CMC_tests_arm26_Setup_CMC.xml");
    ADD_FAILURE() << "CMC setup accepted";
  } catch (const sinew::models::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("ComputedMuscleControl is not supported (yet)"), std::string::npos) << e.what();
  }
}

TEST(RunTool, BadSetupsNameTheSetupAndProperty) {
  Stage st("bad");
  st.put("arm26/arm26.osim", "arm26.osim");
  auto expectError = [&](const std::string& xml, const std::string& expected) {
    const std::string p = st.write("bad.xml", xml);
    try {
      sinew::tools::readSetup(p);
      ADD_FAILURE() << "no error for " << expected;
    } catch (const sinew::models::ParseError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("bad.xml"), std::string::npos) << e.what();
    }
  };
  expectError("<OpenSimDocument><CMCTool name=\"x\"/></OpenSimDocument>", "ComputedMuscleControl is not supported (yet)");
  expectError("<OpenSimDocument><ScaleTool name=\"x\"/></OpenSimDocument>",
              "supported tools: InverseDynamicsTool, AnalyzeTool, ForwardTool");
  expectError("<OpenSimDocument><InverseDynamicsTool><model_file>arm26.osim</model_file>"
              "<coordinates_file>nope.mot</coordinates_file></InverseDynamicsTool></OpenSimDocument>",
              "<coordinates_file>: file 'nope.mot' not found");
  expectError("<OpenSimDocument><InverseDynamicsTool><model_file>arm26.osim</model_file>"
              "<time_range>0 x</time_range></InverseDynamicsTool></OpenSimDocument>",
              "<time_range>: expected two numbers");
  expectError("<OpenSimDocument><AnalyzeTool><model_file>arm26.osim</model_file><AnalysisSet><objects>"
              "<Kinematics name=\"k\"/></objects></AnalysisSet></AnalyzeTool></OpenSimDocument>",
              "the analysis Kinematics is not supported");
  expectError("<OpenSimDocument><InverseDynamicsTool><model_file>arm26.osim</model_file>"
              "</InverseDynamicsTool></OpenSimDocument>",
              "neither coordinates_file nor states_file");
  // Windows separators in a path property resolve (the gait2392 JR setup has one).
  EXPECT_EQ(sinew::tools::resolveSetupPath("/a/b/setup.xml", "Results\\x.sto"), "/a/b/Results/x.sto");
  EXPECT_EQ(sinew::tools::resolveSetupPath("/a/b/setup.xml", "../m.osim"), "/a/m.osim");
  // Unknown properties are collected for the warning, not fatal.
  st.put("arm26/arm26_InverseKinematics_tutorial.mot", "m.mot");
  const std::string p = st.write("unk.xml", "<OpenSimDocument><InverseDynamicsTool name=\"t\"><model_file>arm26.osim"
                                            "</model_file><coordinates_file>m.mot</coordinates_file><frobnicate>1"
                                            "</frobnicate></InverseDynamicsTool></OpenSimDocument>");
  const auto s = sinew::tools::readSetup(p);
  ASSERT_EQ(s.unknown.size(), 1u);
  EXPECT_EQ(s.unknown[0], "frobnicate");
  EXPECT_FALSE(fs::exists(st.dir / "Results"));  // reading writes nothing
}

}  // namespace
