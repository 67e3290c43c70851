// sinew batch: determinism across worker counts, failure isolation, resume,
// and evaluating one shared model from two threads.
#include <gtest/gtest.h>

#include <sinew/batch/batch.hpp>
#include <sinew/report/batch_report.hpp>
#include <sinew/engine/errors.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;
using namespace sinew::engine;
using namespace sinew::batch;

namespace {

const std::string kData = SINEW_DATA_DIR;

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// Every file of every trial directory: relative path -> bytes.
std::map<std::string, std::string> trialFiles(const fs::path& out) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.is_regular_file() && e.path().parent_path() != out)
      m[fs::relative(e.path(), out).string()] = slurp(e.path());
  return m;
}

std::vector<BatchTrial> smallTrials() {
  std::vector<BatchTrial> v;
  for (const char* m : {"shm40_el010_090_f125", "shp15_el020_125_f100", "shm10_el010_090_f075"}) {
    BatchTrial t;
    t.id = m;
    t.model = kData + "/arm26/arm26.osim";
    t.motion = kData + "/arm26/batch/" + m + ".mot";
    t.reserves = kData + "/arm26/arm26_Reserve_Actuators.xml";
    t.start = 0.0;
    t.end = 0.2;
    v.push_back(t);
  }
  return v;
}

class BatchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("sinew_batch_test_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path root_;
};

// jobs = 0: in-process (no worker processes).
BatchSummary run(const std::vector<BatchTrial>& t, const fs::path& out, int jobs, bool force = false) {
  BatchOptions o;
  o.out_dir = out.string();
  o.jobs = std::max(1, jobs);
  o.in_process = jobs == 0;
  o.force = force;
  return runBatch(t, o);
}

size_t count(const std::string& hay, const std::string& needle) {
  size_t n = 0;
  for (size_t p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
  return n;
}

}  // namespace

TEST_F(BatchTest, InProcessAndTwoWorkersGiveByteIdenticalTrialFiles) {
  const auto trials = smallTrials();
  const auto s1 = run(trials, root_ / "j1", 0);
  const auto s2 = run(trials, root_ / "j2", 2);
  ASSERT_EQ(s1.failed, 0) << s1.trials[0].error;
  ASSERT_EQ(s2.failed, 0);
  const auto f1 = trialFiles(root_ / "j1"), f2 = trialFiles(root_ / "j2");
  EXPECT_GE(f1.size(), 3u * 14u);
  ASSERT_EQ(f1.size(), f2.size());
  for (const auto& [name, bytes] : f1) {
    ASSERT_TRUE(f2.count(name)) << name;
    EXPECT_TRUE(bytes == f2.at(name)) << name << " differs between in-process and 2 worker processes";
  }
  // Metrics are physical: elbow reaction positive, peak >= mean, weight = forearm+hand.
  const auto model = sinew::models::readOsim(kData + "/arm26/arm26.osim");
  const auto* forearm = model.findBody("r_ulna_radius_hand");
  ASSERT_NE(forearm, nullptr);
  bool saw_elbow = false;
  for (const auto& j : s1.trials[0].joints) {
    EXPECT_GE(j.peak_force, j.mean_force);
    EXPECT_GT(j.peak_force, 0);
    if (j.joint == "r_elbow") {
      saw_elbow = true;
      EXPECT_NEAR(j.distal_weight, forearm->mass * std::abs(model.gravity[1]), 1e-9);  // arm26: g = (0, -9.8065, 0)
      EXPECT_EQ(j.coordinate, "r_elbow_flex");
      EXPECT_GT(j.peak_joint_moment, 0);
      EXPECT_NEAR(j.reserve_share, j.max_reserve / j.peak_joint_moment, 1e-12);
    }
  }
  EXPECT_TRUE(saw_elbow);
  EXPECT_TRUE(fs::exists(root_ / "j1" / "summary.csv"));
  EXPECT_TRUE(fs::exists(root_ / "j1" / "summary.json"));
  // Worker processes report their CPU time; the in-process run does not measure it.
  for (const auto& t : s2.trials) EXPECT_GT(t.cpu_s, 0) << t.trial.id;

  // The report: per reaction 4 time charts (|F|, Fx, Fy, Fz), one bar chart, one
  // activation chart per arm26 muscle (6), one moment-arm chart per coordinate (2).
  const std::string html = slurp(root_ / "j2" / "report.html");
  const size_t reactions = s2.trials[0].joints.size();
  ASSERT_GE(reactions, 2u);
  EXPECT_EQ(count(html, "data-kind=\"reaction\""), 4 * reactions);
  EXPECT_EQ(count(html, "data-kind=\"peak\""), 1u);
  EXPECT_EQ(count(html, "data-kind=\"activation\""), 6u);
  EXPECT_EQ(count(html, "data-kind=\"momentarm\""), 2u);
  EXPECT_EQ(html.find("NaN"), std::string::npos);
  EXPECT_EQ(html.find("http://"), html.find("http://www.w3.org/2000/svg"));  // only the SVG namespace
  EXPECT_EQ(html.find("https://"), std::string::npos);
  // `sinew report` regenerates the same bytes from the files.
  const std::string again = (fs::remove(root_ / "j2" / "report.html"), sinew::report::writeBatchReport((root_ / "j2").string()));
  EXPECT_EQ(slurp(again), html);
}

