// Timed NGV runs over bench scenes (see bench_wrapping_ngv.hpp).
#include "bench_wrapping_ngv.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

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

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

namespace {

using Clock = std::chrono::steady_clock;

// One pass: cold solve at t = 0, then the stepped warm solves (timed). Returns the
// seconds spent in solvePath over the stepped part.
double onePass(const SceneFunction& scene, const RunOptions& opt, int steps, RunResult* stats,
               const StepObserver* observer) {
  SceneState s;
  w::PathProblem problem;
  ProblemBuilder builder;
  w::WarmStart warm;
  scene(0.0, s);
  builder.update(s, problem);
  w::SolverOptions cold;  // defaults: full convergence from the hints
  const w::PathSolution first = w::solvePath(problem, warm, cold);
  if (first.status == w::SolveStatus::Failed)
    throw std::runtime_error("initial solve failed: " + first.message);
  if (stats) {
    stats->initial_length = first.length;
    stats->initial_iterations = first.iterations;
  }
  if (observer && *observer) (*observer)(0, s, problem, first);

  w::SolverOptions stepping;
  stepping.tolerance = opt.tolerance;
  stepping.max_warm_iterations = opt.iterations_per_step;
  std::vector<bool> contact(problem.obstacles.size());
  for (std::size_t i = 0; i < contact.size(); ++i) contact[i] = first.obstacles[i].in_contact;

  double seconds = 0;
  long iterations = 0;
  for (int k = 1; k <= steps; ++k) {
    scene(k * opt.dt, s);
    builder.update(s, problem);
    const Clock::time_point t0 = Clock::now();
    const w::PathSolution sol = w::solvePath(problem, warm, stepping);
    seconds += std::chrono::duration<double>(Clock::now() - t0).count();
    if (!stats) continue;
    iterations += sol.iterations;
    stats->max_path_error = std::max(stats->max_path_error, sol.path_error);
    stats->mean_path_error += sol.path_error / steps;
    const double e2 = independentPathError(problem, sol);
    stats->max_path_error_2 = std::max(stats->max_path_error_2, e2);
    stats->mean_path_error_2 += e2 / steps;
    if (sol.status != w::SolveStatus::Converged) ++stats->not_converged;
    if (sol.status == w::SolveStatus::Failed) ++stats->failed;
    for (std::size_t i = 0; i < contact.size(); ++i)
      if (sol.obstacles[i].in_contact != contact[i]) {
        ++stats->contact_events;
        contact[i] = sol.obstacles[i].in_contact;
      }
    if (observer && *observer) (*observer)(k, s, problem, sol);
  }
  if (stats) stats->mean_iterations = steps > 0 ? static_cast<double>(iterations) / steps : 0;
  return seconds;
}

}  // namespace

RunResult runNgv(const SceneFunction& scene, const RunOptions& options, const StepObserver& observer) {
  if (options.steps < 1 || options.reps < 1 || !(options.dt > 0))
    throw std::invalid_argument("runNgv: need steps >= 1, reps >= 1, dt > 0");
  RunResult r;
  SceneState s0;
  scene(0.0, s0);
  r.steps = options.steps;
  r.obstacles = static_cast<int>(s0.obstacles.size());
  r.sim_time = options.steps * options.dt;
  if (options.warmup_steps > 0) onePass(scene, options, std::min(options.warmup_steps, options.steps), nullptr, nullptr);
  for (int rep = 0; rep < options.reps; ++rep)
    r.rep_seconds.push_back(onePass(scene, options, options.steps, rep == 0 ? &r : nullptr,
                                    rep == 0 ? &observer : nullptr));
  r.median_seconds = median(r.rep_seconds);
  r.us_per_solve = 1e6 * r.median_seconds / options.steps;
  r.real_time_factor = r.median_seconds / r.sim_time;
  return r;
}

}  // namespace sinew::bench
