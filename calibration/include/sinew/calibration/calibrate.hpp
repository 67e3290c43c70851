// Moment-arm least squares for one muscle path (Chen2025 §II-A, §II-C):
//   J(p) = sum_n || r_target(q_n) - r_model(q_n, p) ||^2            Eq. (1)
// over every moment arm of the muscle (each coordinate it crosses), solved by
// Ceres (Levenberg-Marquardt or dogleg trust region) with the exact Jacobian
// (Eqs. 2-4, forward-mode Jets through the smoothed obstacle set) or a
// forward-difference one; multi-start with Chen2025's staged schedule; validation
// with the non-smooth method (Eq. 17).
//
// Units: parameters in mm / rad, moment arms and residuals in mm, J in mm^2.
#pragma once

#include <sinew/calibration/chain.hpp>
#include <sinew/calibration/path_structure.hpp>
#include <sinew/calibration/soft.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace sinew::calibration {

/// Calibration data of one muscle: configurations and target moment arms.
struct MuscleProblem {
  const MusclePath* path = nullptr;
  const Chain* chain = nullptr;
  std::vector<ChainPose> poses;   ///< N configurations
  Eigen::MatrixXd target_mm;      ///< N x path->coordinates.size() [mm]
  Smoothing smoothing;            ///< smooth for calibration
  /// Ours (`--inside-anchors keep-out`): > 0 adds to Eq. (1) the residuals
  /// clearance_weight max(0, R + c - rho) [mm] of every anchor of every cylinder
  /// segment at every configuration (clearanceResiduals, obstacle_set.hpp), so
  /// that the fit keeps the anchors at least c [mm] outside the cylinders. 0
  /// (default): Chen2025's cost only.
  double anchor_clearance_mm = 0;
  double clearance_weight = 10;
};

/// Moment arms [mm] (N x ncoords) at p with the given smoothing.
Eigen::MatrixXd evalMomentArmsMm(const MuscleProblem& prob, const Eigen::VectorXd& p, const Smoothing& sm);
/// Path lengths [m] (N) at p.
Eigen::VectorXd evalLengths(const MuscleProblem& prob, const Eigen::VectorXd& p, const Smoothing& sm);
/// Residuals r_model - r_target [mm] (N * ncoords, row n, column k at n * ncoords + k)
/// and, if jac != nullptr, their exact Jacobian (row-major, (N ncoords) x dim) by Jets.
void evalResiduals(const MuscleProblem& prob, const double* p, double* res, double* jac);
/// The anchor-clearance residuals of MuscleProblem::anchor_clearance_mm [mm]
/// (N * clearanceCount, configuration-major) and, if jac != nullptr, their exact
/// Jacobian (row-major, by Jets; all zero without a Jet pass when no anchor is
/// within the clearance).
void evalClearanceResiduals(const MuscleProblem& prob, const double* p, double* res, double* jac);
/// The same as an N x clearanceCount matrix (no Jacobian).
Eigen::MatrixXd evalClearance(const MuscleProblem& prob, const Eigen::VectorXd& p);
/// Eq. (1) [mm^2].
double costJ(const MuscleProblem& prob, const Eigen::VectorXd& p, const Smoothing& sm);
/// Eq. (1) per moment arm (path->coordinates order): sum_n of the squared residuals
/// [mm^2] at p; a non-finite entry is +inf. Their sum is costJ.
Eigen::VectorXd columnCosts(const MuscleProblem& prob, const Eigen::VectorXd& p, const Smoothing& sm);
/// Largest Jet size available (dim(p) limit of the exact Jacobian).
int maxExactDim();

enum class Algorithm { LevenbergMarquardt, Dogleg };
enum class Gradient { Analytic, Numeric };
const char* toString(Algorithm a);
const char* toString(Gradient g);

struct SolveOptions {
  Algorithm algorithm = Algorithm::Dogleg;
  Gradient gradient = Gradient::Analytic;
  int max_iterations = 100;          ///< Chen2025 §II-C: MaxIterations 1e2
  double function_tolerance = 2.5e-16;  ///< Chen2025 §II-C
  double gradient_tolerance = 2.5e-16;
  /// Relative step tolerance. Chen2025 uses 1e-4 in mm; we stop at 1e-10 so that
  /// converged paths are accurate to well below the 0.01 mm validation target.
  double parameter_tolerance = 1e-10;
  bool bounds = true;                ///< origin/insertion +-30 mm, R > 0
  bool record_history = false;
};

struct IterationRecord {
  int iteration = 0;
  double cost = 0;       ///< J [mm^2] after the iteration
  long fevals = 0;       ///< cumulative cost-function evaluations (Jacobian = 1 analytic, dim+1 numeric)
  double time_s = 0;     ///< cumulative
};

