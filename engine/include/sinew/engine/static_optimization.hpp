// Static optimization (muscle redundancy) with Ipopt, independent of Simbody.
//
// Per frame k, with nm muscles, nr reserve actuators and nc coordinates:
//
//   minimize    J = sum_i |a_i|^p + sum_r u_r^2                          (1)
//   subject to  R (a .* f_active + f_passive) + sum_r F_r u_r e_c(r) = tau (2)
//               a_min <= a <= a_max,  u_min <= u <= u_max                 (3)
//
// a: muscle activations, u: reserve controls, F_r: reserve optimal force,
// e_c(r): unit vector of the reserve's coordinate. (2) is the joint-space form
// of Ruggiero & Sicilia, "A Novel Explicit Analytical Multibody Approach for
// the Analysis of Upper Limb Dynamics and Joint Reactions Calculation
// Considering Muscle Wrapping", Appl. Sci. 10 (2020) 7760, Eq. (33); (1) is
// OpenSim's StaticOptimization criterion (activation exponent p, default 2).
// Muscle forces enter linearly because the tendon is rigid, so frames are
// independent: they are solved together as ONE block-diagonal Ipopt NLP (or a
// few blocks of frames_per_block frames), which costs far less per frame than
// one Ipopt call per frame. A block that fails is bisected until the failing
// frames are isolated and solved alone; such frames are reported, never hidden.
// With p = 2 (the default) each frame is first solved exactly by the dense
// active-set QP solver of so_qp.hpp (warm-started frame to frame); Ipopt then
// solves only the frames the QP did not (infeasible or iteration limit), so
// failed frames are reported by Ipopt as before (SOOptions::solver).
//
// Body actuators (OpenSim PointActuator / TorqueActuator, e.g. pelvis
// residuals) are reserves whose generalized force per unit actuation is a
// per-frame column J(q)^T·(unit force or torque) (Reserve::column >= 0, the
// column in SOFrame::actuator_columns) instead of a unit vector e_c(r).
//
// Constrained coordinates (OpenSim StaticOptimizationTarget: only the
// coordinates with !Coordinate::isConstrained(), i.e. not locked, prescribed or
// dependent, get acceleration constraints): before (2) is imposed, each
// SOFrame::folds entry adds factor·(row `from`) to row `to` (a coupler q_d =
// f(q_i) folds its dependent row d into its independent row i with factor
// f'(q_i): virtual work on the constraint manifold), then only the rows in
// SOProblem::equation_rows are equality constraints. Empty folds and
// equation_rows = every coordinate's row as it is (the original problem).
#pragma once

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "sinew/engine/errors.hpp"
#include "sinew/models/model.hpp"
#include "sinew/muscles/rigid_tendon_muscle.hpp"
#include "sinew/muscles/thelen2003.hpp"

namespace sinew::engine {

/// Bad static-optimization input (sizes, bounds, NaN). The message names the
/// frame, muscle, reserve or coordinate and what was expected.
class SOInputError : public InputError {
 public:
  using InputError::InputError;
};

/// One time frame of the problem (rigid tendon: everything is known but a, u).
struct SOFrame {
  double time = 0;            ///< [s]
  Eigen::VectorXd tau;        ///< (nc) inverse-dynamics generalized forces to match [N·m or N]
  Eigen::MatrixXd R;          ///< (nc × nm) moment arms r_ji = -dL_i/dq_j [m or 1]
  Eigen::VectorXd f_active;   ///< (nm) active force along tendon per unit activation [N]
  Eigen::VectorXd f_passive;  ///< (nm) passive force along tendon [N]; empty or 0 = none
  /// (nc × number of column reserves) generalized force per unit actuation of the
  /// reserves with Reserve::column >= 0 (body actuators), at this frame's q.
  Eigen::MatrixXd actuator_columns;
  /// Row operations before the rows are selected: row `to` += factor · row `from`,
  /// applied in order (for a chain of couplers, the outermost dependent first).
  struct Fold {
    int from = 0, to = 0;
    double factor = 0;
  };
  std::vector<Fold> folds;
};

/// A reserve (residual) CoordinateActuator: generalized force optimal_force·u on one
/// coordinate; or, with column >= 0, a body actuator: optimal_force·u times the
/// frame's actuator_columns.col(column).
struct Reserve {
  std::string name;          ///< e.g. "r_elbow_flex_reserve"
  int coordinate = 0;        ///< row of tau / R it acts on (ignored when column >= 0)
  double optimal_force = 1;  ///< [N·m or N per unit control]
  double min_control = -std::numeric_limits<double>::infinity();
  double max_control = std::numeric_limits<double>::infinity();
  int column = -1;           ///< >= 0: column of SOFrame::actuator_columns (body actuator)
};

struct SOProblem {
  std::vector<std::string> muscle_names;      ///< (nm)
  std::vector<std::string> coordinate_names;  ///< (nc) for messages; may be empty
  Eigen::VectorXd a_min, a_max;               ///< (nm) activation bounds (muscle min/max_control)
  std::vector<Reserve> reserves;
  double exponent = 2;                        ///< p in (1); must be >= 1
  std::vector<SOFrame> frames;
  /// Rows (coordinate indices, increasing) of (2) that are equality constraints after
  /// the folds: the unconstrained coordinates. Empty = every row.
  std::vector<int> equation_rows;

