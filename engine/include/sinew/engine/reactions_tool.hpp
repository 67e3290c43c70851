// `sinew reactions`: joint reaction loads from given kinematics and actuator
// forces, with OpenSim JointReaction semantics:
//   - q, u per input row: from a states file as they are, or from a motion file
//     (u = derivative of an interpolating quintic spline of q, kinematics.hpp);
//   - udot from forward dynamics with the model's own forces (gravity, external
//     loads) plus the actuator forces: with a forces storage, its muscle tensions
//     along the paths and coordinate-actuator (reserve) forces as generalized
//     forces; without one, as OpenSim's JointReaction without forces_file, the
//     muscles' own forces at their states (MuscleForces::States: the tendon force
//     at the model's default fibre lengths, or a states file's), actuators zero;
//   - the frames OpenSim's AnalyzeTool records (selectAnalysisFrames);
//   - loads from calcJointReactions() (joint_reactions.hpp): force on the chosen
//     body at the joint centre, moment about it, joint centre in the chosen frame.
// Built on the public Engine API only.
#pragma once

#include <sinew/engine/joint_reactions.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace sinew::engine {

/// q, u per frame, coordinate order of Engine::coordinateNames().
struct FrameKinematics {
  std::vector<double> time;
  std::vector<Eigen::VectorXd> q, u;
  /// Per frame: its row in OpenSim's states storage (a states file's row; for a
  /// motion, the processed row, padding included), the step number that
  /// Analysis::proceed tests against step_interval. Empty = 0, 1, 2, ...
  std::vector<int> row;
  /// Per frame, fibre lengths [m] (numMuscles) from a states file's
  /// "/forceset/<m>/fiber_length" or "<m>.fiber_length" columns, NaN where the
  /// file has none (the muscle's default state is used). Empty = defaults.
  std::vector<Eigen::VectorXd> fiber_length;
};

/// From a states storage. Per coordinate c of joint j the value column is
/// "/jointset/j/c/value" or "c"; the speed column "/jointset/j/c/speed", "c_u"
/// or "c_speed". Angles in radians unless the header says inDegrees=yes.
/// Muscle fibre lengths from their columns where present (see fiber_length).
/// Throws InputError naming the file and the missing coordinate column.
FrameKinematics kinematicsFromStates(const Engine& engine, const models::Storage& states);

/// From a motion storage: one frame per processed row (the motion's rows; with a
/// filter on a non-uniformly sampled motion, OpenSim's resampled rows), q and u
/// from the quintic splines of CoordinateTrajectories (no filter unless `lowpass_hz`).
FrameKinematics kinematicsFromMotion(const Engine& engine, const models::Storage& motion, bool in_degrees,
                                     std::optional<double> lowpass_hz);

/// The frames OpenSim's AnalyzeTool::run records for one analysis over the tool's
/// [t0, t1] (nullopt = the first / last frame): i0 and i1 = the last frames at or
/// before t0 and t1 (Storage::findIndex, exact as OpenSim's), then frame
/// i0 (begin), the frames between with row % step_interval == 0
/// (Analysis::proceed on the row number) and frame i1 (end). Throws InputError
/// for step_interval < 1.
FrameKinematics selectAnalysisFrames(const FrameKinematics& all, std::optional<double> t0,
                                     std::optional<double> t1, int step_interval);
/// The same selection as indices into `time` (increasing); `row` holds each
/// frame's storage row (empty = 0, 1, 2, ...).
std::vector<size_t> analysisFrameIndices(const std::vector<double>& time, const std::vector<int>& row,
                                         std::optional<double> t0, std::optional<double> t1, int step_interval);

/// Where the muscle tensions come from when no forces storage is given.
enum class MuscleForces {
  States,  ///< the muscles' own force at their states (OpenSim JointReaction without forces_file)
  Zero,    ///< none: gravity, external loads only
};

/// Fibre lengths [m] of OpenSim's default state (Model::initSystem →
/// extendInitStateFromProperties), model.muscles order: default_fiber_length
/// (Thelen2003Muscle, Millard2012EquilibriumMuscle); 0 for
/// Thelen2003Muscle_Deprecated, whose class has no such property
/// (ActivationFiberLengthMuscle_Deprecated::_defaultFiberLength = 0).
Eigen::VectorXd defaultFiberLengths(const models::Model& model);

