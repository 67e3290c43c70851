// NGV-path calibration from moment arms (beyond Chen 2025: the engine's own NGV paths are fitted): the
// parameters of the true NGV path the engine simulates (path points in their body
// frames, wrap-object translation / rotation, cylinder / sphere radius, ellipsoid
// semi-axes, torus radii) fitted to target moment arms, with the exact Jacobian of
// wrapping::calcMomentArmFit (implicit differentiation of the converged NGV path,
// Scholz2015 Eqs. (40), (81); docs/wrapping_sensitivity.md).
//
//   J(p) = sum_n || r_target(q_n) - r_model(q_n, p) ||^2              Chen2025 Eq. (1)
//
// over every moment arm of the muscle, solved by Ceres (LM or dogleg), analytic or
// forward-difference Jacobian, multi-start from random initial points with the
// obstacle-set method's early exit (J / (N m) < k, Chen2025 §II-C).
//
// Units (as calibrate.hpp): optimizer parameters in mm (points, translations,
// sizes) and rad (Euler angles); residuals r_model - r_target in mm; J in mm^2.
// No Simbody: the muscle comes as a wrapping::MuscleDescription (from
// engine::describeNgvMuscle on the app side).
#pragma once

#include <sinew/calibration/calibrate.hpp>
#include <sinew/wrapping/muscle_sensitivity.hpp>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace sinew::calibration {

/// Calibration data of one muscle for the NGV method.
struct NgvFitProblem {
  wrapping::MuscleDescription description;          ///< initial (model) path
  std::vector<wrapping::MuscleParameter> params;    ///< the free parameters, dim(p) = params.size()
  std::vector<bool> is_angle;                       ///< per parameter: rad (else a length, mm)
  std::vector<int> coordinates;                     ///< crossed coordinates (indices into q)
  Eigen::MatrixXd Q;                                ///< N x n_q configurations [rad / m]
  Eigen::MatrixXd target;                           ///< N x n_q target moment arms [m]; NaN = not fitted
  Eigen::VectorXd p_initial, lower, upper;          ///< optimizer units (mm, rad)
  std::vector<std::string> notes;                   ///< what was fixed and why
  int dim() const { return int(params.size()); }
  /// Number of fitted moment arms, N * m (the J / (N m) normaliser).
  int numFitted() const;
};

/// Bounds and random-start spreads (documented in docs/calibration_ngv.md).
struct NgvBounds {
  double point_box_mm = 30;         ///< path points within +- of their initial values (Chen2025 §II-C)
  double translation_box_mm = 60;   ///< wrap-object translation within +- of its initial value
  double min_size_mm = 0.5;         ///< radius / semi-axes / torus radii lower bound
};

/// Coordinates whose motion changes the muscle's length: j is crossed if some
/// segment has its end points / obstacles on bodies that q_j moves relative to
/// each other.
std::vector<int> crossedCoordinates(const wrapping::MuscleDescription& d);

/// The parameters that can change a moment arm: points at the ends of segments
/// that some coordinate deforms, and the translation / rotation / sizes of the
/// obstacles on those segments, minus exact null directions (rotation of a
/// cylinder or torus about its own axis, any rotation of a sphere). `notes` gets
/// what was left out.
std::vector<wrapping::MuscleParameter> freeParameters(const wrapping::MuscleDescription& d,
                                                      std::vector<std::string>* notes = nullptr);

/// Builds the problem: free parameters, bounds, targets of the crossed coordinates
/// (other columns of target_m are set to NaN). Q, target_m: N x d.num_coordinates.
/// Throws CalibrationError naming the muscle on size mismatch / no free parameter.
NgvFitProblem makeNgvFitProblem(const wrapping::MuscleDescription& d, const Eigen::MatrixXd& Q,
                                const Eigen::MatrixXd& target_m, const NgvBounds& bounds = {});

