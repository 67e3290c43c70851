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

}  // namespace
