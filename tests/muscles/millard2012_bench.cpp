// Cost of the per-frame Millard 2012 evaluations static optimization needs
// (compare thelen2003_bench: BM_RigidTendonForces).
#include <benchmark/benchmark.h>

#include "sinew/muscles/millard2012.hpp"

namespace m = sinew::muscles;

// Rajagopal's addbrev_r with its file's active force-length curve.
static m::Millard2012Muscle addbrev() {
  m::MillardParams p;
  p.max_isometric_force = 625.82;
  p.optimal_fiber_length = 0.1047;
  p.tendon_slack_length = 0.0360;
  p.pennation_angle_at_optimal = 0.11478;
  p.curves.active_force_length = {0.25, 0.77, 1.9, 0.75, 0.0};
  return m::Millard2012Muscle(p, "addbrev_r");
}

// Rigid-tendon kinematics + active/passive forces + derivatives, one muscle
// (three Bezier u-solves: f_L, f_V, f_PE).
static void BM_MillardRigidTendonForces(benchmark::State& state) {
  const m::Millard2012Muscle mu = addbrev();
  double l = 0.10, acc = 0;
  for (auto _ : state) {
    const m::RigidTendonForces f = mu.calcRigidTendonForces(l, 0.1);
    acc += f.active_per_activation + f.passive + f.d_active_d_length;
    l = (l > 0.2) ? 0.10 : l + 1e-4;
    benchmark::DoNotOptimize(acc);
  }
  state.SetLabel("per muscle per frame");
}
BENCHMARK(BM_MillardRigidTendonForces);

// One curve value + slope (one u-solve).
static void BM_MillardForceVelocity(benchmark::State& state) {
  const m::QuinticBezierCurve fv = m::buildForceVelocityCurve({});
  double v = -0.99, acc = 0, y = 0, d = 0;
  for (auto _ : state) {
    fv.valueAndDerivative(v, y, d);
    acc += y + d;
    v = (v > 0.99) ? -0.99 : v + 1e-3;
    benchmark::DoNotOptimize(acc);
  }
}
BENCHMARK(BM_MillardForceVelocity);

BENCHMARK_MAIN();
