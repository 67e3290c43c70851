// Google Benchmark targets of the NGV solver on the Scholz2015 Sec. 6.3 scene:
// warm-started solves (one Newton iteration per 0.02 s step, as in Table 1) and
// cold solves (fresh WarmStart: initialisation from hints + full Newton), for
// N = 1, 10, 100, 1000 cylinders. Counters:
//   sec_per_obstacle_iter  wall time per obstacle per Newton iteration [s]
//   newton_iters           Newton iterations per solve
//   obstacles              N
#include <sinew/bench/bench_wrapping_ngv.hpp>
#include <sinew/bench/bench_wrapping_scenes.hpp>

#include <sinew/wrapping/path.hpp>

#include <benchmark/benchmark.h>

#include <vector>

namespace {

namespace sb = sinew::bench;
namespace w = sinew::wrapping;

constexpr double kDt = 0.02;   // Scholz2015 Sec. 6.3 step
constexpr int kFrames = 100;   // precomputed scene frames, visited back and forth

// Scene frames t = k dt, k = 0..kFrames-1, as ready PathProblems (so the timed
// loop only solves).
std::vector<w::PathProblem> makeFrames(int n) {
  std::vector<w::PathProblem> frames(kFrames);
  sb::ProblemBuilder builder;
  sb::SceneState s;
  for (int k = 0; k < kFrames; ++k) {
    sb::speedScene(n, k * kDt, s);
    builder.update(s, frames[static_cast<std::size_t>(k)]);
  }
  return frames;
}

// Ping-pong frame index 0, 1, ..., K-1, K-2, ..., 0, 1, ... (no jumps).
struct PingPong {
  int k = 0, dir = 1;
  int next() {
    if (k + dir < 0 || k + dir >= kFrames) dir = -dir;
    k += dir;
    return k;
  }
};

void setCounters(benchmark::State& state, int n, long iterations) {
  state.counters["obstacles"] = n;
  state.counters["newton_iters"] = benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
  state.counters["sec_per_obstacle_iter"] = benchmark::Counter(
      static_cast<double>(iterations) * n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_NgvWarm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<w::PathProblem> frames = makeFrames(n);
  w::WarmStart warm;
  if (w::solvePath(frames[0], warm).status == w::SolveStatus::Failed) {
    state.SkipWithError("initial solve failed");
    return;
  }
  w::SolverOptions opt;
  opt.max_warm_iterations = 1;
  PingPong frame;
  for (int i = 0; i < 2 * kFrames; ++i) w::solvePath(frames[static_cast<std::size_t>(frame.next())], warm, opt);  // warm up
  long iterations = 0;
  for (auto _ : state) {
    const w::PathSolution sol = w::solvePath(frames[static_cast<std::size_t>(frame.next())], warm, opt);
    iterations += sol.iterations;
    benchmark::DoNotOptimize(sol.length);
  }
  setCounters(state, n, iterations);
}

void BM_NgvCold(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<w::PathProblem> frames = makeFrames(n);
  PingPong frame;
  long iterations = 0;
  for (auto _ : state) {
    w::WarmStart fresh;
    const w::PathSolution sol = w::solvePath(frames[static_cast<std::size_t>(frame.next())], fresh);
    iterations += sol.iterations;
    benchmark::DoNotOptimize(sol.length);
  }
  setCounters(state, n, iterations);
}

BENCHMARK(BM_NgvWarm)->Arg(1)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_NgvCold)->Arg(1)->Arg(10)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
