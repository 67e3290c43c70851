// Running the NGV solver (sinew::wrapping::solvePath) over a time-dependent bench
// scene, timed; shared by `sinew bench wrapping` and the Google Benchmark targets
// (tests/bench/wrapping_bench.cpp).
#pragma once

#include <sinew/bench/bench_wrapping_scenes.hpp>

#include <sinew/wrapping/path.hpp>

#include <functional>
#include <memory>
#include <vector>

namespace sinew::bench {

/// Reusable bridge from a SceneState to a PathProblem: the surfaces are created
/// once, later calls only update poses, velocities and hints (no allocation).
class ProblemBuilder {
 public:
  /// Update `problem` to the scene. Surfaces are created when the obstacle count or
  /// shapes change; a problem whose obstacle count differs (e.g. a new one) gets
  /// its obstacle list rebuilt with those surfaces.
  void update(const SceneState& s, wrapping::PathProblem& problem);

 private:
  std::vector<std::shared_ptr<const wrapping::Surface>> surfaces_;
  std::vector<Shape> shapes_;
  std::vector<double> radii_;
};

/// ||eps||_2 of a solved path computed here, independently of the solver's own
/// report: for every obstacle in contact, the incoming and outgoing straight-line
/// directions must be tangent to the geodesic at P and Q, i.e. the four components
/// e_in.N_P, e_in.B_P, e_out.N_Q, e_out.B_Q vanish (Scholz2015 Eqs. 14-16).
double independentPathError(const wrapping::PathProblem& problem, const wrapping::PathSolution& sol);

using SceneFunction = std::function<void(double t, SceneState&)>;

struct RunOptions {
  int steps = 2000;              ///< time steps after the initial solve at t = 0
  double dt = 0.02;              ///< [s]
  int iterations_per_step = 1;   ///< SolverOptions::max_warm_iterations
  double tolerance = 1e-10;      ///< SolverOptions::tolerance (0: always use every iteration)
  int reps = 5;                  ///< timed repetitions of the whole run
  int warmup_steps = 100;        ///< untimed steps run once before the repetitions
};

/// Called for every step of the first repetition, outside the timed region.
using StepObserver =
    std::function<void(int step, const SceneState&, const wrapping::PathProblem&, const wrapping::PathSolution&)>;

struct RunResult {
  int steps = 0;
  int obstacles = 0;
  double sim_time = 0;                  ///< steps * dt [s]
  std::vector<double> rep_seconds;      ///< wall time of the stepped solves, per repetition [s]
  std::vector<double> rep_cpu_seconds;  ///< thread CPU time of the stepped solves, per repetition [s]
  /// Thread CPU time per solve, median over repetitions [us]. The primary figure:
  /// on a shared machine it excludes time the benchmark was descheduled.
  double us_per_solve = 0;
  double us_per_solve_wall = 0;              ///< wall time per solve, median over repetitions [us]
  double us_per_solve_wall_step_median = 0;  ///< median wall time over every timed step [us]
  double real_time_factor = 0;       ///< CPU time / simulated time (< 1: faster than real time)
  double real_time_factor_wall = 0;  ///< wall time / simulated time
  double mean_iterations = 0;           ///< Newton iterations per step
  double max_path_error = 0, mean_path_error = 0;  ///< solver-reported ||eps||_inf
  double max_path_error_2 = 0, mean_path_error_2 = 0;  ///< independentPathError
  int not_converged = 0;                ///< steps with status != Converged (expected with 1 iteration)
  int failed = 0;                       ///< steps with status Failed
  int contact_events = 0;               ///< obstacle contact changes over the run
  double initial_length = 0;            ///< at t = 0 (cold solve to full convergence)
  int initial_iterations = 0;
};

/// Solve at t = 0 cold (full convergence, untimed), then step t = k dt, k = 1..steps,
/// warm-started with at most options.iterations_per_step Newton iterations each,
/// timing only solvePath (scene frames are built in chunks before their timed
/// loop). Repeats options.reps times; reports medians.
RunResult runNgv(const SceneFunction& scene, const RunOptions& options, const StepObserver& observer = {});

double median(std::vector<double> v);

/// CPU time of the calling thread [s]; a system call of ~1 us, so never per step of
/// a microsecond solve.
double threadCpuSeconds();

}  // namespace sinew::bench
