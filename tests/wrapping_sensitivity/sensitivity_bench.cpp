// Cost of one NGV sensitivity call (calcPathSensitivity: L, dL/dtheta, moment arms
// and d r/d theta for 2 coordinates and all parameters) against one path solve and
// against the central-difference gradient it replaces (2 warm re-solves per
// parameter). Scenes: one cylinder (13 parameters), cylinder + sphere (20), and the
// weaving cylinders of `sinew bench wrapping` with N = 2, 5, 10, 20 (6 + 7N parameters).
// Counters: params, contacts.
#include "../wrapping/test_scenes.hpp"

#include <sinew/wrapping/path.hpp>
#include <sinew/wrapping/sensitivity.hpp>
#include <sinew/wrapping/surface.hpp>

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

namespace w = sinew::wrapping;

struct Scene {
  w::PathProblem pb;
  std::vector<w::CoordinateRates> coords;
  std::vector<w::PathParameter> params;
};

w::RigidVelocity field(std::mt19937& rng) {
  std::normal_distribution<double> n(0, 1);
  w::RigidVelocity f;
  f.w = Eigen::Vector3d(n(rng), n(rng), n(rng));
  f.v_ref = Eigen::Vector3d(n(rng), n(rng), n(rng));
  return f;
}

void finish(Scene& s, bool radius) {
  std::mt19937 rng(5);
  for (int j = 0; j < 2; ++j) {
    w::CoordinateRates c;
    c.origin = field(rng);
    c.insertion = field(rng);
    for (std::size_t i = 0; i < s.pb.obstacles.size(); ++i) c.obstacles.push_back(field(rng));
    s.coords.push_back(c);
  }
  for (int k = 0; k < 3; ++k) s.params.push_back(w::PathParameter::origin(Eigen::Vector3d::Unit(k)));
  for (int k = 0; k < 3; ++k) s.params.push_back(w::PathParameter::insertion(Eigen::Vector3d::Unit(k)));
  for (int i = 0; i < int(s.pb.obstacles.size()); ++i) {
    for (int k = 0; k < 3; ++k) s.params.push_back(w::PathParameter::translation(i, Eigen::Vector3d::Unit(k)));
    for (int k = 0; k < 3; ++k) s.params.push_back(w::PathParameter::rotation(i, Eigen::Vector3d::Unit(k)));
    if (radius) s.params.push_back(w::PathParameter::radius(i));
  }
}

w::Obstacle obstacle(std::shared_ptr<const w::Surface> s, const Eigen::Vector3d& c, const Eigen::Vector3d& hint) {
  w::Obstacle o;
  o.surface = std::move(s);
  o.X_GS.translation() = c;
  o.hint_G = hint;
  return o;
}

// range 0: single cylinder; 1: cylinder + sphere; N >= 2: weaving cylinders.
Scene makeScene(int which) {
  Scene s;
  if (which == 0) {
    s.pb.origin_G = Eigen::Vector3d(-2.0, 0.2, -0.3);
    s.pb.insertion_G = Eigen::Vector3d(1.8, 0.1, 0.5);
    s.pb.obstacles.push_back(
        obstacle(std::make_shared<w::CylinderSurface>(0.5), Eigen::Vector3d(0.05, -0.1, 0.1), Eigen::Vector3d(0, 1, 0)));
  } else if (which == 1) {
    s.pb.origin_G = Eigen::Vector3d(-2.2, 0.0, 0.1);
    s.pb.insertion_G = Eigen::Vector3d(2.3, 0.1, 0.4);
    s.pb.obstacles.push_back(obstacle(std::make_shared<w::CylinderSurface>(0.4), Eigen::Vector3d(-0.8, -0.15, 0),
                                      Eigen::Vector3d(-0.8, 1, 0)));
    s.pb.obstacles.push_back(obstacle(std::make_shared<w::SphereSurface>(0.35), Eigen::Vector3d(0.8, 0.15, 0.2),
                                      Eigen::Vector3d(0.8, -1, 0)));
  } else {
    s.pb = sinew::wrapping::testing::weavingCylinders(which);
  }
  finish(s, true);
  return s;
}

void counters(benchmark::State& state, const Scene& s, const w::WarmStart& warm) {
  int m = 0;
  for (bool c : warm.in_contact) m += c ? 1 : 0;
  state.counters["params"] = double(s.params.size());
  state.counters["contacts"] = m;
}

// One warm solve, alternating between two configurations 1 mm apart (1-2 Newton
// iterations each, as in a simulation step).
void BM_SolveWarm(benchmark::State& state) {
  const Scene s = makeScene(int(state.range(0)));
  w::PathProblem other = s.pb;
  other.insertion_G += Eigen::Vector3d(0, 1e-3, 1e-3);
  w::WarmStart warm;
  w::solvePath(s.pb, warm);
  bool flip = false;
  for (auto _ : state) {
    flip = !flip;
    benchmark::DoNotOptimize(w::solvePath(flip ? other : s.pb, warm).length);
  }
  counters(state, s, warm);
}

void BM_SolveCold(benchmark::State& state) {
  const Scene s = makeScene(int(state.range(0)));
  w::WarmStart warm;
  for (auto _ : state) {
    warm.valid = false;
    benchmark::DoNotOptimize(w::solvePath(s.pb, warm).length);
  }
  counters(state, s, warm);
}

void BM_Sensitivity(benchmark::State& state) {
  const Scene s = makeScene(int(state.range(0)));
  w::WarmStart warm;
  w::SolverOptions opt;
  opt.tolerance = 1e-12;
  w::solvePath(s.pb, warm, opt);
  for (auto _ : state) {
    const w::PathSensitivity r = w::calcPathSensitivity(s.pb, warm, s.coords, s.params);
    benchmark::DoNotOptimize(r.dmoment_arm.data());
  }
  counters(state, s, warm);
}

// What the sensitivity call replaces: central differences of re-solved paths
// (2 warm solves per parameter; moment arms from each solve's Eq. 81).
void BM_FiniteDifferenceGradient(benchmark::State& state) {
  const Scene s = makeScene(int(state.range(0)));
  w::WarmStart warm;
  w::SolverOptions opt;
  opt.tolerance = 1e-12;
  w::solvePath(s.pb, warm, opt);
  const double h = 1e-6;
  for (auto _ : state) {
    double acc = 0;
    for (const w::PathParameter& p : s.params) {
      for (double d : {h, -h}) {
        w::PathProblem q = s.pb;
        if (p.kind == w::ParameterKind::OriginPosition) q.origin_G += d * p.direction_G;
        if (p.kind == w::ParameterKind::InsertionPosition) q.insertion_G += d * p.direction_G;
        if (p.kind == w::ParameterKind::ObstacleTranslation)
          q.obstacles[std::size_t(p.obstacle)].X_GS.translation() += d * p.direction_G;
        w::WarmStart wk = warm;
        acc += w::solvePath(q, wk, opt).length_dot;
      }
    }
    benchmark::DoNotOptimize(acc);
  }
  counters(state, s, warm);
}

#define SCENES Arg(0)->Arg(1)->Arg(2)->Arg(5)->Arg(10)->Arg(20)
BENCHMARK(BM_SolveWarm)->SCENES->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SolveCold)->SCENES->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Sensitivity)->SCENES->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FiniteDifferenceGradient)->SCENES->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
