// Forward kinematics of a models::Model tree without Simbody: body poses in
// ground and, per generalized coordinate, the rigid velocity field it induces
// (the "velocity terms" Chen2025 uses for the virtual-work moment arm, Eq. 13).
//
// Frames (models/model.hpp): joint j connects parent body P and child body C
// through offset frames F (on P) and M (on C); at q = 0, F and M coincide. Pin:
// C rotates about `axis` (in F) by q; Slider: C translates along `axis` by q:
//   X_GC = X_GP * X_PF * Rot(axis, q) * X_CM^-1        (Pin)
//   X_GC = X_GP * X_PF * Trans(axis q) * X_CM^-1       (Slider)
// The partial velocity of a point p fixed on a body B descending from joint j is
//   dp/dq_j = axis_G x (p - o_G)  (Pin, o_G = origin of F in G),   axis_G  (Slider),
// and 0 if B does not descend from j.
#pragma once

#include <sinew/calibration/soft.hpp>
#include <sinew/models/model.hpp>

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace sinew::calibration {

/// Rotation from body-fixed X-Y-Z Euler angles (OpenSim's convention).
Eigen::Matrix3d bodyFixedXYZ(const Eigen::Vector3d& angles);

/// Pose of every body and the velocity field of every coordinate at one q.
struct ChainPose {
  std::vector<Eigen::Matrix3d> R_GB;   ///< per body (index 0 = ground)
  std::vector<Eigen::Vector3d> p_GB;   ///< body origin in G [m]
  std::vector<Eigen::Vector3d> axis_G; ///< per coordinate: joint axis in G
  std::vector<Eigen::Vector3d> origin_G;  ///< per coordinate: a point on the axis in G [m]
};

class Chain {
 public:
  /// Throws CalibrationError naming the model file and joint when a joint's
  /// parent comes after its child or a body is unknown.
  explicit Chain(const models::Model& model);

  int numBodies() const { return static_cast<int>(body_names_.size()); }  ///< including ground (index 0)
  int numCoordinates() const { return static_cast<int>(coord_names_.size()); }
  const std::vector<std::string>& bodyNames() const { return body_names_; }
  const std::vector<std::string>& coordinateNames() const { return coord_names_; }
  /// -1 if absent.
  int bodyIndex(const std::string& name) const;
  int coordinateIndex(const std::string& name) const;
  bool isSlider(int coord) const { return slider_[coord]; }
  /// Default coordinate values (tree order).
  Eigen::VectorXd defaultQ() const;
  const std::vector<std::pair<double, double>>& ranges() const { return ranges_; }

  /// True if body `b` moves with coordinate `c` (c is on the path ground -> b).
  bool dependsOn(int b, int c) const { return depends_[b][c] != 0; }
  /// Coordinates between two bodies (those only one of them depends on), tree order.
  std::vector<int> coordinatesBetween(int a, int b) const;
  /// True if the two bodies are rigidly connected (no coordinate between them).
  bool rigidlyConnected(int a, int b) const { return coordinatesBetween(a, b).empty(); }
  /// Parent body of the joint that owns coordinate c.
  int parentBodyOf(int c) const { return coord_parent_[c]; }

  /// Poses and velocity fields at q (size numCoordinates()).
  ChainPose calcPose(const Eigen::VectorXd& q) const;

  /// dp/dq_c of a point p_G fixed on body b (see the file comment).
  template <class T>
  V3<T> partialVelocity(const ChainPose& pose, int b, const V3<T>& p_G, int c) const {
    if (!depends_[b][c]) return V3<T>::Zero();
    V3<T> a = pose.axis_G[c].template cast<T>();  // not const: returned by move
    if (slider_[c]) return a;
    return a.cross(p_G - pose.origin_G[c].template cast<T>());
  }

 private:
  struct JointRec {
    int parent = 0, child = 0, coord = -1;
    bool slider = false;
    Eigen::Isometry3d X_PF, X_CM;
    Eigen::Vector3d axis_F;
  };
  std::vector<std::string> body_names_, coord_names_;
  std::vector<JointRec> joints_;
  std::vector<std::vector<char>> depends_;  // [body][coord]
  std::vector<char> slider_;
  std::vector<int> coord_parent_;
  std::vector<double> default_q_;
  std::vector<std::pair<double, double>> ranges_;
};

}  // namespace sinew::calibration
