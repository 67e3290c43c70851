// One writer per output folder (issue 24): a lock file `<dir>/.sinew-lock`
// holding the owner's pid and start time, created with O_EXCL. A second writer
// gets a clear error; a lock whose pid is no longer running (the owner was
// killed) is stale and taken over with a notice.
#pragma once

#include <optional>
#include <string>

namespace sinew::models {

/// Whether process `pid` is running (kill(pid, 0); EPERM counts as running):
/// the staleness rule of locks and of staging folders (result_set.hpp).
bool processRunning(long pid);

class OutputDirLock {
 public:
  /// Creates `dir` if needed and takes its lock. Throws WriteError
  /// "<dir>: in use by another sinew (pid N, since ...); wait for it to finish
  /// or choose another --out (lock file <dir>/.sinew-lock)" when a running
  /// process holds it.
  explicit OutputDirLock(const std::string& dir);
  ~OutputDirLock();  ///< removes the lock file (if it is still ours), and the folder if it made it and it is empty
  OutputDirLock(const OutputDirLock&) = delete;
  OutputDirLock& operator=(const OutputDirLock&) = delete;

  /// Set when a stale lock (owner no longer running) was taken over.
  const std::optional<std::string>& notice() const { return notice_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_, dir_;
  std::optional<std::string> notice_;
  bool created_dir_ = false;  ///< the folder did not exist: removed again if left empty
};

}  // namespace sinew::models
