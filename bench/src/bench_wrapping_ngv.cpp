// Timed NGV runs over bench scenes (see bench_wrapping_ngv.hpp).
#include <sinew/error.hpp>
#include <sinew/bench/bench_wrapping_ngv.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include <time.h>

namespace sinew::bench {

namespace w = sinew::wrapping;

void ProblemBuilder::update(const SceneState& s, w::PathProblem& problem) {
  const std::size_t n = s.obstacles.size();
  bool rebuild = surfaces_.size() != n;
  for (std::size_t i = 0; !rebuild && i < n; ++i)
    rebuild = shapes_[i] != s.obstacles[i].shape || radii_[i] != s.obstacles[i].radius;
  if (rebuild) {
    surfaces_.clear();
    shapes_.clear();
    radii_.clear();
    for (const ObstacleState& o : s.obstacles) {
      if (o.shape == Shape::Sphere)
        surfaces_.push_back(std::make_shared<w::SphereSurface>(o.radius));
      else
        surfaces_.push_back(std::make_shared<w::CylinderSurface>(o.radius));
      shapes_.push_back(o.shape);
      radii_.push_back(o.radius);
    }
  }
  // A problem seen for the first time (or built for another scene) gets the surfaces.
  if (rebuild || problem.obstacles.size() != n) {
    problem.obstacles.assign(n, w::Obstacle{});
    for (std::size_t i = 0; i < n; ++i) {
      problem.obstacles[i].surface = surfaces_[i];
      problem.obstacles[i].name = (shapes_[i] == Shape::Sphere ? "sphere" : "cylinder") + std::to_string(i);
    }
  }
  problem.origin_G = s.origin_G;
  problem.insertion_G = s.insertion_G;
  problem.v_origin_G = s.v_origin_G;
  problem.v_insertion_G = s.v_insertion_G;
  for (std::size_t i = 0; i < n; ++i) {
    w::Obstacle& o = problem.obstacles[i];
    o.X_GS = s.obstacles[i].X_GS;
    o.v_GS = s.obstacles[i].v_GS;
    o.w_GS = s.obstacles[i].w_GS;
    o.hint_G = s.obstacles[i].hint_G;
  }
}

double independentPathError(const w::PathProblem& problem, const w::PathSolution& sol) {
  // Scholz2015 Eqs. (14)-(16): eps_i = [e_in.N_P, e_in.B_P, e_out.N_Q, e_out.B_Q]
  // with B = t x N; here recomputed from the returned contact points and tangents.
  if (sol.obstacles.size() != problem.obstacles.size()) return INFINITY;
  double sum = 0;
  Eigen::Vector3d prev = problem.origin_G;
  std::size_t last = 0;
  for (std::size_t i = 0; i < problem.obstacles.size(); ++i)
    if (sol.obstacles[i].in_contact) last = i;
  for (std::size_t i = 0; i < problem.obstacles.size(); ++i) {
    const w::ObstacleSolution& oi = sol.obstacles[i];
    if (!oi.in_contact) continue;
    const w::Obstacle& ob = problem.obstacles[i];
    // Next straight-line end: the next contact's P, or the insertion.
    Eigen::Vector3d next = problem.insertion_G;
    if (i != last)
      for (std::size_t j = i + 1; j < problem.obstacles.size(); ++j)
        if (sol.obstacles[j].in_contact) {
          next = sol.obstacles[j].P_G;
          break;
        }
    const Eigen::Vector3d e_in = (oi.P_G - prev).normalized();
    const Eigen::Vector3d e_out = (next - oi.Q_G).normalized();
    const Eigen::Isometry3d X_SG = ob.X_GS.inverse();
    const Eigen::Vector3d N_P = ob.X_GS.linear() * ob.surface->normal(X_SG * oi.P_G);
    const Eigen::Vector3d N_Q = ob.X_GS.linear() * ob.surface->normal(X_SG * oi.Q_G);
    const Eigen::Vector3d B_P = oi.t_P_G.cross(N_P), B_Q = oi.t_Q_G.cross(N_Q);
    const double c[4] = {e_in.dot(N_P), e_in.dot(B_P), e_out.dot(N_Q), e_out.dot(B_Q)};
    for (double x : c) sum += x * x;
    prev = oi.Q_G;
  }
  return std::sqrt(sum);
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

namespace {

using Clock = std::chrono::steady_clock;

// Steps are solved in chunks: the scene frames of a chunk are built first, then
// solved back to back in a timed loop (wall clock per step, thread CPU time per
// chunk), then checked and observed. Scene evaluation never enters a timing.
constexpr int kChunk = 32;

struct PassTimes {
  double wall = 0, cpu = 0;  // [s] over the stepped solves
};

// One pass: cold solve at t = 0 (untimed), then the stepped warm solves.
PassTimes onePass(const SceneFunction& scene, const RunOptions& opt, int steps, RunResult* stats,
                  const StepObserver* observer, std::vector<double>* step_seconds) {
  SceneState s0;
  w::PathProblem problem0;
  ProblemBuilder builder;
  w::WarmStart warm;
  scene(0.0, s0);
  builder.update(s0, problem0);
  w::SolverOptions cold;  // defaults: full convergence from the hints
  const w::PathSolution first = w::solvePath(problem0, warm, cold);
  if (first.status == w::SolveStatus::Failed)
    throw Error("initial solve failed: " + first.message);
  if (stats) {
    stats->initial_length = first.length;
    stats->initial_iterations = first.iterations;
  }
  if (observer && *observer) (*observer)(0, s0, problem0, first);

  w::SolverOptions stepping;
  stepping.tolerance = opt.tolerance;
  stepping.max_warm_iterations = opt.iterations_per_step;
  std::vector<bool> contact(problem0.obstacles.size());
  for (std::size_t i = 0; i < contact.size(); ++i) contact[i] = first.obstacles[i].in_contact;

  std::vector<SceneState> states(kChunk);
  std::vector<w::PathProblem> problems(kChunk);
  std::vector<w::PathSolution> sols(kChunk);
  PassTimes times;
  long iterations = 0;
  for (int k0 = 1; k0 <= steps; k0 += kChunk) {
    const int m = std::min(kChunk, steps - k0 + 1);
    for (int j = 0; j < m; ++j) {
      scene((k0 + j) * opt.dt, states[j]);
      builder.update(states[j], problems[j]);
    }
    const double cpu0 = threadCpuSeconds();
    for (int j = 0; j < m; ++j) {
      const Clock::time_point t0 = Clock::now();
      sols[j] = w::solvePath(problems[j], warm, stepping);
      const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
      times.wall += wall;
      if (step_seconds) step_seconds->push_back(wall);
    }
    times.cpu += threadCpuSeconds() - cpu0;
    if (!stats) continue;
    for (int j = 0; j < m; ++j) {
      const w::PathSolution& sol = sols[j];
      iterations += sol.iterations;
      stats->max_path_error = std::max(stats->max_path_error, sol.path_error);
      stats->mean_path_error += sol.path_error / steps;
      const double e2 = independentPathError(problems[j], sol);
      stats->max_path_error_2 = std::max(stats->max_path_error_2, e2);
      stats->mean_path_error_2 += e2 / steps;
      if (sol.status != w::SolveStatus::Converged) ++stats->not_converged;
      if (sol.status == w::SolveStatus::Failed) ++stats->failed;
      for (std::size_t i = 0; i < contact.size(); ++i)
        if (sol.obstacles[i].in_contact != contact[i]) {
          ++stats->contact_events;
          contact[i] = sol.obstacles[i].in_contact;
        }
      if (observer && *observer) (*observer)(k0 + j, states[j], problems[j], sol);
    }
  }
  if (stats) stats->mean_iterations = steps > 0 ? static_cast<double>(iterations) / steps : 0;
  return times;
}

}  // namespace

RunResult runNgv(const SceneFunction& scene, const RunOptions& options, const StepObserver& observer) {
  if (options.steps < 1 || options.reps < 1 || !(options.dt > 0))
    throw Error("runNgv: need steps >= 1, reps >= 1, dt > 0");
  RunResult r;
  SceneState s0;
  scene(0.0, s0);
  r.steps = options.steps;
  r.obstacles = static_cast<int>(s0.obstacles.size());
  r.sim_time = options.steps * options.dt;
  if (options.warmup_steps > 0)
    onePass(scene, options, std::min(options.warmup_steps, options.steps), nullptr, nullptr, nullptr);
  std::vector<double> step_seconds;
  step_seconds.reserve(static_cast<std::size_t>(options.steps) * static_cast<std::size_t>(options.reps));
  for (int rep = 0; rep < options.reps; ++rep) {
    const PassTimes t = onePass(scene, options, options.steps, rep == 0 ? &r : nullptr,
                                rep == 0 ? &observer : nullptr, &step_seconds);
    r.rep_seconds.push_back(t.wall);
    r.rep_cpu_seconds.push_back(t.cpu);
  }
  r.us_per_solve_wall_step_median = 1e6 * median(std::move(step_seconds));
  r.us_per_solve_wall = 1e6 * median(r.rep_seconds) / options.steps;
  r.us_per_solve = 1e6 * median(r.rep_cpu_seconds) / options.steps;
  r.real_time_factor = median(r.rep_cpu_seconds) / r.sim_time;
  r.real_time_factor_wall = median(r.rep_seconds) / r.sim_time;
  return r;
}

}  // namespace sinew::bench
