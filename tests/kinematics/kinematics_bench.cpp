// Cost of building and evaluating the arm26 coordinate trajectories.
#include <string>

#include <benchmark/benchmark.h>

#include "sinew/engine/kinematics.hpp"
#include "sinew/models/storage.hpp"

namespace e = sinew::engine;

static const sinew::models::Storage& motion() {
  static const sinew::models::Storage s =
      sinew::models::readStorage(std::string(SINEW_DATA_DIR) + "/arm26/arm26_InverseKinematics.mot");
  return s;
}

// Pad + resample + filter + spline, 2 coordinates × 121 rows.
static void BM_BuildArm26Trajectories(benchmark::State& state) {
  for (auto _ : state) {
    e::CoordinateTrajectories k(motion(), {"r_shoulder_elev", "r_elbow_flex"}, {true, true}, true);
    benchmark::DoNotOptimize(k.processedTimes().data());
  }
  state.SetLabel("whole 121-frame motion");
}
BENCHMARK(BM_BuildArm26Trajectories)->Unit(benchmark::kMicrosecond);

// q, q̇, q̈ for both coordinates at one frame.
static void BM_EvalArm26Frame(benchmark::State& state) {
  const e::CoordinateTrajectories k(motion(), {"r_shoulder_elev", "r_elbow_flex"}, {true, true},
                                    true);
  const std::vector<double> frames = k.sampleTimes();
  Eigen::VectorXd q, qd, qdd;
  size_t i = 0;
  for (auto _ : state) {
    k.eval(frames[i], q, qd, qdd);
    i = (i + 1) % frames.size();
    benchmark::DoNotOptimize(qdd.data());
  }
  state.SetLabel("per frame");
}
BENCHMARK(BM_EvalArm26Frame);

BENCHMARK_MAIN();
