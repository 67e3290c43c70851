// The output-folder lock (output_lock.hpp).
#include <sinew/models/output_lock.hpp>

#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sinew/models/errors.hpp"

namespace sinew::models {

namespace {

constexpr const char* kLockName = ".sinew-lock";

// pid and start time of the lock at `path`; pid 0 when unreadable.
struct LockOwner {
  long pid = 0;
  std::string since;
};

LockOwner readOwner(const std::string& path) {
  std::ifstream in(path);
  LockOwner o;
  std::string key;
  while (in >> key) {
    if (key == "pid") in >> o.pid;
    else if (key == "since") std::getline(in >> std::ws, o.since);
  }
  return o;
}

// Creates the lock file exclusively; false if it exists already.
bool tryCreate(const std::string& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    throw WriteError(path + ": cannot create the output lock (" + std::strerror(errno) + ")");
  }
  const std::time_t now = std::time(nullptr);
  char when[64] = "";
  std::tm utc{};
  ::gmtime_r(&now, &utc);
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", &utc);
  const std::string text = "pid " + std::to_string(static_cast<long>(::getpid())) + "\nsince " + when + "\n";
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  ::close(fd);
  if (!ok) {
    ::unlink(path.c_str());
    throw WriteError(path + ": cannot write the output lock (disk full?)");
  }
  return true;
}

}  // namespace

bool processRunning(long pid) { return pid > 0 && (::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM); }

OutputDirLock::OutputDirLock(const std::string& dir) : path_((std::filesystem::path(dir) / kLockName).string()) {
  std::error_code ec;
  created_dir_ = !std::filesystem::exists(std::filesystem::symlink_status(dir, ec));
  std::filesystem::create_directories(dir, ec);
  if (ec) throw WriteError(dir + ": cannot create the output directory (" + ec.message() + ")");
  dir_ = dir;
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (tryCreate(path_)) return;
    const LockOwner owner = readOwner(path_);
    if (owner.pid == 0 && attempt == 0) {  // being written this instant: look again
      ::usleep(100000);
      continue;
    }
    if (processRunning(owner.pid))
      throw WriteError(dir + ": in use by another sinew (pid " + std::to_string(owner.pid) + ", since " +
                       owner.since + "); wait for it to finish or choose another --out (lock file " + path_ + ")");
    // Stale: move it aside first, so that of two processes taking it over only
    // one wins the exclusive create.
    const std::string aside = path_ + ".stale-" + std::to_string(static_cast<long>(::getpid()));
    if (std::rename(path_.c_str(), aside.c_str()) == 0) std::remove(aside.c_str());
    notice_ = path_ + ": stale lock of pid " + std::to_string(owner.pid) +
              " (no longer running) taken over";
  }
  throw WriteError(path_ + ": cannot take the output lock (another process keeps taking it)");
}

OutputDirLock::~OutputDirLock() {
  if (readOwner(path_).pid == static_cast<long>(::getpid())) std::remove(path_.c_str());
  // A run that failed before writing anything leaves no empty folder behind
  // (remove() refuses a folder that holds anything).
  std::error_code ec;
  if (created_dir_) std::filesystem::remove(dir_, ec);
}

}  // namespace sinew::models
