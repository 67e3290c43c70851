// Simbody multibody system assembled from a plain model description
// (sinew::models::Model): bodies, Pin / Weld / Slider mobilizers, gravity, and
// the maps between OpenSim names and Simbody indices.
//
// Frames: G ground, P parent body, B child body, F / M the mobilizer frames on
// parent / child. For a Pin, Simbody rotates about F's (= M's) z axis, so
//   X_PF = X_P,offset * R(z -> axis),   X_BM = X_B,offset * R(z -> axis),
// where `axis` is the joint axis in the parent offset frame (equal to the child
// offset frame at q = 0). A Slider translates along F's x axis (same recipe
// with x instead of z). A Custom joint (OpenSim CustomJoint with several
// axes or non-identity functions) is a MobilizedBody::FunctionBased with one
// mobility per coordinate (u = qdot) and OpenSim's six TransformAxis functions,
// X_PF = X_P,offset, X_BM = X_B,offset; this is how OpenSim builds it too.
// OpenSim's BallJoint / FreeJoint are Simbody's Ball / Free between the offset
// frames with Euler angles (as OpenSim sets them): q = body-fixed X-Y-Z angles
// of M in F (Free: then p_FM in F), but u = w_FM in F (Free: then v_FM in F),
// so q̇ = N(q) u with N != 1 (CoordinateInfo::qdot_is_u; Engine maps q̇ to u).
#pragma once

#include <sinew/models/model.hpp>

#include <Simbody.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace sinew::engine {

/// One generalized coordinate (one per Pin / Slider joint, one per coordinate of
/// a Custom joint), in multibody-tree order.
struct CoordinateInfo {
  std::string name;             ///< OpenSim coordinate name
  std::string joint;            ///< owning joint
  SimTK::MobilizedBodyIndex mobod;
  int q_index = -1;             ///< index into State::getQ()
  int u_index = -1;             ///< index into State::getU()
  int mobility = 0;             ///< index among its mobilizer's q (Custom joints)
  bool rotational = true;       ///< [rad] if true, [m] otherwise
  double default_value = 0;
  double range_min = -1e300, range_max = 1e300;
  /// false for the rotations of a Ball / Free joint: u_index holds an angular
  /// velocity component, not this coordinate's rate (q̇ = N(q) u).
  bool qdot_is_u = true;
};

/// One joint: the mobilizer of its child body.
struct JointInfo {
  std::string name;
  std::string parent_body, child_body;
  std::string parent_frame_name, child_frame_name;  ///< OpenSim 4 offset-frame names
  SimTK::MobilizedBodyIndex mobod;                  ///< the child's mobilized body
  SimTK::MobilizedBodyIndex parent_mobod;
  SimTK::Transform X_P_offset;  ///< parent offset frame in the parent body
  SimTK::Transform X_B_offset;  ///< child offset frame in the child body
  SimTK::Transform X_PF, X_BM;  ///< Simbody mobilizer frames (offset x axis alignment)
  int coordinate = -1;          ///< index into Assembly::coordinates() of its first coordinate, -1 for a weld
  int num_coordinates = 0;      ///< coordinates coordinate, coordinate + 1, ...
};

/// Rotation from body-fixed X-Y-Z Euler angles [rad] (OpenSim's convention for
/// frame orientations and wrap-object xyz_body_rotation).
SimTK::Rotation bodyFixedXYZ(const models::Vec3& angles);
inline SimTK::Vec3 toVec3(const models::Vec3& v) { return SimTK::Vec3(v[0], v[1], v[2]); }

/// Owns the Simbody system. Not copyable or movable (Simbody subsystems keep
/// references to their system). Construct, add further forces through
/// forces(), then call finalize() once before using defaultState().
class Assembly {
 public:
  /// Throws ModelError naming the model file and joint/body on a bad description.
  explicit Assembly(const models::Model& model);
  Assembly(const Assembly&) = delete;
  Assembly& operator=(const Assembly&) = delete;

  /// realizeTopology + realizeModel and the coordinate defaults. Call once.
  void finalize();
  bool finalized() const { return finalized_; }

  const models::Model& model() const { return model_; }
  SimTK::MultibodySystem& system() { return system_; }
  const SimTK::MultibodySystem& system() const { return system_; }
  SimTK::SimbodyMatterSubsystem& matter() { return matter_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  SimTK::GeneralForceSubsystem& forces() { return forces_; }
  const SimTK::Force::Gravity& gravity() const { return *gravity_; }

  /// Default state (coordinate defaults, zero speeds), realized to Model only:
  /// copy it and realize the copy.
  const SimTK::State& defaultState() const;

  /// Mobilized body of an OpenSim body name ("ground" -> Ground). Throws
  /// ModelError naming `what_for` (e.g. "path point 2 of muscle BIClong").
  SimTK::MobilizedBodyIndex bodyIndex(const std::string& name, const std::string& what_for) const;
  /// -1 when absent.
  int findBody(const std::string& name) const;
  /// OpenSim body name of a mobilized body (0 = ground).
  const std::string& bodyName(SimTK::MobilizedBodyIndex i) const { return body_names_.at(i); }
  int numBodies() const { return static_cast<int>(body_names_.size()); }  ///< including ground

  const std::vector<CoordinateInfo>& coordinates() const { return coordinates_; }
  int numCoordinates() const { return static_cast<int>(coordinates_.size()); }
  int findCoordinate(const std::string& name) const;  ///< -1 when absent
  const std::vector<JointInfo>& joints() const { return joints_; }
  int findJoint(const std::string& name) const;  ///< -1 when absent
  /// true when every coordinate's rate is its speed (q̇ = u: no Ball / Free joint).
  bool qdotIsU() const { return qdot_is_u_; }

 private:
  void addCoordinate(const models::Coordinate& c, const std::string& jwhere, const std::string& joint,
                     SimTK::MobilizedBodyIndex mobod, int mobility);
  SimTK::MobilizedBodyIndex addFunctionBased(const models::Joint& j, const std::string& jwhere,
                                             SimTK::MobilizedBody& parent, const SimTK::Body::Rigid& rigid,
                                             const JointInfo& info);
  models::Model model_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::unique_ptr<SimTK::Force::Gravity> gravity_;
  std::vector<std::string> body_names_;  // by MobilizedBodyIndex
  std::map<std::string, int> body_index_;
  std::vector<CoordinateInfo> coordinates_;
  std::vector<JointInfo> joints_;
  SimTK::State default_state_;
  bool finalized_ = false;
  bool qdot_is_u_ = true;
};

}  // namespace sinew::engine