  int numMuscles() const { return static_cast<int>(muscle_names.size()); }
  int numCoordinates() const { return frames.empty() ? static_cast<int>(coordinate_names.size())
                                                     : static_cast<int>(frames.front().tau.size()); }
  /// Name of coordinate j for messages ("coordinate j" when no names were given).
  std::string coordinateName(int j) const;
  /// Throws SOInputError naming the first inconsistency (sizes, NaN, bounds).
  void validate() const;
  /// Number of reserves with column >= 0 (columns of SOFrame::actuator_columns).
  int numColumnReserves() const;
  /// True when (2) is the original problem: no column reserves, no folds, all rows.
  bool isPlain() const;
  /// Constraint matrix and right side of frame `fr` after folds and row selection:
  /// A x = b with x = (a, u); rows = equation rows (all when empty).
  void constraintSystem(const SOFrame& fr, Eigen::MatrixXd& A, Eigen::VectorXd& b) const;
  /// Generalized force (nc) of the reserves at actuations optimal_force·u = `reserve_force`.
  Eigen::VectorXd reserveGeneralizedForce(const SOFrame& fr, const Eigen::VectorXd& reserve_force) const;
};

/// Which solver SO uses (SOOptions::solver).
enum class SOSolver {
  Automatic,  ///< exponent 2: exact QP per frame (so_qp.hpp), Ipopt for the frames it does not solve
  Ipopt,      ///< Ipopt for every frame (the only choice for exponents other than 2)
};

/// Which solver produced a frame's result (SOFrameResult::solver).
enum class SOFrameSolver { Ipopt, QP };

/// "ipopt" / "qp".
const char* toString(SOFrameSolver s);

struct SOOptions {
  SOSolver solver = SOSolver::Automatic;
  /// Ipopt `tol` (scaled KKT error). OpenSim's SO convergence criterion is 1e-4.
  double convergence_tolerance = 1e-4;
  /// Largest accepted |residual of (2)| per frame [N·m or N]; also Ipopt `constr_viol_tol`.
  double constraint_tolerance = 1e-6;
  int max_iterations = 300;
  /// Frames per Ipopt NLP; 0 = all frames in one NLP.
  int frames_per_block = 0;
  /// Start from the bound-clamped minimum-norm solution of (2) (exact when p = 2 and
  /// no bound is active) instead of the box centre.
  bool warm_start = true;
  int print_level = 0;  ///< Ipopt print_level
  /// Extra Ipopt options (name, value) applied last, e.g. {"mu_strategy","monotone"};
  /// the value is parsed as integer, then number, else passed as string.
  std::vector<std::pair<std::string, std::string>> ipopt_options;

  bool isValid(std::string* why) const;
};

struct SOFrameResult {
  double time = 0;
  Eigen::VectorXd activation;       ///< (nm) a, within [a_min, a_max]
  Eigen::VectorXd force;            ///< (nm) tendon force a·f_active + f_passive [N]
  Eigen::VectorXd reserve_control;  ///< (nr) u
  Eigen::VectorXd reserve_force;    ///< (nr) optimal_force·u [N·m or N]
  Eigen::VectorXd residual;         ///< (nc) left side of (2) minus tau, every coordinate (before folds)
  Eigen::VectorXd constraint_residual;  ///< residual of the equality constraints (after folds, equation rows)
  double cost = 0;                  ///< J of (1) for this frame
  SOFrameSolver solver = SOFrameSolver::Ipopt;  ///< who produced this result
  int status = 0;                   ///< Ipopt ApplicationReturnStatus of the solve that produced it
                                    ///< (Solve_Succeeded for a QP frame)
  int iterations = 0;               ///< Ipopt iterations of that solve (shared by a block); QP: Newton steps
  double constraint_violation = 0;  ///< max_j |constraint_residual_j|, from the final x
  bool ok = false;                  ///< solver succeeded and violation <= constraint_tolerance
  bool solved_alone = false;        ///< came from a per-frame fallback solve
  std::string message;              ///< empty when ok; else status, violated coordinate, bounds hit
};

struct SOResult {
  std::vector<SOFrameResult> frames;
  std::vector<int> failed_frames;  ///< indices of frames with ok == false
  int ipopt_calls = 0;             ///< OptimizeTNLP calls (blocks + fallbacks)
  int qp_frames = 0;               ///< frames solved by the QP (SOFrameSolver::QP)
  int qp_iterations = 0;           ///< QP Newton steps over all frames (failed attempts included)
  double qp_seconds = 0;           ///< wall time in the QP pass (constraint systems + solves)
  double ipopt_seconds = 0;        ///< wall time inside OptimizeTNLP (includes callbacks)
  double callback_seconds = 0;     ///< of which in our eval_* callbacks
  double total_seconds = 0;        ///< whole solveStaticOptimization call