struct SolveResult {
  Eigen::VectorXd p;
  /// J [mm^2] of the smoothed model that was minimized (plus the squared
  /// clearance residuals when MuscleProblem::anchor_clearance_mm > 0)
  double cost_initial = 0, cost = 0;
  /// J [mm^2] of the non-smooth model (Chen2025 Fig. 1 middle, the one Eq. (17)
  /// validates) at p: the multi-start ranks starts by this, because a smoothed
  /// optimum can sit where the soft functions are far from the non-smooth ones
  /// (e.g. a 1 mm cylinder, whose d_P and s lie inside the soft steps' width).
  double cost_nonsmooth = 0;
  /// Smoothing::step_gain of the solve that gave p (the multi-start's polish
  /// raises it), i.e. the smoothed model whose J is `cost`.
  double step_gain = 0;
  /// The same per moment arm (path->coordinates order): sum_n of the squared
  /// non-smooth residuals; cost_nonsmooth is their sum. The multi-start combines
  /// separable blocks (separableBlocks) by these.
  Eigen::VectorXd column_cost_nonsmooth;
  int iterations = 0;
  long fevals = 0;
  double time_s = 0;
  bool hit_iteration_limit = false;
  std::string termination;
  std::vector<IterationRecord> history;
};

/// One local solve from p0.
SolveResult solveFrom(const MuscleProblem& prob, const Eigen::VectorXd& p0, const SolveOptions& opt);

struct MultiStartOptions {
  SolveOptions solve;
  int starts = 0;            ///< 0: 14 dim(p) (Chen2025 §II-C)
  int jobs = 2;              ///< parallel threads
  int batch = 14;            ///< initial points per parallel loop (Chen2025: 14 workers)
  double threshold = 0.01;   ///< k [mm^2]: J / (N * ncoords) below k stops early
  int final_max_iterations = 1000;  ///< re-run of the 14 best that hit the iteration limit
  /// Polish of the best start: solves with the soft steps' gain (Smoothing::step_gain)
  /// multiplied by each factor in turn (smoothing continuation towards the
  /// non-smooth model), a stage kept only if it lowers the non-smooth J.
  std::vector<double> polish_gain_factors{1.0, 1e2, 1e4};
  std::uint64_t seed = 1;
  /// Ours, not Chen2025: stage 3 (the rest of the starts until J/(N m) < 100k) stops
  /// when `stall_batches` batches in a row lowered the best J/(N m) by less than
  /// `stall_improvement` (relative) in all. 0 batches (default): the paper's rule
  /// only. Measured on arm26 (docs/calibration.md): 3 cuts a 36.8 s run to 29.2 s
  /// and raises its max validation error from 0.47 to 1.43 mm.
  int stall_batches = 0;
  double stall_improvement = 0.01;
};

/// Random initial point s (reproducible from seed and s): anchors uniform within
/// +-30 mm of their initial values, cylinder centres near sections of the
/// origin-insertion line (default pose), radius 5-30 mm, angles in [-pi, pi).
Eigen::VectorXd randomInitialPoint(const MusclePath& path, const Chain& chain, std::uint64_t seed, int s);

struct MultiStartResult {
  SolveResult best;
  int best_start = -1;
  int starts_run = 0, starts_available = 0;
  int stage = 0;                    ///< 1: first 3 batches reached k, 2: 84 reached k, 3: 100k, 4: refined, 5: none
  bool stalled = false;             ///< stage 3 ended by the stall stop (MultiStartOptions::stall_batches)
  double normalized_cost = 0;       ///< non-smooth J / (N * ncoords) [mm^2] of the best start
  double time_s = 0;                ///< wall
  double cpu_time_s = 0;            ///< sum over solves
  std::vector<double> start_costs;  ///< final J per start run
  /// Per separable block (separableBlocks): the start whose block parameters the
  /// result took (-1: refined or polished point). With one block: {best_start}.
  std::vector<int> block_starts;
};

/// Chen2025 §II-C schedule: 42 starts; if J/(N m) >= k another 42; if still
/// >= 100k the rest until < 100k; if none reached k, the 14 best that stopped at
/// the iteration limit are continued with final_max_iterations. "Best" is over
/// separable blocks: when J = sum_b J_b(p_b) (separableBlocks), each block takes
/// its parameters from the start with the lowest non-smooth J_b, so a start that
/// solved the shoulder part counts even if it failed the elbow part (the joint
/// success rate of independent parts is the product of theirs).
MultiStartResult calibrateMultiStart(const MuscleProblem& prob, const MultiStartOptions& opt);

/// Eq. (17): mean absolute error per moment arm (ncoords) [mm] of the
/// non-smooth model at p against the targets of `prob`, plus the largest error.
struct ValidationResult {
  Eigen::VectorXd mean_abs_mm;
  double max_abs_mm = 0;
};
ValidationResult validate(const MuscleProblem& prob, const Eigen::VectorXd& p);

}  // namespace sinew::calibration
