// Persistent worker processes for `sinew batch` (see batch_workers.hpp).
#include "batch_workers.hpp"

#include <sinew/batch/records.hpp>


#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>

namespace sinew::batch::detail {

namespace {

constexpr int kPollMs = 200;  // how often a waiting parent re-checks the stop flag

// Message header worker -> parent; followed by `error_len` bytes of error text.
struct ResultHeader {
  std::uint64_t index;
  std::int32_t ok;
  std::uint32_t error_len;
  double wall_s, cpu_s;
};

bool writeAll(int fd, const void* p, size_t n) {
  const char* c = static_cast<const char*>(p);
  while (n > 0) {
    const ssize_t k = ::write(fd, c, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    c += k;
    n -= static_cast<size_t>(k);
  }
  return true;
}

// Reads exactly n bytes; false on EOF or error.
bool readAll(int fd, void* p, size_t n) {
  char* c = static_cast<char*>(p);
  while (n > 0) {
    const ssize_t k = ::read(fd, c, n);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    c += k;
    n -= static_cast<size_t>(k);
  }
  return true;
}

double cpuSeconds() {
  timespec ts{};
  ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The worker's life: trial indices in, reports out, until the task pipe closes.
[[noreturn]] void workerMain(int task_fd, int result_fd, const WorkerPool::RunFn& run) {
  // The parent decides about interruption (it SIGKILLs busy workers); a
  // terminal's Ctrl-C reaches the whole process group, so ignore it here.
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the parent
  std::uint64_t index = 0;
  while (readAll(task_fd, &index, sizeof index)) {
    const auto w0 = std::chrono::steady_clock::now();
    const double c0 = cpuSeconds();
    std::string error;
    bool ok = true;
    try {
      run(static_cast<size_t>(index));
    } catch (const std::exception& e) {
      ok = false;
      error = e.what();
    } catch (...) {
      ok = false;
      error = "unknown exception";
    }
    ResultHeader h{index, ok ? 1 : 0, static_cast<std::uint32_t>(error.size()),
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count(),
                   cpuSeconds() - c0};
    std::fflush(nullptr);
    if (!writeAll(result_fd, &h, sizeof h) || !writeAll(result_fd, error.data(), error.size())) break;
  }
  ::_exit(0);
}

}  // namespace

WorkerPool::WorkerPool(int workers, RunFn run) : run_(std::move(run)), workers_(static_cast<size_t>(workers)) {
  for (auto& w : workers_) spawn(w);
}

WorkerPool::~WorkerPool() {
  for (auto& w : workers_) reap(w, w.busy);
}

void WorkerPool::spawn(Worker& w) {
  int task[2], result[2];
  if (::pipe2(task, O_CLOEXEC) != 0) throw BatchError(std::string("batch: pipe() failed: ") + std::strerror(errno));
  if (::pipe2(result, O_CLOEXEC) != 0) {
    ::close(task[0]), ::close(task[1]);
    throw BatchError(std::string("batch: pipe() failed: ") + std::strerror(errno));
  }
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    for (int fd : {task[0], task[1], result[0], result[1]}) ::close(fd);
    throw BatchError(std::string("batch: fork() failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(task[1]);
    ::close(result[0]);
    for (const auto& other : workers_)  // siblings' pipe ends: keep EOF detection working
      if (other.pid > 0) ::close(other.task_fd), ::close(other.result_fd);
    workerMain(task[0], result[1], run_);
  }
  ::close(task[0]);
  ::close(result[1]);
  w.pid = pid;
  w.task_fd = task[1];
  w.result_fd = result[0];
  w.busy = false;
}

void WorkerPool::reap(Worker& w, bool kill_first) {
  if (w.pid <= 0) return;
  if (kill_first) ::kill(w.pid, SIGKILL);
  if (w.task_fd >= 0) ::close(w.task_fd);  // EOF: an idle worker exits
  if (w.result_fd >= 0) ::close(w.result_fd);
  int status = 0;
  while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
  }
  w = Worker{};
}

int WorkerPool::idleWorkers() const {
  int n = 0;
  for (const auto& w : workers_) n += (w.pid > 0 && !w.busy) ? 1 : 0;
  return n;
}

int WorkerPool::busyWorkers() const {
  int n = 0;
  for (const auto& w : workers_) n += w.busy ? 1 : 0;
  return n;
}

void WorkerPool::submit(size_t index) {
  for (auto& w : workers_) {
    if (w.pid <= 0 || w.busy) continue;
    const std::uint64_t i = index;
    if (!writeAll(w.task_fd, &i, sizeof i)) {  // worker gone: replace it and retry once
      reap(w, true);
      spawn(w);
      if (!writeAll(w.task_fd, &i, sizeof i)) throw BatchError("batch: cannot hand a trial to a worker process");
    }
    w.busy = true;
    w.index = index;
    return;
  }
  throw BatchError("batch: internal error: no idle worker");
}

bool WorkerPool::next(WorkerReport& report, const volatile std::sig_atomic_t* stop) {
  for (;;) {
    if (stop && *stop) return false;
    std::vector<pollfd> fds;
    std::vector<Worker*> who;
    for (auto& w : workers_)
      if (w.busy) fds.push_back({w.result_fd, POLLIN, 0}), who.push_back(&w);
    if (fds.empty()) throw BatchError("batch: internal error: waiting with no busy worker");
    const int n = ::poll(fds.data(), fds.size(), kPollMs);
    if (n <= 0) continue;  // timeout or EINTR (a signal): re-check stop
    for (size_t k = 0; k < fds.size(); ++k) {
      if (!(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& w = *who[k];
      ResultHeader h{};
      report = WorkerReport{};
      report.index = w.index;
      if (readAll(w.result_fd, &h, sizeof h) && h.index == w.index) {
        report.error.resize(h.error_len);
        if (h.error_len == 0 || readAll(w.result_fd, report.error.data(), h.error_len)) {
          report.ok = h.ok != 0;
          report.wall_s = h.wall_s;
          report.cpu_s = h.cpu_s;
          w.busy = false;
          return true;
        }
      }
      // The worker died mid-trial (signal, abort in a library): report and replace it.
      ::close(w.task_fd);
      ::close(w.result_fd);
      w.task_fd = w.result_fd = -1;
      int status = 0;
      while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
      }
      report.ok = false;
      report.error = WIFSIGNALED(status) ? "worker process killed by signal " + std::to_string(WTERMSIG(status)) +
                                               " (" + strsignal(WTERMSIG(status)) + ")"
                                         : "worker process exited with status " + std::to_string(WEXITSTATUS(status));
      w = Worker{};
      spawn(w);
      return true;
    }
  }
}

std::vector<pid_t> WorkerPool::killAll() {
  std::vector<pid_t> busy;
  for (auto& w : workers_) {
    if (w.busy) busy.push_back(w.pid);
    reap(w, true);
  }
  return busy;
}

}  // namespace sinew::batch::detail