  bool allOk() const { return failed_frames.empty(); }
};

/// Solves (1)–(3) for every frame. Throws SOInputError for inconsistent input or
/// invalid options; solver failures are reported per frame, not thrown.
SOResult solveStaticOptimization(const SOProblem& problem, const SOOptions& options = {});

/// Bound-free minimum of (1) with p = 2 subject to (2) for one frame:
/// x = W⁻¹Aᵀ(A W⁻¹ Aᵀ)⁺ b with A = [R·diag(f_active), reserve columns], W = I.
/// Returns (nm + nr): activations then reserve controls. Used as warm start
/// and as the closed-form reference in tests.
Eigen::VectorXd minimumNormSolution(const SOProblem& problem, const SOFrame& frame);

/// Ipopt's name for an ApplicationReturnStatus value ("Solve_Succeeded", ...).
std::string ipoptStatusName(int status);

// ---------------------------------------------------------------------------
// Building problems from a model and muscle states
// ---------------------------------------------------------------------------

/// OpenSim SO `use_muscle_physiology`: true = physiological (force–length–velocity
/// with rigid tendon), false = non-physiological (max isometric force).
enum class SOCriterion { Physiological, Nonphysiological };

struct SOMuscleForceOptions {
  SOCriterion criterion = SOCriterion::Physiological;
  /// Include passive fibre force in (2). OpenSim's SO overrides each muscle's
  /// whole force with a·f_active, so passive = false reproduces OpenSim.
  bool passive = false;
};

/// Muscle names, activation bounds (each muscle's min/max_control) and
/// reserves (coordinate names resolved against `coordinate_names`, the order of
/// tau and of R's rows) of an SO problem; frames are left empty. Muscles with
/// applies_force = false are not allowed (throws). Throws SOInputError naming
/// a reserve whose coordinate is not in `coordinate_names`.
SOProblem makeSOProblem(const models::Model& model, const std::vector<std::string>& coordinate_names,
                        const std::vector<models::CoordinateActuator>& reserves, double exponent = 2);

/// The reserve actuators mapped onto their coordinates (index into
/// `coordinate_names`); with `skip_disabled`, those with applies_force = false
/// are left out. Throws SOInputError naming the actuator, its coordinate and the
/// model's coordinates when the coordinate is not one of them.
std::vector<Reserve> resolveReserves(const std::vector<models::CoordinateActuator>& reserves,
                                     const std::vector<std::string>& coordinate_names, bool skip_disabled);

/// Rigid-tendon muscle forces for SO: frame.f_active (per unit activation) and
/// frame.f_passive from musculotendon lengths [m] and lengthening speeds [m/s]
/// (one per muscle, in `muscles` order) with sinew::muscles (Thelen 2003;
/// RS2020 Eqs. (20)–(21)). Throws SOInputError naming the muscle for sizes or
/// non-finite values.
void setSOMuscleForces(const std::vector<muscles::ThelenParams>& muscles,
                       const std::vector<std::string>& muscle_names, const Eigen::VectorXd& lengths,
                       const Eigen::VectorXd& speeds, const SOMuscleForceOptions& options, SOFrame& frame);
/// The same with each muscle's own curve family (rigidTendonMuscles: Millard 2012
/// for Millard2012EquilibriumMuscle, Thelen 2003 otherwise).
void setSOMuscleForces(const std::vector<muscles::RigidTendonMuscle>& muscles,
                       const std::vector<std::string>& muscle_names, const Eigen::VectorXd& lengths,
                       const Eigen::VectorXd& speeds, const SOMuscleForceOptions& options, SOFrame& frame);

/// The model's muscles (model order) with the curves of their type:
/// Millard2012EquilibriumMuscle -> Millard 2012 curves from the file's curve
/// properties (muscles/millard2012.hpp), Thelen2003Muscle(_Deprecated) ->
/// Thelen 2003 rigid-tendon curves. Throws muscles::MuscleParameterError naming
/// the muscle for curve properties the curves cannot be built from.
std::vector<muscles::RigidTendonMuscle> rigidTendonMuscles(const models::Model& model);

/// The frame's SOFrame::folds for the model's CoordinateCouplerConstraints at q
/// (coordinates `names`, q in that order): each coupler q_d = f(q_1..q_n) adds
/// ∂f/∂q_k (q) times row d to each independent row k, OpenSim's generalized
/// forces on the constraint manifold (defined in pipeline.cpp).
std::vector<SOFrame::Fold> couplerFolds(const models::Model& model, const std::vector<std::string>& names,
                                        const Eigen::VectorXd& q);

}  // namespace sinew::engine
