// Persistent worker processes of `sinew batch`: results come back per index,
// a worker that crashes is reported and replaced, a stop request kills busy
// workers, and one process runs many trials (forked once).
#include <gtest/gtest.h>

#include "batch_workers.hpp"

#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <map>
#include <set>
#include <stdexcept>
#include <thread>

using sinew::batch::detail::WorkerPool;
using sinew::batch::detail::WorkerReport;

namespace {

// Runs indices 0..n-1 through the pool, returns the reports by index.
std::map<size_t, WorkerReport> runAll(WorkerPool& pool, size_t n) {
  std::map<size_t, WorkerReport> got;
  size_t next = 0;
  while (got.size() < n) {
    while (next < n && pool.idleWorkers() > 0) pool.submit(next++);
    WorkerReport r;
    EXPECT_TRUE(pool.next(r, nullptr));
    EXPECT_FALSE(got.count(r.index)) << "index reported twice: " << r.index;
    got[r.index] = r;
  }
  return got;
}

}  // namespace

TEST(BatchWorkers, ErrorsAndCrashesAreReportedPerIndexAndWorkersAreReused) {
  const pid_t parent = ::getpid();
  WorkerPool pool(2, [parent](size_t i) {
    if (::getpid() == parent) throw std::logic_error("ran in the parent");
    if (i == 3) throw std::runtime_error("trial 3: bad input");
    if (i == 5) std::abort();  // e.g. MUMPS aborting inside Ipopt
  });
  const auto got = runAll(pool, 10);
  ASSERT_EQ(got.size(), 10u);
  for (const auto& [i, r] : got) {
    EXPECT_EQ(r.index, i);
    if (i == 3) {
      EXPECT_FALSE(r.ok);
      EXPECT_EQ(r.error, "trial 3: bad input");
    } else if (i == 5) {
      EXPECT_FALSE(r.ok);
      EXPECT_NE(r.error.find("killed by signal " + std::to_string(SIGABRT)), std::string::npos) << r.error;
    } else {
      EXPECT_TRUE(r.ok) << i << ": " << r.error;
      EXPECT_GE(r.wall_s, 0);
    }
  }
  // The crashed worker was replaced: both workers are idle and usable again.
  EXPECT_EQ(pool.idleWorkers(), 2);
  EXPECT_EQ(runAll(pool, 2).size(), 2u);
}

TEST(BatchWorkers, StopRequestReturnsAndKillsBusyWorkers) {
  WorkerPool pool(2, [](size_t) { std::this_thread::sleep_for(std::chrono::seconds(30)); });
  pool.submit(0);
  pool.submit(1);
  volatile std::sig_atomic_t stop = 0;
  std::thread t([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    stop = SIGINT;
  });
  const auto t0 = std::chrono::steady_clock::now();
  WorkerReport r;
  EXPECT_FALSE(pool.next(r, &stop));
  t.join();
  const auto busy = pool.killAll();
  EXPECT_EQ(busy.size(), 2u);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  for (pid_t p : busy) EXPECT_NE(::kill(p, 0), 0) << "worker " << p << " still alive";
}
