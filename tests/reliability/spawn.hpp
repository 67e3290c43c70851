// Runs the `sinew` executable in a child process with optional resource limits
// (fault-injection tests of tests/reliability).
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace sinew::reliability {

struct RunResult {
  int exit_code = -1;   ///< -1: killed by a signal
  int signal = 0;
  std::string out, err;
};

struct RunLimits {
  long file_size_bytes = -1;  ///< RLIMIT_FSIZE (SIGXFSZ ignored, so writes fail with EFBIG)
  std::string cwd;            ///< working directory of the child (empty: the caller's)
  unsigned timeout_s = 0;     ///< alarm(): SIGALRM kills a child that blocks (e.g. on a FIFO); 0 = none
};

inline std::string slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

/// Runs `exe args...` with stdout/stderr captured into files next to `scratch`.
inline RunResult runSinew(const std::string& exe, const std::vector<std::string>& args, const std::string& scratch,
                          const RunLimits& limits = {}) {
  const std::string out_file = scratch + ".stdout", err_file = scratch + ".stderr";
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int o = ::open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(o, 1);
    ::dup2(e, 2);
    if (limits.file_size_bytes >= 0) {
      ::signal(SIGXFSZ, SIG_IGN);  // stays ignored across exec: write() returns EFBIG instead
      rlimit rl{rlim_t(limits.file_size_bytes), rlim_t(limits.file_size_bytes)};
      ::setrlimit(RLIMIT_FSIZE, &rl);
    }
    if (!limits.cwd.empty() && ::chdir(limits.cwd.c_str()) != 0) ::_exit(126);
    if (limits.timeout_s > 0) ::alarm(limits.timeout_s);  // pending alarms survive exec
    std::vector<char*> argv{const_cast<char*>(exe.c_str())};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(exe.c_str(), argv.data());
    ::_exit(127);
  }
  RunResult r;
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = slurp(out_file);
  r.err = slurp(err_file);
  return r;
}

}  // namespace sinew::reliability
