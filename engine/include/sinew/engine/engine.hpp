// Engine: the front door of the engine module. Owns a Simbody system assembled
// from a model description, the muscle paths (NGV wrapping), a Force::Custom
// element applying muscle tensions along their paths, and a per-frame workspace.
//
// Per frame (the order the analyses use):
//   engine.setFrame(t, q, u);            // solves every muscle path (warm-started)
//   engine.muscleLengths(), muscleLengtheningSpeeds(), momentArms()
//   engine.calcInverseDynamics(udot, tau);    // muscles excluded, gravity included
//   engine.setMuscleTensions(T);             // e.g. from static optimization
//   engine.calcJointReactions(udot, residual, opts, out);
//
// Threading: an Engine is one workspace (Simbody State + path warm starts +
// result buffers): use one Engine per thread. Path solutions are cached in the
// Engine (keyed on the state's q), not in Simbody's cache: the Force::Custom
// element asks the Engine for the path of the state it is given and re-solves
// only when q changed, so forward runs, ID, SO and reactions share one
// implementation.
#pragma once

#include <sinew/engine/assembly.hpp>
#include <sinew/engine/external_loads.hpp>
#include <sinew/engine/muscle_path.hpp>
#include <sinew/models/model.hpp>

#include <Eigen/Core>
#include <Simbody.h>

#include <memory>
#include <string>
#include <vector>

namespace sinew::engine {

struct EngineOptions {
  /// Per-segment wrapping solver (tests may substitute one).
  PathSolverFn path_solver = &wrapping::solvePath;
  wrapping::SolverOptions solver_options{};
  /// Throw ModelError for a wrap object that cannot be built (else: warn, leave it out).
  bool strict_wrapping = false;
  /// OpenSim's one-sided WrapCylinder (wrapping/opensim_cylinder.hpp): a quadrant makes a
  /// cylinder wrap by OpenSim's rule, always around that side. Off by default:
  /// the rule makes path lengths jump where a segment end point crosses the
  /// quadrant plane while the line passes the other side (arm26 TRIlong: 2.2 mm
  /// at shoulder -0.30 rad, measured); false: the quadrant is a start hint and
  /// NGV wraps whichever side the path is continued on.
  bool one_sided_cylinders = false;
  /// OpenSim's finite WrapCylinder: a contact with both ends beyond +-length/2
  /// is no wrap (the path length jumps there, as in OpenSim). false: NGV's
  /// infinite cylinders.
  bool finite_cylinders = false;
};

/// Per-muscle wrapping diagnostics of the latest setFrame().
struct PathDiagnostics {
  int iterations = 0;
  double path_error = 0;          ///< max ||eps||_inf over the muscle's wrapped segments
  bool converged = true;
  std::vector<bool> in_contact;   ///< per obstacle of the muscle (MusclePathDef order)
  std::vector<char> wrap_skipped; ///< per obstacle: 1 when skipped this frame (segment end point inside it)
  std::string message;
};

class Engine {
 public:
  explicit Engine(const models::Model& model, EngineOptions options = {});
  ~Engine();
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  // --- Description ---------------------------------------------------------
  const models::Model& model() const;
  const Assembly& assembly() const { return *assembly_; }
  int numCoordinates() const { return nc_; }
  int numMuscles() const { return nm_; }
  const std::vector<std::string>& coordinateNames() const { return coord_names_; }
  const std::vector<std::string>& muscleNames() const { return muscle_names_; }
  const std::vector<MusclePathDef>& paths() const { return path_defs_; }
  const std::vector<WrapAssignment>& wrapAssignments() const { return assignments_; }
  /// Wrap objects left out, inactive, etc. (model warnings are in model().warnings).
  const std::vector<std::string>& warnings() const { return warnings_; }

  // --- Per frame -----------------------------------------------------------
  /// Sets time, q [rad|m] and the coordinates' rates u = q̇ (sizes numCoordinates(),
  /// coordinate order), solves all muscle paths, lengths, lengthening speeds and
  /// moment arms. Ball / Free joints: Simbody's speeds are set to N(q)^-1 q̇
  /// (angular velocity in the parent offset frame), which is what OpenSim's
  /// speeds of those coordinates mean.
  /// Tensions are reset to zero. Throws InputError on a size mismatch.
  /// `with_kinematics = false` skips lengthening speeds and moment arms (they
  /// keep their previous values): for passes that only need the paths' forces.
  void setFrame(double time, const Eigen::VectorXd& q, const Eigen::VectorXd& u, bool with_kinematics = true);

  /// Musculotendon lengths L [m] (numMuscles), Scholz2015 Eq. (74).
  const Eigen::VectorXd& muscleLengths() const { return lengths_; }
  /// Lengthening speeds Ldot [m/s] (numMuscles), Scholz2015 Eq. (81).
  const Eigen::VectorXd& muscleLengtheningSpeeds() const { return speeds_; }
  /// Moment arms R (numCoordinates x numMuscles), R(j,i) = -dL_i/dq_j [m or
  /// dimensionless for translational q], exact: Eq. (81) with unit speeds.
  /// Generalized muscle forces are tau_muscle = R * T. For a Ball / Free rotation
  /// the unit speed is a unit angular velocity about that axis of the parent offset
  /// frame (OpenSim's MomentArmSolver, J^T per mobility), not a unit q̇.
  const Eigen::MatrixXd& momentArms() const { return moment_arms_; }
  const PathDiagnostics& pathDiagnostics(int muscle) const { return diagnostics_.at(muscle); }
  /// Forgets every path's warm start: the next setFrame() solves each path from the
  /// straight line and the wrap objects' hints, independent of earlier frames (for
  /// unrelated configurations, e.g. sampled targets; along a motion keep them).
  void resetWarmStarts();
  /// Solved path of one muscle (stations, ground points) of the latest frame.
  const MusclePathState& pathState(int muscle) const { return path_states_.at(muscle); }

