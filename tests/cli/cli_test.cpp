// `sinew` argument errors in the project's format ("sinew <cmd>: error: ..."),
// with a suggestion for near misses and the documented exit statuses
// (0 ok, 1 input error, 2 usage, 3 solver failure).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <sstream>
#include <regex>
#include <fstream>
#include <iterator>

#include "spawn.hpp"

namespace {

using sinew::reliability::runSinew;

std::string scratch(const std::string& tag) {
  return (std::filesystem::temp_directory_path() / ("sinew-cli-" + tag + "-" + std::to_string(::getpid()))).string();
}

TEST(Cli, MistypedOptionIsAUsageErrorWithASuggestion) {
  const auto r = runSinew(SINEW_EXE, {"id", "--moton", "x.mot"}, scratch("moton"));
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.err.rfind("sinew id: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("did you mean `--motion`?"), std::string::npos) << r.err;
}

TEST(Cli, MissingPositionalAndBadValueAreUsageErrors) {
  const auto a = runSinew(SINEW_EXE, {"run-tool"}, scratch("runtool"));
  EXPECT_EQ(a.exit_code, 2) << a.err;
  EXPECT_EQ(a.err.rfind("sinew run-tool: error: ", 0), 0u) << a.err;
  const auto b = runSinew(SINEW_EXE, {"id", "--lowpass", "abc", "--out", scratch("lp")}, scratch("lowpass"));
  EXPECT_EQ(b.exit_code, 2) << b.err;
  EXPECT_NE(b.err.find("sinew id: error: --lowpass"), std::string::npos) << b.err;
}

TEST(Cli, UnknownCommandSuggestsTheNearestOne) {
  const auto r = runSinew(SINEW_EXE, {"idd"}, scratch("idd"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown command 'idd'; did you mean `id`?"), std::string::npos) << r.err;
}

TEST(Cli, VersionAndHelpCommand) {
  const auto v = runSinew(SINEW_EXE, {"--version"}, scratch("version"));
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out.rfind("sinew 0.1.0", 0), 0u) << v.out;
  const auto h = runSinew(SINEW_EXE, {"help", "id"}, scratch("help"));
  EXPECT_EQ(h.exit_code, 0) << h.err;
  EXPECT_NE(h.out.find("--motion"), std::string::npos) << h.out;
  const auto n = runSinew(SINEW_EXE, {}, scratch("none"));
  EXPECT_EQ(n.exit_code, 2);
}

TEST(Cli, InputErrorsExitWithOne) {
  const auto r = runSinew(SINEW_EXE, {"model", "/nonexistent/model.osim"}, scratch("input"));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(r.err.rfind("sinew model: error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/model.osim"), std::string::npos) << r.err;
}

TEST(Cli, ReactionsFilterTheMotionAsSinewIdByDefault) {
  // One default for both commands (6 Hz), printed: the same motion gave reactions 0.11 N apart.
  const std::string data = SINEW_DATA_DIR;
  const std::vector<std::string> base{"reactions", "--model", data + "/arm26/arm26.osim", "--motion",
                                      data + "/arm26/arm26_InverseKinematics_tutorial.mot"};
  auto run = [&](const std::string& tag, const std::vector<std::string>& extra) {
    std::vector<std::string> a = base;
    const std::string out = scratch("rx-" + tag);
    std::filesystem::remove_all(out);
    a.insert(a.end(), {"--out", out});
    a.insert(a.end(), extra.begin(), extra.end());
    const auto r = runSinew(SINEW_EXE, a, out + "-log");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const std::string text = sinew::reliability::slurp(out + "/JointReaction_ReactionLoads.sto");
    std::filesystem::remove_all(out);
    return std::make_pair(r.out, text);
  };
  const auto d = run("default", {}), six = run("six", {"--lowpass", "6"}), none = run("none", {"--lowpass", "none"});
  EXPECT_NE(d.first.find("low-pass: 6.000000 Hz (default"), std::string::npos) << d.first;
  EXPECT_FALSE(d.second.empty());
  EXPECT_EQ(d.second, six.second);
  EXPECT_NE(d.second, none.second);
}

TEST(Cli, ReservesOnAModelWithoutMusclesAreNotDroppedSilently) {
  const std::string data = SINEW_DATA_DIR;
  std::string osim = sinew::reliability::slurp(data + "/arm26/arm26.osim");
  const size_t a = osim.find("<ForceSet"), b = osim.find("</ForceSet>");
  ASSERT_NE(a, std::string::npos);
  ASSERT_NE(b, std::string::npos);
  osim.erase(a, b + std::string("</ForceSet>").size() - a);  // no muscles left
  const std::string dir = scratch("nomuscles");
  std::filesystem::create_directories(dir);
  { std::ofstream(dir + "/arm26_nomuscles.osim") << osim; }
  const auto r = runSinew(SINEW_EXE,
                          {"id", "--model", dir + "/arm26_nomuscles.osim", "--reserves",
                           data + "/arm26/arm26_Reserve_Actuators.xml", "--out", dir + "/out"},
                          dir + "/log");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("static optimization not run: the model has no muscles (its reserve/residual actuators "
                       "are not used)"), std::string::npos) << r.out;
  std::filesystem::remove_all(dir);
}

TEST(Cli, BatchCountsSolverFailuresAsTheirOwnStatus) {
  // This trial has 7 failed static-optimization frames (no reserves): it was counted "ok", exit 0.
  const std::string data = SINEW_DATA_DIR;
  const std::string out = scratch("batch-solver");
  std::filesystem::remove_all(out);
  const auto r = runSinew(SINEW_EXE,
                          {"batch", "--model", data + "/arm26/arm26.osim", "--motions",
                           data + "/arm26/batch/shp15_el020_125_f100.mot", "--out", out, "--in-process", "--no-report"},
                          out + "-log");
  EXPECT_EQ(r.exit_code, 3) << r.out << r.err;  // as sinew id
  EXPECT_NE(r.out.find("(0 ok, 1 solver-failures, 0 skipped, 0 failed)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("SOLVER FAILURES shp15_el020_125_f100: 7 static-optimization frame(s)"), std::string::npos)
      << r.out;
  const std::string js = sinew::reliability::slurp(out + "/summary.json");
  EXPECT_NE(js.find("\"solver_failures\": 1"), std::string::npos) << js;
  EXPECT_NE(js.find("\"status\": \"solver-failures\""), std::string::npos) << js;
  std::filesystem::remove_all(out);
}

TEST(Cli, ReportOnAnIdFolderSaysWhatItIs) {
  // Was: "unexpected content ([json.exception.out_of_range.403] key 'trials' not found)".
  const std::string dir = scratch("report-id");
  std::filesystem::create_directories(dir);
  { std::ofstream(dir + "/summary.json") << R"({"model": "m.osim", "motion": "q.mot", "static_optimization": {}})"; }
  const auto r = runSinew(SINEW_EXE, {"report", dir}, dir + "-log");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("not a `sinew batch` summary"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("this is a `sinew id` result folder"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

TEST(Cli, AMotionInDegreesReadAsRadiansIsCaughtBeforeAnyWork) {
  // Was: elbow ~90 rad, 31 s of work, then 110 lines of Ipopt Maximum_Iterations_Exceeded and exit 3.
  const std::string data = SINEW_DATA_DIR;
  const std::string out = scratch("units");
  const auto r = runSinew(SINEW_EXE,
                          {"id", "--motion", data + "/arm26/arm26_InverseKinematics_tutorial.mot", "--in-degrees", "no",
                           "--out", out},
                          out + "-log");
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("arm26_InverseKinematics_tutorial.mot: column 'r_"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("outside its range"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the unit flag is the likely cause"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  // The same file with its own unit decides nothing wrong.
  const auto ok = runSinew(SINEW_EXE, {"id", "--no-so", "--out", out}, out + "-log2");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  std::filesystem::remove_all(out);
}

// Issue 23 (7): a calibration with few starts can end worse than the model's
// own path; the console says so (and calibration.json marks it).
TEST(Cli, CalibrationWorseThanTheModelSaysSo) {
  const std::string data = SINEW_DATA_DIR, dir = scratch("calibrate-worse"), t = dir + "/targets";
  const auto make = runSinew(SINEW_EXE, {"calibrate", "--model", data + "/arm26/arm26.osim", "--make-targets",
                                         "24,25", "--out", t}, dir + "-log");
  ASSERT_EQ(make.exit_code, 0) << make.err;
  const auto r = runSinew(SINEW_EXE,
                          {"calibrate", "--model", data + "/arm26/arm26.osim", "--muscle", "TRIlong", "--starts", "1",
                           "--motion", t + "/calibration_q.mot", "--moment-arms",
                           t + "/calibration_MuscleAnalysis_MomentArm_r_shoulder_elev.sto",
                           t + "/calibration_MuscleAnalysis_MomentArm_r_elbow_flex.sto", "--out", dir + "/out"},
                          dir + "-log");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("note: TRIlong fits the targets worse than the model's own path"), std::string::npos) << r.out;
  std::ifstream js(dir + "/out/calibration.json");
  const std::string text((std::istreambuf_iterator<char>(js)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"worse_than_model\": true"), std::string::npos);
  std::filesystem::remove_all(dir);
  for (const char* ext : {"-log.stdout", "-log.stderr"}) std::filesystem::remove(dir + ext);
}

// Issue 23 (4): `sinew model` took the model positionally while `sinew id`
// needed --model; every command now takes both forms.
TEST(Cli, TheModelIsAcceptedPositionallyAndAsModelEverywhere) {
  const std::string data = SINEW_DATA_DIR, dir = scratch("model-forms");
  const std::string osim = data + "/arm26/arm26.osim", mot = data + "/arm26/arm26_InverseKinematics.mot";
  const auto a = runSinew(SINEW_EXE, {"model", "--model", osim}, dir + "-a");
  EXPECT_EQ(a.exit_code, 0) << a.err;
  const auto b = runSinew(SINEW_EXE, {"id", osim, "--motion", mot, "--no-so", "--end", "0.1", "--out", dir + "/id"},
                          dir + "-b");
  EXPECT_EQ(b.exit_code, 0) << b.err;
  const auto c = runSinew(SINEW_EXE, {"reactions", osim, "--motion", mot, "--out", dir + "/rx"}, dir + "-c");
  EXPECT_EQ(c.exit_code, 0) << c.err;
  const auto d = runSinew(SINEW_EXE, {"id", osim, "--model", data + "/gait/gait2392/subject01_simbody.osim",
                                      "--motion", mot, "--out", dir + "/twice"}, dir + "-d");
  EXPECT_EQ(d.exit_code, 2) << "two models given: a usage error";
  std::filesystem::remove_all(dir);
  for (const char* k : {"-a", "-b", "-c", "-d"})
    for (const char* ext : {".stdout", ".stderr"}) std::filesystem::remove(dir + k + ext);
}

// Issue 23 (6): `sinew bench wrapping` wrote ./results/bench/*.csv as a side
// effect; benches write only where asked. And (7): the batch ETA said 0 s with
// most of the work left when the first trials were resumed ones.
TEST(Cli, BenchWritesNothingUnaskedAndBatchEtaIgnoresResumedTrials) {
  const std::string data = SINEW_DATA_DIR, dir = scratch("bench-eta");
  std::filesystem::create_directories(dir + "/cwd");
  sinew::reliability::RunLimits in_cwd;
  in_cwd.cwd = dir + "/cwd";
  const auto b = runSinew(SINEW_EXE, {"bench", "wrapping", "--quick"}, dir + "-b", in_cwd);
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir + "/cwd")) << "sinew bench wrapping wrote into the current folder";
  EXPECT_NE(b.out.find("not written (--csv PATH)"), std::string::npos) << b.out;

  const std::string bd = data + "/arm26/batch/";
  { std::ofstream(dir + "/m.csv") << "trial,model,motion,reserves,start,end,lowpass,criterion,exponent\n"
                                  << "a," << bd << "../arm26.osim," << bd << "shm40_el010_090_f050.mot,,0,0.2,6,physiological,2\n"
                                  << "b," << bd << "../arm26.osim," << bd << "shm40_el010_090_f075.mot,,0,0.2,6,physiological,2\n"; }
  const std::vector<std::string> args = {"batch", "--manifest", dir + "/m.csv", "--out", dir + "/out", "--in-process"};
  ASSERT_EQ(runSinew(SINEW_EXE, args, dir + "-c").exit_code, 0);
  std::filesystem::remove_all(dir + "/out/b");  // a resumed, then a running trial
  const auto r = runSinew(SINEW_EXE, args, dir + "-d");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("1/2 done, 0 failed, 1 skipped"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("ETA unknown until a trial finishes"), std::string::npos) << r.err;
  const size_t line = r.err.find("[batch] 1/2 done");
  ASSERT_NE(line, std::string::npos) << r.err;
  const std::string first = r.err.substr(line, r.err.find('\n', line) - line);
  EXPECT_EQ(first.find("ETA 0 s"), std::string::npos) << first;
  std::filesystem::remove_all(dir);
  for (const char* k : {"-b", "-c", "-d"})
    for (const char* ext : {".stdout", ".stderr"}) std::filesystem::remove(dir + k + ext);
}

// Issue 23 (7): summary.json lacked the `files` key that `sinew id --help`
// lists. It now names exactly the files of the result set.
TEST(Cli, IdSummaryListsItsFiles) {
  const std::string data = SINEW_DATA_DIR, dir = scratch("summary-files");
  const auto r = runSinew(SINEW_EXE, {"id", "--model", data + "/arm26/arm26.osim", "--motion",
                                      data + "/arm26/arm26_InverseKinematics.mot", "--end", "0.1", "--out", dir + "/out"},
                          dir + "-log");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream js(dir + "/out/summary.json");
  const std::string text((std::istreambuf_iterator<char>(js)), std::istreambuf_iterator<char>());
  const size_t k = text.find("\"files\": [");
  ASSERT_NE(k, std::string::npos) << "summary.json has no files key";
  const std::string list = text.substr(k, text.find(']', k) - k);
  size_t listed = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir + "/out")) {
    const std::string n = e.path().filename().string();
    if (n[0] == '.') continue;  // the lock, while a run holds it
    ++listed;
    EXPECT_NE(list.find("\"" + n + "\""), std::string::npos) << n << " not listed in summary.json files";
  }
  EXPECT_GE(listed, 12u);
  EXPECT_EQ(static_cast<size_t>(std::count(list.begin(), list.end(), ',')) + 1, listed);
  std::filesystem::remove_all(dir);
  for (const char* ext : {"-log.stdout", "-log.stderr"}) std::filesystem::remove(dir + ext);
}

// Issue 23 (7): the batch report's mean ± 1 SD activation bands went below 0
// (24 shipped trials); they are clipped to [0, 1]. Checked in the SVG: no band
// point lies below the chart's 0 grid line.
TEST(Cli, BatchReportActivationBandsStayAboveZero) {
  const std::string data = SINEW_DATA_DIR, dir = scratch("sd-bands");
  const auto r = runSinew(SINEW_EXE, {"batch", "--manifest", data + "/arm26/batch/manifest.csv", "--out", dir + "/out",
                                      "--in-process", "--quiet"}, dir + "-log");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(dir + "/out/report.html");
  const std::string h((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  int charts = 0;
  for (size_t p = h.find("data-kind=\"activation\""); p != std::string::npos;
       p = h.find("data-kind=\"activation\"", p + 1)) {
    const std::string svg = h.substr(p, h.find("</svg>", p) - p);
    std::smatch zero, band;
    // The grid line drawn just before the "0.0" tick label.
    ASSERT_TRUE(std::regex_search(svg, zero, std::regex("y1=\"([-0-9.]+)\" x2=\"[-0-9.]+\" y2=\"[-0-9.]+\" "
                                                        "stroke=\"#e3e3e3\"/><text [^>]*>0(\\.0*)?</text>")));
    ASSERT_TRUE(std::regex_search(svg, band, std::regex("<g class=\"band\"[^>]*><polygon points=\"([^\"]*)\"")));
    const double y_zero = std::stod(zero[1]);
    std::istringstream pts(band[1].str());
    std::string xy;
    double lowest = -1e9;  // largest y pixel = lowest point
    while (pts >> xy) lowest = std::max(lowest, std::stod(xy.substr(xy.find(',') + 1)));
    EXPECT_LE(lowest, y_zero + 0.05) << "an activation band goes below 0 (chart " << charts << ")";
    ++charts;
  }
  EXPECT_EQ(charts, 6);
  std::filesystem::remove_all(dir);
  for (const char* ext : {"-log.stdout", "-log.stderr"}) std::filesystem::remove(dir + ext);
}

}  // namespace
