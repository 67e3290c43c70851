// Fault injection for `sinew id` and `sinew reactions`: output
// directory unwritable, disk full (a 44-48 KiB tmpfs when we may mount one,
// RLIMIT_FSIZE with SIGXFSZ ignored otherwise / in addition). Every case must
// exit non-zero with an error naming the path and leave no partial file: the
// output directory holds either nothing or the previous complete results, and no
// temporary file or directory remains.
#include "spawn.hpp"

#include <gtest/gtest.h>

#include <sys/mount.h>

#include <filesystem>
#include <algorithm>
#include <climits>
#include <cstdint>
#include <fstream>
#include <map>

namespace fs = std::filesystem;
using sinew::reliability::RunLimits;
using sinew::reliability::runSinew;

namespace {

const std::string kExe = SINEW_EXE;
const std::string kData = SINEW_DATA_DIR;

class Faults : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("sinew-faults-" + std::to_string(::getpid()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override {
    if (mounted_) ::umount(mnt_.c_str());
    std::error_code ec;
    fs::permissions(root_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(root_, ec);
  }
  // A tmpfs of `kib` KiB at root_/mnt (needs CAP_SYS_ADMIN); false if not possible.
  bool mountTmpfs(int kib, bool read_only = false) {
    mnt_ = (root_ / "mnt").string();
    fs::create_directories(mnt_);
    const std::string opts = "size=" + std::to_string(kib) + "k";
    mounted_ = ::mount("tmpfs", mnt_.c_str(), "tmpfs", read_only ? MS_RDONLY : 0, opts.c_str()) == 0;
    return mounted_;
  }
  std::vector<std::string> idArgs(const std::string& out) const {
    return {"id", "--model", kData + "/arm26/arm26.osim", "--motion", kData + "/arm26/arm26_InverseKinematics.mot",
            "--start", "0", "--end", "0.1", "--out", out};
  }
  std::vector<std::string> reactionsArgs(const std::string& out) const {
    return {"reactions", "--model", kData + "/arm26/arm26.osim", "--motion",
            kData + "/arm26/arm26_InverseKinematics.mot", "--out", out};
  }
  // Every regular file below `dir` (path -> bytes).
  static std::map<std::string, std::string> files(const fs::path& dir) {
    std::map<std::string, std::string> m;
    if (!fs::exists(dir)) return m;
    for (const auto& e : fs::recursive_directory_iterator(dir))
      if (e.is_regular_file()) m[e.path().string()] = sinew::reliability::slurp(e.path().string());
    return m;
  }
  static void expectFailedCleanly(const sinew::reliability::RunResult& r, const std::string& path_in_message) {
    EXPECT_EQ(r.signal, 0) << "killed by signal " << r.signal << "\n" << r.err;
    EXPECT_NE(r.exit_code, 0) << r.out;
    EXPECT_NE(r.err.find("error"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(path_in_message), std::string::npos) << "message does not name " << path_in_message
                                                             << ": " << r.err;
  }
  // No temporary files/directories anywhere under `dir`.
  static void expectNoTemporaries(const fs::path& dir) {
    for (const auto& e : fs::recursive_directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      EXPECT_EQ(n.find(".tmp-"), std::string::npos) << e.path();
      EXPECT_EQ(n.find(".sinew-tmp-"), std::string::npos) << e.path();
    }
  }

  fs::path root_;
  std::string mnt_;
  bool mounted_ = false;
};

TEST_F(Faults, IdDiskFullTmpfs) {
  // 44 KiB: a .sto table fails; 48 KiB: the tables fit, summary.json does not.
  for (int kib : {44, 48}) {
    if (!mountTmpfs(kib)) GTEST_SKIP() << "cannot mount a tmpfs here (not root / no CAP_SYS_ADMIN)";
    const std::string out = mnt_ + "/out";
    const auto r = runSinew(kExe, idArgs(out), (root_ / "run").string());
    expectFailedCleanly(r, mnt_);
    EXPECT_TRUE(files(mnt_).empty()) << kib << " KiB: files left behind";
    expectNoTemporaries(mnt_);
    ASSERT_EQ(::umount(mnt_.c_str()), 0);
    mounted_ = false;
  }
}

TEST_F(Faults, IdFileSizeLimitKeepsPreviousResults) {
  const fs::path out = root_ / "out";
  const auto ok = runSinew(kExe, idArgs(out.string()), (root_ / "run").string());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto before = files(out);
  ASSERT_GE(before.size(), 10u);
  for (long limit : {1500L, 4000L}) {  // > the error message: stderr is captured in a file too
    RunLimits lim;
    lim.file_size_bytes = limit;
    const auto r = runSinew(kExe, idArgs(out.string()), (root_ / "run").string(), lim);
    expectFailedCleanly(r, out.string());
    EXPECT_EQ(files(out), before) << "limit " << limit << ": previous results changed";
    expectNoTemporaries(root_);
  }
}

TEST_F(Faults, IdOutputUnderARegularFile) {
  const fs::path blocker = root_ / "not_a_dir";
  { std::ofstream(blocker) << "x"; }
  const std::string out = (blocker / "out").string();
  const auto r = runSinew(kExe, idArgs(out), (root_ / "run").string());
  expectFailedCleanly(r, out);
  EXPECT_EQ(files(root_).size(), 3u);  // blocker + captured stdout/stderr
  expectNoTemporaries(root_);
}

TEST_F(Faults, IdReadOnlyDirectory) {
  std::string dir;
  if (::geteuid() == 0) {  // root ignores permission bits: use a read-only tmpfs
    if (!mountTmpfs(64, /*read_only=*/true)) GTEST_SKIP() << "root without CAP_SYS_ADMIN";
    dir = mnt_;
  } else {
    dir = (root_ / "ro").string();
    fs::create_directories(dir);
    fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  }
  const std::string out = dir + "/out";
  const auto r = runSinew(kExe, idArgs(out), (root_ / "run").string());
  expectFailedCleanly(r, out);
  EXPECT_TRUE(files(dir).empty());
}

TEST_F(Faults, ReactionsDiskFull) {
  if (!mountTmpfs(8)) GTEST_SKIP() << "cannot mount a tmpfs here";
  const std::string out = mnt_ + "/out";
  const auto r = runSinew(kExe, reactionsArgs(out), (root_ / "run").string());
  expectFailedCleanly(r, out);
  EXPECT_TRUE(files(mnt_).empty());
  expectNoTemporaries(mnt_);
}

TEST_F(Faults, ReactionsFileSizeLimitKeepsPreviousResults) {
  const fs::path out = root_ / "out";
  const auto ok = runSinew(kExe, reactionsArgs(out.string()), (root_ / "run").string());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto before = files(out);
  ASSERT_EQ(before.size(), 1u);
  RunLimits lim;
  lim.file_size_bytes = 2000;
  const auto r = runSinew(kExe, reactionsArgs(out.string()), (root_ / "run").string(), lim);
  expectFailedCleanly(r, out.string());
  EXPECT_EQ(files(out), before);
  expectNoTemporaries(root_);
}

TEST_F(Faults, ReactionsFailedWriteLeavesNoNewDirectory) {
  const fs::path out = root_ / "fresh" / "out";
  fs::create_directories(out.parent_path());
  RunLimits lim;
  lim.file_size_bytes = 2000;
  const auto r = runSinew(kExe, reactionsArgs(out.string()), (root_ / "run").string(), lim);
  expectFailedCleanly(r, out.string());
  EXPECT_FALSE(fs::exists(out)) << "a failed write created " << out;
  expectNoTemporaries(root_);
}

TEST_F(Faults, ReactionsOutputUnderARegularFile) {
  const fs::path blocker = root_ / "not_a_dir";
  { std::ofstream(blocker) << "x"; }
  const std::string out = (blocker / "out").string();
  const auto r = runSinew(kExe, reactionsArgs(out), (root_ / "run").string());
  expectFailedCleanly(r, out);
  expectNoTemporaries(root_);
}

// Determinism: identical inputs -> byte-identical result files (timings are
// only printed, never written; see docs/reliability.md).
TEST_F(Faults, IdOutputsAreByteIdenticalAcrossRuns) {
  const fs::path out = root_ / "out";
  const auto first = runSinew(kExe, idArgs(out.string()), (root_ / "run").string());
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto a = files(out);
  fs::rename(out, root_ / "first");
  const auto second = runSinew(kExe, idArgs(out.string()), (root_ / "run").string());
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const auto b = files(out);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 10u);
  for (const auto& [path, bytes] : a) {
    ASSERT_TRUE(b.count(path)) << path;
    EXPECT_TRUE(b.at(path) == bytes) << path << " differs between two identical runs";
  }
  EXPECT_EQ(a.at((out / "summary.json").string()).find("timing_s"), std::string::npos);
}

// Issue 24 defect 4: `sinew batch` wrote summary.csv, summary.json and
// report.html one after the other, so a write failing in the middle left a new
// summary.csv beside the old summary.json. Now the three land together.
TEST_F(Faults, BatchSummaryAndReportAreAllOrNothing) {
  const std::string dir = kData + "/arm26/batch/";
  { std::ofstream(root_ / "manifest.csv")
        << "trial,model,motion,reserves,start,end,lowpass,criterion,exponent\n"
        << "a," << dir << "../arm26.osim," << dir << "shm40_el010_090_f050.mot," << dir
        << "../arm26_Reserve_Actuators.xml,0,0.3,6,physiological,2\n"
        << "b," << dir << "../arm26.osim," << dir << "shm40_el010_090_f075.mot," << dir
        << "../arm26_Reserve_Actuators.xml,0,0.3,6,physiological,2\n"; }
  const fs::path out = root_ / "out";
  const std::vector<std::string> args = {"batch", "--manifest", (root_ / "manifest.csv").string(), "--out",
                                         out.string(), "--in-process", "--quiet"};
  const auto ok = runSinew(kExe, args, (root_ / "run").string());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto before = files(out);
  const auto size = [&](const char* n) { return before.at((out / n).string()).size(); };
  // A limit the two summary files fit under but the report does not: the second
  // run (trials resumed, nothing else to write) fails on report.html.
  ASSERT_LT(std::max(size("summary.csv"), size("summary.json")) + 2048, size("report.html"));
  RunLimits lim;
  lim.file_size_bytes = static_cast<long>(std::max(size("summary.csv"), size("summary.json")) + 1024);
  const auto r = runSinew(kExe, args, (root_ / "run").string(), lim);
  expectFailedCleanly(r, out.string());
  EXPECT_EQ(files(out), before) << "summary files changed although the report could not be written";
  expectNoTemporaries(root_);
}

// Issue 24 defect 4: a `sinew simulate` whose write failed left an empty or
// incomplete output folder. Now the previous four files stay, or no folder.
TEST_F(Faults, SimulateFailedWriteKeepsPreviousResultsOrNoFolder) {
  const std::vector<std::string> scene = {"simulate", kData + "/scenes/pendulum_cylinder.json", "--end", "0.2"};
  auto args = [&](const fs::path& out) {
    auto a = scene;
    a.insert(a.end(), {"--out", out.string()});
    return a;
  };
  const fs::path out = root_ / "out";
  const auto ok = runSinew(kExe, args(out), (root_ / "run").string());
  ASSERT_EQ(ok.exit_code, 0) << ok.err;
  const auto before = files(out);
  ASSERT_EQ(before.size(), 4u);
  std::size_t smallest = SIZE_MAX, largest = 0;
  for (const auto& [p, bytes] : before) smallest = std::min(smallest, bytes.size()), largest = std::max(largest, bytes.size());
  ASSERT_LT(smallest + 2048, largest);
  RunLimits lim;
  lim.file_size_bytes = static_cast<long>(smallest + 1024);  // some files fit, the largest does not
  const auto r = runSinew(kExe, args(out), (root_ / "run").string(), lim);
  expectFailedCleanly(r, out.string());
  EXPECT_EQ(files(out), before) << "previous results changed";
  const fs::path fresh = root_ / "fresh";
  const auto f = runSinew(kExe, args(fresh), (root_ / "run").string(), lim);
  expectFailedCleanly(f, fresh.string());
  EXPECT_FALSE(fs::exists(fresh)) << "a failed first run left " << fresh;
  expectNoTemporaries(root_);
}

// Issue 24 defect 3 for `sinew id` and `sinew simulate`: one writer per output
// folder. A lock held by a running process (this test) refuses a second writer
// before it does any work and leaves the folder as it was.
TEST_F(Faults, IdAndSimulateRefuseAFolderLockedByARunningProcess) {
  const fs::path out = root_ / "locked";
  fs::create_directories(out);
  { std::ofstream(out / ".sinew-lock") << "pid " << ::getpid() << "\nsince 2026-12-24 00:00:00 UTC\n"; }
  for (const auto& args :
       {idArgs(out.string()),
        std::vector<std::string>{"simulate", kData + "/scenes/pendulum_cylinder.json", "--end", "0.1", "--out",
                                 out.string()}}) {
    const auto r = runSinew(kExe, args, (root_ / "run").string());
    expectFailedCleanly(r, out.string());
    EXPECT_NE(r.err.find("in use by another sinew (pid " + std::to_string(::getpid())), std::string::npos) << r.err;
    EXPECT_EQ(files(out).size(), 1u) << args[0] << " wrote into a locked folder";
  }
}

}  // namespace
