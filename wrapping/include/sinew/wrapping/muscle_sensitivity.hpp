// Moment-arm rows of one muscle and their exact derivatives with respect to its
// path parameters, from an engine-free description (a kinematic tree of 1-dof
// joints, path points, NGV obstacles assigned to path segments): the NGV side of
// muscle-path calibration (`sinew calibrate --method ngv`). No Simbody, no files.
//
// A path with points p_0..p_n has segments k = 0..n-1; segment k is solved as one
// PathProblem (p_k -> obstacles of segment k -> p_k+1) by solvePath and
// differentiated by calcPathSensitivity (sensitivity.hpp); the muscle's length,
// moment arms and derivatives are the sums over segments. Conventions follow the
// engine (engine/src/muscle_path.cpp): an obstacle with a segment end point inside
// it is skipped for that configuration; moment arm r_j = -dL/dq_j.
#pragma once

#include <sinew/wrapping/errors.hpp>
#include <sinew/wrapping/path.hpp>
#include <sinew/wrapping/sensitivity.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sinew::wrapping {

/// One body of a kinematic tree, attached to its parent by a joint with at most
/// one coordinate. Body 0 is ground (parent -1, no joint). Pose of the child body
/// B: X_GB = X_GP * X_PF * X_FM(q) * X_BM^-1 with X_FM a rotation about axis_F by
/// q (slider: translation q axis_F), identity for a weld (coordinate < 0).
struct TreeBody {
  std::string name;
  int parent = -1;
  Eigen::Isometry3d X_PF = Eigen::Isometry3d::Identity();  ///< joint frame F in the parent body
  Eigen::Isometry3d X_BM = Eigen::Isometry3d::Identity();  ///< joint frame M in this body
  Eigen::Vector3d axis_F = Eigen::Vector3d::UnitZ();       ///< unit joint axis in F
  bool slider = false;
  int coordinate = -1;  ///< index into q, -1: weld
};

struct MusclePoint {
  int body = 0;
  Eigen::Vector3d p_B = Eigen::Vector3d::Zero();  ///< [m] in the body frame
};

struct MuscleObstacle {
  std::string name;
  int body = 0;
  Eigen::Vector3d translation_B = Eigen::Vector3d::Zero();  ///< S origin in the body frame [m]
  Eigen::Vector3d euler_xyz = Eigen::Vector3d::Zero();      ///< body-fixed X-Y-Z angles of S in B [rad]
  std::shared_ptr<const Surface> surface;
  std::optional<Eigen::Vector3d> hint_S;                    ///< contact-side hint in S
};

/// Everything needed to evaluate one muscle path at any configuration.
struct MuscleDescription {
  std::string muscle;
  std::vector<TreeBody> bodies;            ///< [0] = ground, parents before children
  int num_coordinates = 0;
  std::vector<MusclePoint> points;         ///< origin .. insertion (>= 2)
  std::vector<MuscleObstacle> obstacles;
  std::vector<std::vector<int>> segment_obstacles;  ///< per segment, ordered along it
};

/// A scalar path parameter of the muscle (all components in the owner's body frame).
struct MuscleParameter {
  enum class Kind { PointLocation, ObstacleTranslation, ObstacleEulerXYZ, ObstacleDimension };
  Kind kind = Kind::PointLocation;
  int index = 0;      ///< path point (PointLocation) or obstacle index
  int component = 0;  ///< x/y/z (0..2) or, for ObstacleDimension, the size index (sensitivity.hpp)
  std::string name;   ///< e.g. "p2.y", "TRI.rot_x", "TRI.radius"
};

/// All parameters: every point location (3 each), and per obstacle translation (3),
/// Euler angles (3) and sizes (1 for sphere/cylinder, 3 ellipsoid, 2 torus).
std::vector<MuscleParameter> allMuscleParameters(const MuscleDescription& d);

/// Current values of the parameters (point / translation components in the body
/// frame [m], Euler angles [rad], sizes [m]): the theta that dmoment_arm differentiates.
Eigen::VectorXd getMuscleParameterValues(const MuscleDescription& d, const std::vector<MuscleParameter>& params);
/// A copy of d with the parameters set to `values` (sizes rebuild the surface,
/// keeping numeric shooting options). Throws WrappingError for a bad size.
MuscleDescription withMuscleParameterValues(const MuscleDescription& d, const std::vector<MuscleParameter>& params,
                                            const Eigen::VectorXd& values);

/// Result at one configuration.
struct MuscleSensitivity {
  bool ok = true;          ///< every wrapped segment converged and its sensitivity is complete
  std::string message;
  double length = 0;                   ///< [m]
  Eigen::VectorXd moment_arm;          ///< r_j = -dL/dq_j (num_coordinates)
  Eigen::RowVectorXd dlength;          ///< dL/dtheta (P)
  Eigen::MatrixXd dmoment_arm;         ///< dr_j/dtheta (num_coordinates x P)
  std::vector<bool> in_contact;        ///< per obstacle
  double path_error = 0;               ///< max ||eps||_inf over wrapped segments
};

/// Evaluates a muscle at configurations; holds one warm start per segment (reuse
/// it along a motion; one evaluator per thread).
class MuscleSensitivityEvaluator {
 public:
  explicit MuscleSensitivityEvaluator(MuscleDescription d, const SolverOptions& options = defaultOptions());
  /// Throws WrappingError for a malformed description (message names the
  /// muscle, body / point / obstacle) or q of the wrong size.
  MuscleSensitivity evaluate(const Eigen::VectorXd& q, const std::vector<MuscleParameter>& params);
  const MuscleDescription& description() const { return d_; }
  /// Replace the description (e.g. with calibrated parameters); keeps warm starts,
  /// which the next evaluate() projects onto the (possibly resized) surfaces first
  /// (an off-surface warm start can make the line search fail).
  void setDescription(MuscleDescription d);
  static SolverOptions defaultOptions();

  /// Ground poses of all bodies at q (exposed for tests / plotting).
  std::vector<Eigen::Isometry3d> bodyPoses(const Eigen::VectorXd& q) const;

 private:
  MuscleDescription d_;
  SolverOptions options_;
  std::vector<WarmStart> warm_;  // per segment
  bool reproject_ = false;       // description changed since the last evaluate()
};

/// Moment-arm least-squares block of one muscle over N configurations (`--method ngv`,
/// Eq. 1 of seed 002 with NGV paths): residual[n * n_q + j] = r_target(n, j) -
/// r_j(q_n, theta), jacobian = d residual / d theta = -d r/d theta (N n_q x P).
/// Rows whose target is NaN are zero in both (coordinates a muscle does not
/// cross can be masked that way). Configurations are visited in order (warm starts).
struct MomentArmFit {
  bool ok = true;
  std::string message;          ///< first problem met (configuration index named)
  Eigen::VectorXd residual;
  Eigen::MatrixXd jacobian;
  double cost = 0;              ///< sum of squared residuals
};
/// Q: N x n_q configurations; r_target: N x n_q. Throws WrappingError on size mismatch.
MomentArmFit calcMomentArmFit(MuscleSensitivityEvaluator& evaluator, const Eigen::MatrixXd& Q,
                              const Eigen::MatrixXd& r_target, const std::vector<MuscleParameter>& params);

/// Rotation of body-fixed X-Y-Z Euler angles: R = Rx(a0) Ry(a1) Rz(a2).
Eigen::Matrix3d bodyFixedXYZ(const Eigen::Vector3d& a);

}  // namespace sinew::wrapping
