// Issue 24 regressions through the real `sinew` executable: every bad input is
// an error naming the file (and element, column or row) and what was expected;
// no crash, no unbounded message, no write into the current directory
// (docs/reliability.md, "Inputs an adversarial user tried").
#include "spawn.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <sys/wait.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using sinew::reliability::RunLimits;
using sinew::reliability::RunResult;
using sinew::reliability::runSinew;
using sinew::reliability::slurp;

namespace {

const std::string kExe = SINEW_EXE;
const std::string kData = SINEW_DATA_DIR;
const std::string kModel = kData + "/arm26/arm26.osim";
const std::string kMotion = kData + "/arm26/arm26_InverseKinematics.mot";

// Longest stderr a rejected input may produce: the message and the usage line.
constexpr size_t kMaxMessageBytes = 2000;

class InputErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("sinew-inputs-" + std::to_string(::getpid()) + "-" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(root_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path p = root_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  RunResult run(const std::vector<std::string>& args, const RunLimits& limits = {}) const {
    return runSinew(kExe, args, (root_ / "run").string(), limits);
  }
  // arm26.osim with `from` replaced by `to` (each must occur).
  std::string arm26With(const std::string& name, const std::vector<std::pair<std::string, std::string>>& edits) {
    std::string text = slurp(kModel);
    for (const auto& [from, to] : edits) {
      const size_t at = text.find(from);
      EXPECT_NE(at, std::string::npos) << from;
      if (at != std::string::npos) text.replace(at, from.size(), to);
    }
    return write(name, text);
  }
  // Fails the test unless `r` is a clean rejection whose message names every part.
  static void expectRejected(const RunResult& r, const std::vector<std::string>& parts) {
    EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << "\n" << r.err.substr(0, 500);
    EXPECT_NE(r.exit_code, 0) << r.out.substr(0, 500);
    EXPECT_LE(r.err.size(), kMaxMessageBytes) << "message of " << r.err.size() << " bytes: "
                                              << r.err.substr(0, 300);
    for (const auto& p : parts)
      EXPECT_NE(r.err.find(p), std::string::npos) << "message does not name '" << p << "': " << r.err.substr(0, 500);
  }
  fs::path root_;
};

std::string nested(int depth) { return std::string(size_t(depth), '[') + std::string(size_t(depth), ']'); }

std::string wrapScene(const std::string& radius) {
  return R"({"origin": [-2, 0.1, 0], "insertion": [2, 0.1, 0.5], "obstacles": [{"shape": "cylinder", "radius": )" +
         radius + R"(, "position": [0, 0, 0]}]})";
}

// Defect 1: a value nested 100,000 deep made the message's json::dump recurse
// off the stack (exit 139) in `sinew wrap` and `sinew simulate`.
TEST_F(InputErrors, DeeplyNestedSceneValueIsRejectedWithoutCrash) {
  const std::string wrap = write("deep_wrap.json", wrapScene(nested(100000)));
  expectRejected(run({"wrap", wrap}), {wrap, "nesting deeper than 64"});
  const std::string sim = write(
      "deep_sim.json", R"({"bodies": [{"name": "b", "type": "point_mass", "mass": )" + nested(100000) + "}]}");
  expectRejected(run({"simulate", sim, "--out", (root_ / "sim").string()}), {sim, "nesting deeper than 64"});
  EXPECT_FALSE(fs::exists(root_ / "sim"));
}

TEST_F(InputErrors, LongWrongValueIsShownAsTypeAndShortPrefix) {
  std::string big = "[0";
  for (int i = 1; i < 100000; ++i) big += ",0.125";
  big += "]";
  const std::string scene = write("long_radius.json", wrapScene(big));
  expectRejected(run({"wrap", scene}), {scene, "obstacles[0].radius", "expected a number, got array [0,0.125"});
}

TEST_F(InputErrors, DeeplyNestedBatchSummaryIsRejectedByReport) {
  fs::create_directories(root_ / "batch");
  write("batch/summary.json", R"({"trials": )" + nested(100000) + "}");
  expectRejected(run({"report", (root_ / "batch").string()}), {"summary.json", "nesting deeper than 64"});
}

// Defect 2: `sinew id --out ''` wrote its 12 files into the current directory.
TEST_F(InputErrors, EmptyOutIsAnErrorInEveryCommand) {
  const fs::path cwd = root_ / "cwd";
  fs::create_directories(cwd);
  RunLimits in_cwd;
  in_cwd.cwd = cwd.string();
  in_cwd.timeout_s = 300;
  const std::vector<std::vector<std::string>> commands = {
      {"id", "--model", kModel, "--motion", kMotion, "--no-so", "--end", "0.05"},
      {"reactions", "--model", kModel, "--motion", kMotion},
      {"batch", "--manifest", kData + "/arm26/batch/manifest.csv", "--in-process"},
      {"simulate", kData + "/scenes/ribcage.json"},
      {"calibrate", "--model", kModel, "--make-targets", "24,25"},
      {"view", root_.string()}};
  for (const auto& base : commands) {
    for (const std::string& empty : {std::string(), std::string(" ")}) {
      std::vector<std::string> args = base;
      args.insert(args.end(), {"--out", empty});
      const RunResult r = run(args, in_cwd);
      SCOPED_TRACE("sinew " + base[0] + " --out '" + empty + "'");
      expectRejected(r, {"--out", "non-empty output path"});
    }
    std::vector<std::string> args = base;
    args.push_back("--out");  // no value at all
    const RunResult r = run(args, in_cwd);
    EXPECT_NE(r.exit_code, 0) << "sinew " << base[0] << " --out (no value)";
  }
  EXPECT_TRUE(fs::is_empty(cwd)) << "files were written into the current directory";
}

// Defect 6: a cut-off at or above Nyquist was lowered silently to 0.49 f_s while
// summary.json recorded the requested value.
TEST_F(InputErrors, LowpassAtOrAboveNyquistIsRejected) {
  for (const std::string cutoff : {"1e9", "61"}) {
    const fs::path out = root_ / ("out" + cutoff);
    const RunResult r = run({"id", "--model", kModel, "--motion", kMotion, "--no-so", "--lowpass", cutoff, "--out",
                             out.string()});
    expectRejected(r, {kMotion, "Nyquist frequency 60", "expected a cutoff below"});
    EXPECT_FALSE(fs::exists(out));
  }
  const fs::path out = root_ / "ok";  // below Nyquist: the value used is the value recorded
  const RunResult r = run({"id", "--model", kModel, "--motion", kMotion, "--no-so", "--lowpass", "20", "--end", "0.1",
                           "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto s = nlohmann::json::parse(slurp((out / "summary.json").string()));
  EXPECT_EQ(s.at("lowpass_hz").get<double>(), 20.0);
}

// Defect 7: messages that did not name the input.
TEST_F(InputErrors, ZeroMassBodyWithInertiaIsRejectedAtModelLoad) {
  const std::string m = arm26With("zero_mass.osim", {{"<mass>1.5343150000000001</mass>", "<mass>0</mass>"}});
  expectRejected(run({"model", m}), {m, "r_ulna_radius_hand", "zero mass with a non-zero inertia"});
}

TEST_F(InputErrors, MasslessBodyOnAMovingJointIsRejectedAtModelLoad) {
  const std::string m = arm26With("massless.osim", {{"<mass>1.5343150000000001</mass>", "<mass>0</mass>"},
                                                    {"<inertia>0.019281 0.0015709999999999999 0.020062 0 0 0</inertia>",
                                                     "<inertia>0 0 0 0 0 0</inertia>"}});
  expectRejected(run({"model", m}), {m, "r_ulna_radius_hand", "zero mass", "r_elbow"});
}

TEST_F(InputErrors, DirectoriesAndFifosAreRejectedAtOpen) {
  const fs::path dir = root_ / "a_dir.json";
  fs::create_directories(dir);
  expectRejected(run({"wrap", dir.string()}), {dir.string(), "is a directory, expected a regular file"});
  expectRejected(run({"model", dir.string()}), {dir.string(), "is a directory"});
  expectRejected(run({"id", "--model", kModel, "--motion", dir.string(), "--out", (root_ / "o").string()}),
                 {dir.string(), "is a directory"});
  const std::string fifo = (root_ / "motion.mot").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  RunLimits limits;
  limits.timeout_s = 120;  // before the fix the open blocked forever
  expectRejected(run({"id", "--model", kModel, "--motion", fifo, "--out", (root_ / "o").string()}, limits),
                 {fifo, "is a FIFO, expected a regular file"});
  EXPECT_FALSE(fs::exists(root_ / "o"));
}

TEST_F(InputErrors, ManifestWithUtf8BomIsAccepted) {
  const std::string manifest = write("bom.csv", "\xEF\xBB\xBFtrial,model,motion,end\nt1," + kModel + "," + kMotion +
                                                    ",0.05\n");
  const fs::path out = root_ / "batch";
  const RunResult r = run({"batch", "--manifest", manifest, "--out", out.string(), "--in-process", "--no-report"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(out / "t1" / "summary.json")) << r.err;
}

TEST_F(InputErrors, HugeFiniteAngleIsRejectedNamingColumnAndRow) {
  std::istringstream in(slurp(kMotion));
  std::string line, text;
  int data_row = -2;  // the label row follows endheader
  while (std::getline(in, line)) {
    if (data_row >= -1) ++data_row;
    if (line.rfind("endheader", 0) == 0) data_row = -1;
    if (data_row == 5) {  // the 5th data row: r_elbow_flex (3rd cell) = 1e200 degrees
      std::istringstream cells(line);
      std::string c, row;
      for (int i = 0; cells >> c; ++i) row += (i ? "\t" : "") + (i == 2 ? std::string("1e200") : c);
      line = row;
    }
    text += line + "\n";
  }
  const std::string motion = write("huge.mot", text);
  expectRejected(run({"id", "--model", kModel, "--motion", motion, "--no-so", "--out", (root_ / "o").string()}),
                 {motion, "row 5", "r_elbow_flex", "1e+200", "expected a finite |value| <= 1e+06"});
}

TEST_F(InputErrors, SceneMessageSeparatesFileAndField) {
  const std::string scene = write("nan_str.json", R"({"origin": ["nan", 0, 0], "insertion": [2, 0, 0]})");
  expectRejected(run({"wrap", scene}), {scene + ": origin[0]: expected a number, got string \"nan\""});
}

// Defect 5: a wrap object containing a segment end point is skipped for that
// frame; `sinew id` now counts, prints and marks it.
TEST_F(InputErrors, WrapSkipsAreCountedPrintedAndMarked) {
  // BRA-P1 (r_humerus) moved to the centre of the TRI cylinder (r_humerus).
  const std::string m = arm26With(
      "bra_in_tri.osim", {{"<location>0.0067999999999999996 -0.1739 -0.0035999999999999999</location>",
                           "<location>0.0028 -0.29189999999999999 -0.0068999999999999999</location>"}});
  for (const bool skipped : {true, false}) {
    const fs::path out = root_ / (skipped ? "skip" : "plain");
    const RunResult r = run({"id", "--model", skipped ? m : kModel, "--motion", kMotion, "--no-so", "--end", "0.1",
                             "--out", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto s = nlohmann::json::parse(slurp((out / "summary.json").string()));
    const int frames = s.at("frames").get<int>();
    ASSERT_GT(frames, 5);
    const auto& skips = s.at("wrap_skips");
    // Wrapping_diagnostics.sto: column BRA_skipped_TRI, 1 in every frame when skipped.
    std::istringstream sto(slurp((out / "Wrapping_diagnostics.sto").string()));
    std::string line;
    while (std::getline(sto, line) && line.rfind("endheader", 0) != 0) {
    }
    std::getline(sto, line);
    std::istringstream labels(line);
    std::string label;
    int col = -1;
    for (int i = 0; labels >> label; ++i)
      if (label == "BRA_skipped_TRI") col = i;
    ASSERT_GE(col, 0) << "no BRA_skipped_TRI column: " << line;
    int rows = 0, marked = 0;
    while (std::getline(sto, line)) {
      std::istringstream cells(line);
      double v = 0;
      for (int i = 0; i <= col; ++i) cells >> v;
      ++rows;
      marked += v == 1.0;
    }
    EXPECT_EQ(rows, frames);
    if (skipped) {
      ASSERT_EQ(skips.size(), 1u) << skips.dump();
      EXPECT_EQ(skips[0].at("muscle"), "BRA");
      EXPECT_EQ(skips[0].at("wrap_object"), "TRI");
      EXPECT_EQ(skips[0].at("frames").get<int>(), frames);
      EXPECT_EQ(marked, frames);
      EXPECT_NE(r.out.find("wrap skipped: BRA over TRI in " + std::to_string(frames) + " of"), std::string::npos)
          << r.out;
    } else {
      EXPECT_TRUE(skips.empty()) << skips.dump();
      EXPECT_EQ(marked, 0);
      EXPECT_EQ(r.out.find("wrap skipped"), std::string::npos) << r.out;
    }
  }
}

// Defect 3: a second `sinew batch` on the same --out made the first lose a trial
// ("cannot rename: Directory not empty", exit 2). Now one writer per folder.
TEST_F(InputErrors, SecondBatchWriterOnTheSameOutIsRefused) {
  const fs::path out = root_ / "batch";
  const std::string manifest = kData + "/arm26/batch/manifest.csv";
  RunResult first;
  std::thread a([&] {
    first = runSinew(kExe, {"batch", "--manifest", manifest, "--out", out.string(), "--in-process", "--no-report"},
                     (root_ / "first").string());
  });
  const fs::path lock = out / ".sinew-lock";
  for (int i = 0; i < 400 && !fs::exists(lock); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(25));
  const bool saw_lock = fs::exists(lock);
  const RunResult second = run({"batch", "--manifest", manifest, "--out", out.string(), "--in-process", "--no-report"});
  a.join();
  ASSERT_TRUE(saw_lock) << "the first batch never held " << lock << "\n" << first.err;
  expectRejected(second, {out.string() + ": in use by another sinew (pid ", "choose another --out", ".sinew-lock"});
  EXPECT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(first.err.find("cannot rename"), std::string::npos) << first.err;
  EXPECT_FALSE(fs::exists(lock)) << "lock left behind";
}

TEST_F(InputErrors, StaleBatchLockIsTakenOver) {
  const pid_t dead = ::fork();  // a pid that is certainly not running any more
  if (dead == 0) ::_exit(0);
  ::waitpid(dead, nullptr, 0);
  const fs::path out = root_ / "batch";
  fs::create_directories(out);
  write("batch/.sinew-lock", "pid " + std::to_string(dead) + "\nsince 2026-01-01 00:00:00 UTC\n");
  const std::string manifest = write("one.csv", "trial,model,motion,end\nt1," + kModel + "," + kMotion + ",0.05\n");
  const RunResult r = run({"batch", "--manifest", manifest, "--out", out.string(), "--in-process", "--no-report"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("stale lock of pid " + std::to_string(dead)), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out / "t1" / "summary.json"));
  EXPECT_FALSE(fs::exists(out / ".sinew-lock"));
}

// Defect 4: `sinew id` moved its files into --out one by one, so when one rename
// failed (summary.json blocked by a directory of that name) the other 11 new
// files were already in place beside the old ones. Now the whole set is
// switched in; files of the user's in --out stay.
TEST_F(InputErrors, IdResultSetIsSwitchedInWhole) {
  const fs::path out = root_ / "out";
  auto id = [&](const std::string& end) {
    return run({"id", "--model", kModel, "--motion", kMotion, "--no-so", "--end", end, "--out", out.string()});
  };
  ASSERT_EQ(id("0.1").exit_code, 0);
  const std::string old_id = slurp((out / "inverse_dynamics.sto").string());
  fs::remove(out / "summary.json");
  fs::create_directories(out / "summary.json" / "inside");  // blocks a file-by-file rename
  write("out/notes.txt", "the user's own file");
  const RunResult r = id("0.05");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_regular_file(out / "summary.json"));
  const auto s = nlohmann::json::parse(slurp((out / "summary.json").string()));
  EXPECT_LT(s.at("frames").get<int>(), 13);
  EXPECT_NE(slurp((out / "inverse_dynamics.sto").string()), old_id) << "old inverse dynamics left in place";
  EXPECT_EQ(slurp((out / "notes.txt").string()), "the user's own file");
  for (const auto& e : fs::directory_iterator(root_)) {
    const std::string n = e.path().filename().string();
    EXPECT_EQ(n.find(".sinew-"), std::string::npos) << "temporary left: " << e.path();
  }
}

}  // namespace