/// The muscles whose force at given states Sinew does not compute, as
/// "name (type ...)": those with ignore_tendon_compliance (a rigid tendon: the
/// force needs the fibre velocity; OpenSim rejects it for Thelen2003Muscle).
/// calcStateTensions gives them 0.
std::vector<std::string> musclesWithoutStateForce(const models::Model& model);

/// Tensions [N] (numMuscles) at the engine's current frame (muscleLengths() L)
/// with fibre lengths l_f (`fiber_length`, NaN → defaultFiberLengths()): the
/// tendon force, which OpenSim's computeActuation applies,
///   Thelen2003Muscle: F_iso f_T(ε), ε = (L − l_f cos φ)/l_ts − 1, l_f clamped at
///     the minimum fibre length ([Thelen2003] Eq. (1); thelen2003_elastic.hpp);
///   Millard2012EquilibriumMuscle: F_iso f_T(l_t / l_ts) with its Bézier tendon
///     curve (millard2012.hpp), l_f clamped at its minimum fibre length;
///   Thelen2003Muscle_Deprecated: the same with its own tendon curve
///     (thelen2003_deprecated.hpp).
/// The tendon force depends on lengths only (activation sets dl_f/dt). Muscles
/// that apply no force and musclesWithoutStateForce(): 0.
Eigen::VectorXd calcStateTensions(const Engine& engine, const Eigen::VectorXd& fiber_length);

/// Actuator forces from a forces storage (e.g. <model>_StaticOptimization_force.sto),
/// mapped onto the Engine: column = muscle name -> tension [N]; column =
/// coordinate-actuator name (model's actuators or `extra_actuators`) -> its force
/// on its coordinate; body-actuator name (model.body_actuators) -> its actuation; column = coordinate name, "<coord>_moment" or "<coord>_force"
/// -> generalized force. Unknown column -> InputError naming file and column.
class ActuatorForces {
 public:
  ActuatorForces() = default;  ///< no forces storage (runReactions: MuscleForces)
  ActuatorForces(const Engine& engine, const models::Storage& forces,
                 const std::vector<models::CoordinateActuator>& extra_actuators = {});
  /// Tensions (numMuscles) and generalized forces (numCoordinates) at t, linearly
  /// interpolated between rows; t outside the rows by more than half the first /
  /// last step -> InputError naming the file.
  void at(double t, Eigen::VectorXd& tension, Eigen::VectorXd& generalized) const;
  /// Also the actuations [N or N·m] of the model's body actuators (PointActuator /
  /// TorqueActuator columns, e.g. pelvis residuals), model.body_actuators order.
  void at(double t, Eigen::VectorXd& tension, Eigen::VectorXd& generalized, Eigen::VectorXd& body) const;
  bool empty() const { return rows_.empty(); }
  bool hasBodyActuators() const { return nb_ > 0; }

 private:
  void rowAt(size_t k, Eigen::VectorXd& tension, Eigen::VectorXd& generalized, Eigen::VectorXd& body) const;
  std::string source_;
  int nm_ = 0, nc_ = 0, nb_ = 0;
  std::vector<double> time_;
  std::vector<std::vector<double>> rows_;
  std::vector<int> muscle_of_col_, coord_of_col_, body_of_col_;  // -1 if not that kind
};

struct ReactionsResult {
  models::Storage reactions;              ///< JointReaction_ReactionLoads, one row per frame
  std::vector<Eigen::VectorXd> udot;      ///< forward-dynamics accelerations per frame
};

/// Runs the reaction analysis on every frame of `kin` (one Engine, sequential).
/// An empty `forces` means: muscle tensions per `without_forces`, actuators zero.
ReactionsResult runReactions(Engine& engine, const FrameKinematics& kin, const ActuatorForces& forces,
                             const std::vector<ResolvedReaction>& reactions,
                             MuscleForces without_forces = MuscleForces::States);

/// Parses "--joints" / "--on" / "--in" lists ("all" or comma separated; a single
/// on/in value applies to every joint, else one per joint). Throws InputError.
std::vector<ReactionRequest> parseReactionRequests(const Engine& engine, const std::string& joints,
                                                   const std::string& on, const std::string& in);

}  // namespace sinew::engine
