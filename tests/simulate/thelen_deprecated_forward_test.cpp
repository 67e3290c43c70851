// OpenSim's own forward test (Applications/Forward/tests, testArm26): arm26 with
// every Thelen2003Muscle renamed to Thelen2003Muscle_Deprecated, driven by the
// test's SO controls from its initial states (fibre lengths as they are), compared
// with OpenSim's stored std_arm26_states.sto at the first and last rows, with
// OpenSim's tolerance 5e-3 (testForward.cpp) on coordinates, activations and
// fibre lengths (speeds at t = 1 s: 1.5e-2, see docs/muscles_thelen_deprecated.md).
// The same model read as Thelen2003Muscle (OpenSim 4 formulation) is far off the
// standard, so the formulation dispatch is what makes it match.
#include <gtest/gtest.h>

#include <sinew/engine/engine.hpp>
#include <sinew/forward/simulate_muscles.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

using namespace sinew;
namespace fs = std::filesystem;

const std::string kData = SINEW_DATA_DIR;

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void replaceAll(std::string& s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
}

// The forward test's model (version 20302) with the muscles' element renamed, in a temp dir.
models::Model deprecatedArm26(bool rename = true) {
  std::string xml = readText(kData + "/arm26/versions/core_Forward_tests_v20302.osim");
  EXPECT_FALSE(xml.empty());
  if (rename) {
    replaceAll(xml, "<Thelen2003Muscle ", "<Thelen2003Muscle_Deprecated ");
    replaceAll(xml, "</Thelen2003Muscle>", "</Thelen2003Muscle_Deprecated>");
  }
  const fs::path dir = fs::temp_directory_path() / ("sinew-thelen-deprecated-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(dir);
  const fs::path file = dir / "arm26.osim";
  std::ofstream(file) << xml;
  models::Model model = models::readOsim(file.string());
  fs::remove_all(dir);
  return model;
}

TEST(ThelenDeprecatedForward, ReaderRecordsTheFormulation) {
  const models::Model model = deprecatedArm26();
  ASSERT_EQ(model.muscles.size(), 6u);
  for (const auto& m : model.muscles) {
    EXPECT_EQ(m.type, models::MuscleType::Thelen2003Deprecated) << m.name;
    EXPECT_DOUBLE_EQ(m.params.Vmax0, 5.0) << m.name;    // <Vmax0> 5 in the file
    EXPECT_DOUBLE_EQ(m.params.damping, 0.05) << m.name;  // <damping> 0.05
    EXPECT_DOUBLE_EQ(m.params.max_contraction_velocity, 10.0) << m.name;  // <Vmax>
    EXPECT_STREQ(models::muscleTypeName(m.type), "Thelen2003Muscle_Deprecated");
  }
  bool warned = false;  // SO / muscle analysis fall back to the Thelen2003 curves: said, naming the muscle
  for (const auto& w : model.warnings) warned |= w.find("TRIlong") != std::string::npos && w.find("static optimization") != std::string::npos;
  EXPECT_TRUE(warned);
}

struct Comparison {
  double worst_state = 0, worst_speed_last = 0, worst_elbow = 0;
  std::string worst_what;
};

// Runs OpenSim's arm26 forward test case and compares with its standard at the
// first and last rows (expects finite states and every std column present).
Comparison runForwardTest(bool rename) {
  Comparison cmp;
  const models::Model model = deprecatedArm26(rename);
  engine::Engine eng(model);
  const models::Storage init = models::readStorage(kData + "/arm26/arm26_InitialStates.sto");
  const models::Storage stdr = models::readStorage(kData + "/arm26/forward_deprecated/std_arm26_states.sto");
  const int nc = eng.numCoordinates(), nm = eng.numMuscles();
  Eigen::VectorXd q(nc), u(nc), a(nm);
  forward::MuscleForwardOptions opt;
  opt.initial_fiber_lengths.resize(nm);
  auto initial = [&](const std::string& label) {
    const int c = init.columnIndex(label);
    EXPECT_GE(c, 0) << label;
    return c >= 0 ? init.data[0][std::size_t(c)] : NAN;
  };
  for (int i = 0; i < nc; ++i) {
    q[i] = initial(eng.coordinateNames()[std::size_t(i)]);
    u[i] = initial(eng.coordinateNames()[std::size_t(i)] + "_u");
  }
  for (int i = 0; i < nm; ++i) {
    a[i] = initial(eng.muscleNames()[std::size_t(i)] + ".activation");
    opt.initial_fiber_lengths[i] = initial(eng.muscleNames()[std::size_t(i)] + ".fiber_length");
  }
  const forward::MuscleSignals controls = forward::MuscleSignals::fromControlsXml(
      kData + "/arm26/forward_deprecated/arm26_StaticOptimization_controls.xml", eng.muscleNames());
  opt.end_time = stdr.time.back();  // 1 s
  opt.output_interval = 0.01;
  opt.accuracy = 1e-5;  // the setup's integrator_error_tolerance
  opt.tendon = forward::TendonModel::AsModel;
  const forward::MuscleForwardResult res = forward::simulateMuscleDriven(eng, controls, q, u, a, opt);
  const models::Storage& out = res.states;
  EXPECT_GT(out.rows(), 10u);
  EXPECT_NEAR(out.time.back(), stdr.time.back(), 1e-9);
  // std column -> sinew state path.
  auto sinewLabel = [&](const std::string& s) -> std::string {
    const size_t dot = s.find('.');
    if (dot != std::string::npos) return "/forceset/" + s.substr(0, dot) + "/" + s.substr(dot + 1);
    const bool speed = s.size() > 2 && s.compare(s.size() - 2, 2, "_u") == 0;
    const std::string coord = speed ? s.substr(0, s.size() - 2) : s;
    for (const auto& l : out.labels)
      if (l.size() > coord.size() + 8 && l.find("/" + coord + (speed ? "/speed" : "/value")) != std::string::npos) return l;
    return "";
  };
  for (size_t row : {size_t(0), out.rows() - 1}) {
    // The standard's row at the same time (its rows are the integrator's steps; first and last coincide).
    const size_t sr = row == 0 ? 0 : stdr.rows() - 1;
    EXPECT_NEAR(stdr.time[sr], out.time[row], 1e-9);
    for (size_t c = 0; c < stdr.labels.size(); ++c) {
      const std::string l = sinewLabel(stdr.labels[c]);
      const int oc = out.columnIndex(l);
      EXPECT_GE(oc, 0) << "no sinew column for " << stdr.labels[c] << " ('" << l << "')";
      if (oc < 0) continue;
      const double got = out.data[row][std::size_t(oc)], want = stdr.data[sr][c];
      EXPECT_TRUE(std::isfinite(got)) << l << " at t = " << out.time[row];
      const double diff = std::abs(got - want);
      const bool speed = stdr.labels[c].size() > 2 && stdr.labels[c].compare(stdr.labels[c].size() - 2, 2, "_u") == 0;
      if (speed && row > 0) {
        cmp.worst_speed_last = std::max(cmp.worst_speed_last, diff);
      } else if (diff > cmp.worst_state) {
        cmp.worst_state = diff;
        cmp.worst_what = stdr.labels[c] + " at t = " + std::to_string(out.time[row]);
      }
      if (stdr.labels[c] == "r_elbow_flex") cmp.worst_elbow = std::max(cmp.worst_elbow, diff);
    }
  }
  std::printf("arm26 forward as %s vs OpenSim std (first/last rows): worst |diff| %.3g (%s), speeds at t_end %.3g, "
              "elbow %.3g rad, %d steps\n",
              rename ? "Thelen2003Muscle_Deprecated" : "Thelen2003Muscle", cmp.worst_state, cmp.worst_what.c_str(),
              cmp.worst_speed_last, cmp.worst_elbow, res.steps);
  return cmp;
}

TEST(ThelenDeprecatedForward, Arm26MatchesOpenSimForwardStandard) {
  const Comparison c = runForwardTest(true);
  EXPECT_LT(c.worst_state, 5e-3) << c.worst_what;  // OpenSim testForward's tolerance
  EXPECT_LT(c.worst_speed_last, 1.5e-2);
}

TEST(ThelenDeprecatedForward, OpenSim4FormulationDoesNotMatchTheStandard) {
  // The standard was made with the deprecated muscles; the OpenSim 4 Thelen2003Muscle
  // curves (shifted passive force, exact tendon constants, no damping, Vmax fixed)
  // move the elbow far from it: the formulation matters.
  const Comparison c = runForwardTest(false);
  EXPECT_GT(c.worst_elbow, 0.1);
}

}  // namespace
