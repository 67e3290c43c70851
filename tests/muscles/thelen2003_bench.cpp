// Cost of the per-frame muscle evaluations static optimization needs.
#include <benchmark/benchmark.h>

#include "sinew/muscles/thelen2003.hpp"

namespace m = sinew::muscles;

static m::ThelenParams triLong() {
  m::ThelenParams p;
  p.max_isometric_force = 798.52;
  p.optimal_fiber_length = 0.134;
  p.tendon_slack_length = 0.143;
  p.pennation_angle_at_optimal = 0.20943951;
  return p;
}

// Rigid-tendon kinematics + active/passive forces + derivatives, one muscle.
static void BM_RigidTendonForces(benchmark::State& state) {
  const m::ThelenParams p = triLong();
  double l = 0.25, acc = 0;
  for (auto _ : state) {
    const m::RigidTendonForces f = m::calcRigidTendonForces(p, l, 0.1);
    acc += f.active_per_activation + f.passive + f.d_active_d_length;
    l = (l > 0.35) ? 0.25 : l + 1e-4;
    benchmark::DoNotOptimize(acc);
  }
  state.SetLabel("per muscle per frame");
}
BENCHMARK(BM_RigidTendonForces);

static void BM_ForceVelocity(benchmark::State& state) {
  const m::ThelenParams p = triLong();
  double v = -0.9, acc = 0;
  for (auto _ : state) {
    acc += m::calcForceVelocity(p, 1.0, v);
    v = (v > 1.5) ? -0.9 : v + 1e-3;
    benchmark::DoNotOptimize(acc);
  }
}
BENCHMARK(BM_ForceVelocity);

BENCHMARK_MAIN();
