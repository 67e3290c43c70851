// `sinew reactions`: joint reaction loads from given kinematics and actuator
// forces, with OpenSim JointReaction semantics:
//   - q, u per input row: from a states file as they are, or from a motion file
//     (u = derivative of an interpolating quintic spline of q, kinematics.hpp);
//   - udot from forward dynamics with the model's own forces (gravity) plus the
//     given actuator forces: muscle tensions applied along their paths, and
//     coordinate-actuator (reserve) forces as generalized forces;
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
};

/// From a states storage. Per coordinate c of joint j the value column is
/// "/jointset/j/c/value" or "c"; the speed column "/jointset/j/c/speed", "c_u"
/// or "c_speed". Angles in radians unless the header says inDegrees=yes.
/// Throws InputError naming the file and the missing coordinate column.
FrameKinematics kinematicsFromStates(const Engine& engine, const models::Storage& states);

/// From a motion storage: one frame per processed row (the motion's rows; with a
/// filter on a non-uniformly sampled motion, OpenSim's resampled rows), q and u
/// from the quintic splines of CoordinateTrajectories (no filter unless `lowpass_hz`).
FrameKinematics kinematicsFromMotion(const Engine& engine, const models::Storage& motion, bool in_degrees,
                                     std::optional<double> lowpass_hz);

/// Actuator forces from a forces storage (e.g. <model>_StaticOptimization_force.sto),
/// mapped onto the Engine: column = muscle name -> tension [N]; column =
/// coordinate-actuator name (model's actuators or `extra_actuators`) -> its force
/// on its coordinate; body-actuator name (model.body_actuators) -> its actuation; column = coordinate name, "<coord>_moment" or "<coord>_force"
/// -> generalized force. Unknown column -> InputError naming file and column.
class ActuatorForces {
 public:
  ActuatorForces() = default;  ///< no forces (gravity only)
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
ReactionsResult runReactions(Engine& engine, const FrameKinematics& kin, const ActuatorForces& forces,
                             const std::vector<ResolvedReaction>& reactions);

/// Parses "--joints" / "--on" / "--in" lists ("all" or comma separated; a single
/// on/in value applies to every joint, else one per joint). Throws InputError.
std::vector<ReactionRequest> parseReactionRequests(const Engine& engine, const std::string& joints,
                                                   const std::string& on, const std::string& in);

}  // namespace sinew::engine