TEST_F(BatchTest, BadTrialIsRecordedAndOthersSucceed) {
  auto trials = smallTrials();
  trials.resize(2);
  BatchTrial bad = trials[0];
  bad.id = "missing";
  bad.motion = kData + "/arm26/batch/no_such_motion.mot";
  trials.insert(trials.begin() + 1, bad);
  const auto s = run(trials, root_ / "out", 2);
  EXPECT_EQ(s.failed, 1);
  EXPECT_EQ(s.trials[1].status, TrialResult::Status::Failed);
  EXPECT_NE(s.trials[1].error.find("no_such_motion.mot"), std::string::npos) << s.trials[1].error;
  EXPECT_EQ(s.trials[0].status, TrialResult::Status::Ok);
  EXPECT_EQ(s.trials[2].status, TrialResult::Status::Ok);
  EXPECT_FALSE(fs::exists(root_ / "out" / "missing"));
  const std::string csv = slurp(root_ / "out" / "summary.csv");
  EXPECT_NE(csv.find("missing,failed"), std::string::npos);
  for (const auto& e : fs::directory_iterator(root_ / "out"))
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
}

TEST_F(BatchTest, RerunSkipsCompletedTrialsUnlessForcedOrChanged) {
  auto trials = smallTrials();
  trials.resize(2);
  const auto first = run(trials, root_ / "out", 2);
  ASSERT_EQ(first.failed, 0);
  const auto again = run(trials, root_ / "out", 2);
  EXPECT_EQ(again.skipped, 2);
  // Skipped trials report the stored metrics.
  ASSERT_EQ(again.trials[0].joints.size(), first.trials[0].joints.size());
  EXPECT_EQ(again.trials[0].joints[1].peak_force, first.trials[0].joints[1].peak_force);
  // An incomplete trial directory (a file lost) is rerun.
  fs::remove(root_ / "out" / trials[1].id / "inverse_dynamics.sto");
  trials[0].exponent = 3;  // changed options -> new hash
  const auto third = run(trials, root_ / "out", 1);
  EXPECT_EQ(third.skipped, 0);
  EXPECT_TRUE(fs::exists(root_ / "out" / trials[1].id / "inverse_dynamics.sto"));
  EXPECT_EQ(run(trials, root_ / "out", 1, /*force=*/true).skipped, 0);
  EXPECT_EQ(run(trials, root_ / "out", 1).skipped, 2);
}

TEST_F(BatchTest, ManifestRelativePathsAndErrors) {
  fs::create_directories(root_);
  const auto trials = readManifest(kData + "/arm26/batch/manifest.csv");
  ASSERT_GE(trials.size(), 20u);
  EXPECT_TRUE(fs::exists(trials[0].model)) << trials[0].model;
  EXPECT_TRUE(fs::exists(trials[0].motion)) << trials[0].motion;
  EXPECT_TRUE(fs::exists(trials[0].reserves)) << trials[0].reserves;
  {
    std::ofstream f(root_ / "g.csv");
    f << "trial,model,motion,external_loads\ng,x.osim,y.mot,grf/loads.xml\nh,x.osim,y.mot,\n";
  }
  const auto gait = readManifest((root_ / "g.csv").string());
  ASSERT_EQ(gait.size(), 2u);
  EXPECT_EQ(fs::path(gait[0].external_loads), root_ / "grf" / "loads.xml");
  EXPECT_TRUE(gait[1].external_loads.empty());
  {
    std::ofstream f(root_ / "m.csv");
    f << "trial,model,motion,exponent\na,x.osim,y.mot,2\nb,x.osim,y.mot,zero\n";
  }
  try {
    readManifest((root_ / "m.csv").string());
    FAIL() << "expected BatchError";
  } catch (const BatchError& e) {
    EXPECT_NE(std::string(e.what()).find("m.csv:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("exponent"), std::string::npos) << e.what();
  }
}

TEST(BatchThreads, SharedModelEvaluatedFromTwoThreadsGivesSameResultsWithoutSO) {
  const auto model = sinew::models::readOsim(kData + "/arm26/arm26.osim");
  std::vector<sinew::models::Storage> motions;
  for (const char* m : {"shm40_el010_090_f125", "shp15_el020_125_f050"})
    motions.push_back(sinew::models::readStorage(kData + "/arm26/batch/" + m + ".mot"));
  // Static optimization is off: Ipopt's MUMPS is not thread-safe (runBatch uses
  // worker processes for that); everything else (model, Engine, Simbody, NGV
  // wrapping, ID, reactions) must give identical results from two threads.
  PipelineOptions opt;
  opt.end_time = 0.15;
  opt.run_static_optimization = false;
  opt.reserves = sinew::models::readActuators(kData + "/arm26/arm26_Reserve_Actuators.xml", model);
  std::vector<PipelineResult> seq, par(2);
  for (const auto& m : motions) seq.push_back(runPipeline(model, m, true, opt));
  std::thread a([&] { par[0] = runPipeline(model, motions[0], true, opt); });
  std::thread b([&] { par[1] = runPipeline(model, motions[1], true, opt); });
  a.join();
  b.join();
  for (int k = 0; k < 2; ++k) {
    ASSERT_FALSE(seq[k].reactions.data.empty());
    EXPECT_EQ(seq[k].reactions.data, par[k].reactions.data) << "trial " << k;
    EXPECT_EQ(seq[k].inverse_dynamics.data, par[k].inverse_dynamics.data) << "trial " << k;
    EXPECT_EQ(seq[k].length.data, par[k].length.data) << "trial " << k;
  }
}
