// The C++ side of the Python moment-arm benchmark (python/bench/moment_arms_bench.py):
// moment arms of arm26 for 1,000 frames, exactly the work sinew.Model.moment_arms(q)
// does for a (1000, 2) q — the workspace reset (warm starts from the default pose),
// one Engine::setFrame per frame, R copied row-major into a (frames, coordinates,
// muscles) buffer — without Python. Frames: a smooth sweep inside the coordinate
// ranges, the formula of the Python script.
#include <benchmark/benchmark.h>

#include <sinew/engine/engine.hpp>
#include <sinew/models/model.hpp>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

namespace {

constexpr int kFrames = 1000;

struct Arm26 {
  sinew::models::Model model = sinew::models::readOsim(std::string(SINEW_DATA_DIR) + "/arm26/arm26.osim");
  std::unique_ptr<sinew::engine::Engine> engine = std::make_unique<sinew::engine::Engine>(model);
  std::vector<Eigen::VectorXd> q;  // kFrames sweep frames
  Eigen::VectorXd q0;              // default pose

  Arm26() {
    const auto& cs = engine->assembly().coordinates();
    const int nc = engine->numCoordinates();
    q0.resize(nc);
    for (int j = 0; j < nc; ++j) q0[j] = cs[size_t(j)].default_value;
    for (int k = 0; k < kFrames; ++k) {
      const double s = static_cast<double>(k) / (kFrames - 1);
      Eigen::VectorXd qk(nc);
      for (int j = 0; j < nc; ++j) {
        const double lo = cs[size_t(j)].range_min, hi = cs[size_t(j)].range_max;
        qk[j] = lo + (hi - lo) * (0.5 + 0.4 * std::sin(2 * M_PI * s + j));
      }
      q.push_back(qk);
    }
  }
};

void BM_MomentArms1000Frames(benchmark::State& state) {
  static Arm26 arm;
  sinew::engine::Engine& e = *arm.engine;
  const int nc = e.numCoordinates(), nm = e.numMuscles();
  std::vector<double> out(size_t(kFrames) * size_t(nc * nm));
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(nc);
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  for (auto _ : state) {
    e.resetWarmStarts();
    e.setFrame(0.0, arm.q0, u);
    for (int k = 0; k < kFrames; ++k) {
      e.setFrame(0.0, arm.q[size_t(k)], u);
      Eigen::Map<RowMajor>(out.data() + size_t(k) * size_t(nc * nm), nc, nm) = e.momentArms();
    }
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["us_per_frame"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * kFrames * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_MomentArms1000Frames)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
