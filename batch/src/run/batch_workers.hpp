// Persistent worker processes for `sinew batch` (batch_workers.cpp).
//
// Why processes: Ipopt's MUMPS (Debian libmumps-seq) is not thread-safe, so
// concurrent static optimizations must not share an address space. Each worker
// is fork()ed once, after the parent has read the model descriptions (shared
// copy-on-write), and then runs trial after trial: the parent writes a trial
// index into the worker's task pipe, the worker runs it (writing OUT/<trial>/
// atomically itself) and answers over its result pipe with status, error text,
// wall and CPU time. A worker that dies (signal, abort) is reported as a failed
// trial and replaced by a fresh fork.
#pragma once

#include <sys/types.h>

#include <csignal>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace sinew::batch::detail {

struct WorkerReport {
  size_t index = 0;
  bool ok = false;
  std::string error;      ///< what() of the failure, or why the worker died
  double wall_s = 0;      ///< [s] in the worker
  double cpu_s = 0;       ///< [s] CPU time of the worker process for this trial
};

class WorkerPool {
 public:
  /// Runs a trial in a worker; throws on failure (the message is reported).
  using RunFn = std::function<void(size_t index)>;
  /// Forks `workers` processes (the caller must be single-threaded here).
  WorkerPool(int workers, RunFn run);
  ~WorkerPool();  ///< closes the task pipes and reaps the workers (SIGKILL if busy)
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int idleWorkers() const;
  int busyWorkers() const;
  /// Hands trial `index` to an idle worker (precondition: idleWorkers() > 0).
  void submit(size_t index);
  /// Waits for the next finished trial. Returns false without a report when
  /// *stop becomes non-zero (checked at least every 200 ms).
  bool next(WorkerReport& report, const volatile std::sig_atomic_t* stop);
  /// SIGKILLs and reaps every worker; returns the pids of those that were busy
  /// (their temporary trial directories are the caller's to remove).
  std::vector<pid_t> killAll();

 private:
  struct Worker {
    pid_t pid = -1;
    int task_fd = -1, result_fd = -1;
    bool busy = false;
    size_t index = 0;
  };
  void spawn(Worker& w);
  void reap(Worker& w, bool kill_first);
  RunFn run_;
  std::vector<Worker> workers_;
};

}  // namespace sinew::batch::detail
