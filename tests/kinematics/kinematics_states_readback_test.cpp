// A states file written by `sinew simulate` (OpenSim 4 column names:
// /jointset/<joint>/<coord>/value and /speed, /forceset/<muscle>/activation and
// /fiber_length) read back as a motion: the coordinates are found by state
// path and the speeds are the file's speeds (as OpenSim's AnalyzeTool uses a
// states_file), not derivatives of q. Then `sinew id --motion` on it.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

#include "sinew/engine/kinematics.hpp"
#include "sinew/models/io.hpp"
#include "sinew/models/storage.hpp"

namespace fs = std::filesystem;
namespace e = sinew::engine;

namespace {

const std::string kData = std::string(SINEW_DATA_DIR) + "/arm26/";

// Runs `sinew simulate` once (0.3 s of the tutorial's SO controls) and returns the states file.
const std::string& simulatedStates() {
  static const std::string path = [] {
    const fs::path dir = fs::temp_directory_path() / ("sinew_states_readback_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    const std::string cmd = std::string("\"") + SINEW_CLI + "\" simulate --model \"" + kData +
                            "arm26.osim\" --controls \"" + kData +
                            "reference-opensim-tutorial/StaticOptimization/PhysiologicalResults/"
                            "arm26_StaticOptimization_controls.xml\" --initial-states \"" +
                            kData + "arm26_InitialStates.sto\" --end 0.3 --out \"" + dir.string() + "\" > /dev/null";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    return (dir / "states.sto").string();
  }();
  return path;
}

}  // namespace

TEST(StatesReadback, SimulatedStatesAsMotionUseTheirSpeeds) {
  const sinew::models::Motion m = sinew::models::readMotion(simulatedStates());
  const sinew::models::Storage& s = m.table;
  EXPECT_FALSE(m.in_degrees);  // inDegrees=no
  EXPECT_FALSE(m.notice.has_value());
  ASSERT_GE(s.rows(), 6u);
  const int iq0 = s.columnIndex("/jointset/r_shoulder/r_shoulder_elev/value");
  const int iq1 = s.columnIndex("/jointset/r_elbow/r_elbow_flex/value");
  const int iu0 = s.columnIndex("/jointset/r_shoulder/r_shoulder_elev/speed");
  const int iu1 = s.columnIndex("/jointset/r_elbow/r_elbow_flex/speed");
  ASSERT_TRUE(iq0 >= 0 && iq1 >= 0 && iu0 >= 0 && iu1 >= 0);
  EXPECT_GE(s.columnIndex("/forceset/BIClong/activation"), 0);
  EXPECT_GE(s.columnIndex("/forceset/BIClong/fiber_length"), 0);

  // no filter: the splines pass through the file's q and u at its rows
  const e::CoordinateTrajectories k(s, {"r_shoulder_elev", "r_elbow_flex"}, {true, true}, m.in_degrees,
                                    e::KinematicsOptions{std::nullopt});
  ASSERT_TRUE(k.speedFromMotion(0) && k.speedFromMotion(1));
  Eigen::VectorXd q, qd, qdd;
  double worst_q = 0, worst_u = 0, max_u = 0;
  for (size_t r = 0; r < s.rows(); ++r) {
    k.eval(s.time[r], q, qd, qdd);
    worst_q = std::max({worst_q, std::abs(q[0] - s.data[r][iq0]), std::abs(q[1] - s.data[r][iq1])});
    worst_u = std::max({worst_u, std::abs(qd[0] - s.data[r][iu0]), std::abs(qd[1] - s.data[r][iu1])});
    max_u = std::max(max_u, std::abs(s.data[r][iu1]));
    ASSERT_TRUE(qdd.allFinite());
  }
  EXPECT_LT(worst_q, 1e-12);
  EXPECT_LT(worst_u, 1e-12);
  EXPECT_GT(max_u, 0.1);  // the elbow moves: a real check
  // the speeds are the integrator's; differentiating q agrees closely but not exactly
  e::KinematicsOptions diff{std::nullopt};
  diff.use_speed_columns = false;
  const e::CoordinateTrajectories kd(s, {"r_shoulder_elev", "r_elbow_flex"}, {true, true}, false, diff);
  double d = 0;
  for (size_t r = 1; r + 1 < s.rows(); ++r) {
    kd.eval(s.time[r], q, qd, qdd);
    d = std::max(d, std::abs(qd[1] - s.data[r][iu1]));
  }
  EXPECT_GT(d, 0.0);
  EXPECT_LT(d, 0.05 * max_u);
}

TEST(StatesReadback, SinewIdReadsTheStatesFile) {
  const fs::path out = fs::path(simulatedStates()).parent_path() / "id";
  const std::string cmd = std::string("\"") + SINEW_CLI + "\" id --model \"" + kData + "arm26.osim\" --motion \"" +
                          simulatedStates() + "\" --lowpass none --out \"" + out.string() + "\" > \"" +
                          (out.string() + ".log") + "\" 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const sinew::models::Storage states = sinew::models::readStorage(simulatedStates());
  const sinew::models::Storage id = sinew::models::readStorage((out / "inverse_dynamics.sto").string());
  EXPECT_EQ(id.rows(), states.rows());  // one frame per state row (no filter, no padding)
  EXPECT_GE(id.columnIndex("r_elbow_flex_moment"), 0);

  // Without --lowpass a states file is used as OpenSim's tools use one: unfiltered,
  // its own speeds; said in a notice, and the same results as --lowpass none.
  const fs::path dflt = fs::path(simulatedStates()).parent_path() / "id_default";
  const std::string log = dflt.string() + ".log";
  const std::string cmd2 = std::string("\"") + SINEW_CLI + "\" id --model \"" + kData + "arm26.osim\" --motion \"" +
                           simulatedStates() + "\" --out \"" + dflt.string() + "\" > \"" + log + "\" 2>&1";
  ASSERT_EQ(std::system(cmd2.c_str()), 0) << cmd2;
  std::ifstream lf(log);
  const std::string text((std::istreambuf_iterator<char>(lf)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("is a states file (/speed columns): used unfiltered"), std::string::npos) << text;
  auto bytes = [](const fs::path& f) {
    std::ifstream in(f, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  EXPECT_EQ(bytes(dflt / "inverse_dynamics.sto"), bytes(out / "inverse_dynamics.sto"));
  EXPECT_NE(bytes(dflt / "summary.json").find("\"lowpass_hz\": \"none\""), std::string::npos);
  fs::remove_all(fs::path(simulatedStates()).parent_path());
}