  /// Inverse dynamics at the current frame: tau = M(q) udot + C(q,u) - g(q) with
  /// muscles excluded (numCoordinates), coordinate order. `udot` holds the
  /// coordinates' accelerations q̈; tau is the generalized force of each
  /// coordinate's mobility, as OpenSim's InverseDynamicsTool reports it (Ball /
  /// Free: u̇ = N^-1 (q̈ - Ṅ u), tau the moments about the parent offset frame's
  /// axes, = N^T times the rate-conjugate forces of an equivalent CustomJoint).
  void calcInverseDynamics(const Eigen::VectorXd& udot, Eigen::VectorXd& tau);

  /// Tensions [N] (numMuscles) applied by the muscle force element from now on
  /// (until the next setFrame()).
  void setMuscleTensions(const Eigen::VectorXd& tension);
  const Eigen::VectorXd& muscleTensions() const { return tensions_; }

  /// External loads (e.g. ground reactions) applied from now on: every
  /// setFrame(t) applies them at time t, in inverse dynamics (calcInverseDynamics),
  /// forward accelerations and joint reactions. Throws ModelError for a body
  /// the model does not have.
  void setExternalLoads(const models::ExternalLoads& loads);
  bool hasExternalLoads() const { return external_ != nullptr; }

  /// Generalized forces [N·m or N] (numCoordinates) applied as Simbody mobility
  /// forces (reserves / residuals) from now on, until the next setFrame().
  void setMobilityForces(const Eigen::VectorXd& tau);
  const Eigen::VectorXd& mobilityForces() const { return mobility_forces_; }

  /// Forward-dynamics coordinate accelerations q̈ (numCoordinates) with gravity,
  /// the muscle tensions and the mobility forces applied (realizes Acceleration);
  /// = u̇ except for Ball / Free rotations (q̈ = N u̇ + Ṅ u).
  void calcForwardAccelerations(Eigen::VectorXd& udot);

  // --- Low level -------------------------------------------------------------
  /// The working state (q, u of the current frame, realized to Velocity).
  const SimTK::State& state() const { return state_; }
  SimTK::State& updState() { return state_; }
  const SimTK::MultibodySystem& system() const { return assembly_->system(); }
  const SimTK::SimbodyMatterSubsystem& matter() const { return assembly_->matter(); }
  /// Ensures the cached paths belong to `s`'s configuration (called by the force
  /// element; re-solves when q differs from the cached one).
  void ensurePaths(const SimTK::State& s);
  /// Adds the muscle forces for `s` to bodyForces (what the force element does).
  void addMuscleForces(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces);

 private:
  void solvePaths(const SimTK::State& s);
  void calcMomentArms();
  void applyExternalLoads(double time);

  EngineOptions options_;
  std::unique_ptr<Assembly> assembly_;
  int nc_ = 0, nm_ = 0;
  std::vector<std::string> coord_names_, muscle_names_;
  std::vector<MusclePathDef> path_defs_;
  std::vector<WrapAssignment> assignments_;
  std::vector<std::string> warnings_;

  SimTK::State state_;
  std::vector<MusclePathState> path_states_;
  std::vector<PathDiagnostics> diagnostics_;
  SimTK::Vector paths_q_;   // q the cached paths belong to
  bool paths_valid_ = false;
  Eigen::VectorXd lengths_, speeds_, tensions_, mobility_forces_;
  std::unique_ptr<SimTK::Force::DiscreteForces> discrete_;
  Eigen::MatrixXd moment_arms_;
  std::unique_ptr<ExternalLoadForces> external_;
  SimTK::Vector_<SimTK::SpatialVec> external_forces_;  // current frame's, per mobilized body
  // Reused Simbody buffers.
  SimTK::Vector sb_udot_, sb_tau_, sb_zero_mobility_;
  SimTK::Vector sb_qlike_, sb_ulike_, sb_ndot_u_;  // Ball / Free: q̇ <-> u maps
  BodyKinematics body_kin_;
  SimTK::Vector_<SimTK::SpatialVec> sb_body_forces_;

 public:
  // --- Body actuators (OpenSim PointActuator / TorqueActuator) ---------------
  /// Generalized force J^T F (numCoordinates, coordinate order) of actuator `a` at
  /// unit actuation (force [N] or torque [N·m] = 1, optimal_force not applied) at
  /// the current frame. Throws ModelError for a body the model does not have.
  Eigen::VectorXd bodyActuatorGeneralizedForce(const models::BodyActuator& a) const;
  /// Applies actuators `acts` with actuations `actuation` [N or N·m] (= optimal_force·control)
  /// as Simbody body forces, in addition to the external loads, until the next setFrame().
  void setBodyActuatorForces(const std::vector<models::BodyActuator>& acts, const Eigen::VectorXd& actuation);

 private:
  bool body_actuator_forces_ = false;  // setBodyActuatorForces() ran since the last setFrame()
};

}  // namespace sinew::engine
