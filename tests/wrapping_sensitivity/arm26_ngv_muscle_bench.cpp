// Cost per configuration of the arm26 NGV moment-arm rows (all six muscles, both
// coordinates): MuscleSensitivityEvaluator::evaluate without parameters (path
// solves + moment arms only) and with all parameters (+ exact d r/d theta).
// Configurations walk a 0.02 rad elbow / 0.01 rad shoulder ping-pong (warm starts).
#include <sinew/engine/ngv_muscle.hpp>
#include <sinew/models/model.hpp>

#include <benchmark/benchmark.h>

namespace {

using namespace sinew;

struct Arm26 {
  std::vector<wrapping::MuscleSensitivityEvaluator> ev;
  std::vector<std::vector<wrapping::MuscleParameter>> params;
  int total_params = 0;
  Arm26() {
    const models::Model model = models::readOsim(std::string(SINEW_DATA_DIR) + "/arm26/arm26.osim");
    for (const auto& m : model.muscles) {
      ev.emplace_back(engine::describeNgvMuscle(model, m.name));
      params.push_back(wrapping::allMuscleParameters(ev.back().description()));
      total_params += int(params.back().size());
    }
  }
};

void run(benchmark::State& state, bool with_params) {
  Arm26 a;
  Eigen::VectorXd q(2);
  int k = 0, dir = 1;
  const std::vector<wrapping::MuscleParameter> none;
  for (auto _ : state) {
    if (k + dir < 0 || k + dir > 60) dir = -dir;
    k += dir;
    q << 0.2 + 0.01 * k, 0.1 + 0.02 * k;
    for (std::size_t i = 0; i < a.ev.size(); ++i) {
      const wrapping::MuscleSensitivity s = a.ev[i].evaluate(q, with_params ? a.params[i] : none);
      benchmark::DoNotOptimize(s.moment_arm.data());
    }
  }
  state.counters["params"] = with_params ? a.total_params : 0;
  state.counters["muscles"] = double(a.ev.size());
}

void BM_Arm26MomentArms(benchmark::State& state) { run(state, false); }
void BM_Arm26MomentArmsAndGradient(benchmark::State& state) { run(state, true); }
BENCHMARK(BM_Arm26MomentArms)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Arm26MomentArmsAndGradient)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