/// SI parameter values (m, rad) of optimizer values p (mm, rad) and back.
Eigen::VectorXd toSI(const NgvFitProblem& prob, const Eigen::VectorXd& p);
Eigen::VectorXd fromSI(const NgvFitProblem& prob, const Eigen::VectorXd& theta);
/// The muscle description at optimizer values p. Throws CalibrationError for
/// a non-positive size.
wrapping::MuscleDescription describeAt(const NgvFitProblem& prob, const Eigen::VectorXd& p);

/// Residuals r_model - r_target [mm] (N n_q, masked rows 0) and, if jac, their
/// Jacobian d res / d p (N n_q x dim, optimizer units). ok = false when a path
/// did not converge or the parameters are invalid (message says which).
struct NgvResiduals {
  bool ok = true;
  std::string message;
  Eigen::VectorXd res_mm;
  Eigen::MatrixXd jac;
  double cost = 0;  ///< J [mm^2]
};
NgvResiduals evalNgvResiduals(wrapping::MuscleSensitivityEvaluator& ev, const NgvFitProblem& prob,
                              const Eigen::VectorXd& p, bool with_jacobian);

/// One local solve from p0 (SolveOptions / SolveResult of calibrate.hpp; bounds
/// from prob.lower / upper). A failed path solve at a trial point makes Ceres
/// reject the step; a failed start returns cost = +inf.
SolveResult solveNgvFrom(const NgvFitProblem& prob, const Eigen::VectorXd& p0, const SolveOptions& opt);

/// Random initial point s (reproducible from seed, s): points uniform within
/// +-30 mm of their initial values (Chen2025 §II-C), obstacle translations
/// +-10 mm, Euler angles +-0.3 rad, sizes x U(0.7, 1.3); clamped to the bounds.
Eigen::VectorXd randomNgvStart(const NgvFitProblem& prob, std::uint64_t seed, int s);

struct NgvMultiStartOptions {
  SolveOptions solve;
  int starts = 0;            ///< maximum starts; 0: 14 dim(p) (Chen2025 §II-C)
  int jobs = 2;              ///< parallel threads (one evaluator each)
  int batch = 14;            ///< starts per round before the early-exit test
  double threshold = 0.01;   ///< k [mm^2]: stop when J / (N m) < k
  int final_max_iterations = 1000;  ///< polish of the best start
  bool include_initial = false;     ///< also start at the model's own parameters (start index -1)
  std::uint64_t seed = 1;
};

/// NGV paths can have several solutions: a fit may end where the engine, warm
/// started along another motion, finds a different one. True if at every
/// configuration of prob the path converges both warm (along prob.Q) and cold
/// (fresh evaluator) and the two moment arms agree to tol_m.
bool pathsConsistent(const NgvFitProblem& prob, const Eigen::VectorXd& p, double tol_m = 1e-7);

/// Rounds of `batch` random starts (in parallel) until the best J / (N m) < k or
/// `starts` are used; then the lowest-cost start whose paths are consistent
/// (pathsConsistent, up to 14 candidates) is polished with final_max_iterations.
/// ms.stage: 1 = early exit after the first round, 2 = in a later round, 5 = never.
struct NgvMultiStartResult {
  MultiStartResult ms;
  bool consistent = false;   ///< the returned point passed pathsConsistent
  int rejected = 0;          ///< lower-cost starts skipped as inconsistent
};
NgvMultiStartResult calibrateNgvMultiStart(const NgvFitProblem& prob, const NgvMultiStartOptions& opt);

/// Mean |error| per crossed coordinate [mm] (Chen2025 Eq. 17) of the NGV path at
/// p against prob's targets, plus the largest single error; failed == number of
/// configurations where the path did not converge.
struct NgvValidation {
  Eigen::VectorXd mean_abs_mm;
  double max_abs_mm = 0;
  int failed = 0;
};
NgvValidation validateNgv(const NgvFitProblem& prob, const Eigen::VectorXd& p);

}  // namespace sinew::calibration
