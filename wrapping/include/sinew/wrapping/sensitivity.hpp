// Exact parameter sensitivities of converged NGV muscle paths (Scholz2015, see
// surface.hpp for the reference): the path length L, the length rate per unit
// generalized speed rho_j = dL/dq_j (Eq. 81; the moment arm is r_j = -rho_j), and
// their derivatives with respect to obstacle poses and sizes and the end points.
//
// Method (derivation in docs/wrapping_sensitivity.md):
//  * dL/dtheta: envelope theorem. L is stationary with respect to every path
//    variation at eps = 0 (Eqs. 76-78 with t_P = e_i, t_Q = e_{i+1}), so only the
//    explicit dependence counts: L_theta with the geodesics held fixed in their
//    surface coordinates.
//  * d rho_j/dtheta: implicit differentiation of eps(xi, theta) = 0 (Eq. 16):
//    d xi/d theta = -J^{-1} eps_theta with J the banded path-error Jacobian
//    (Eqs. 53-62, factored once by LAPACK dgbtrf for all parameters), then
//    d rho/d theta = rho_theta + rho_xi d xi/d theta, evaluated in adjoint form
//    (J^T Lambda = rho_xi^T: n_q triangular solve pairs, not P).
//
// Frames: everything in ground G. No Simbody: the caller describes each
// generalized coordinate by the rigid velocity fields it induces on the bodies that
// carry the origin, the insertion and each obstacle.
#pragma once

#include <sinew/wrapping/errors.hpp>
#include <sinew/wrapping/path.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace sinew::wrapping {

/// Rigid velocity field of one body per unit generalized speed, in G:
/// v(p) = v_ref + w x (p - p_ref) [m/s per unit qdot].
struct RigidVelocity {
  Eigen::Vector3d w = Eigen::Vector3d::Zero();      ///< angular velocity [rad/s per unit qdot]
  Eigen::Vector3d v_ref = Eigen::Vector3d::Zero();  ///< velocity of the body point at p_ref
  Eigen::Vector3d p_ref = Eigen::Vector3d::Zero();  ///< reference point [m]
  Eigen::Vector3d at(const Eigen::Vector3d& p) const { return v_ref + w.cross(p - p_ref); }
};

/// The velocity "direction" of one generalized coordinate q_j: the fields of the
/// bodies carrying the origin, the insertion and every obstacle (in problem order;
/// obstacles.size() must equal problem.obstacles.size()). A field is a property of
/// the body, so it does not change when a parameter moves a point on that body.
struct CoordinateRates {
  std::string name;  ///< for messages / output (e.g. "r_elbow_flex")
  RigidVelocity origin, insertion;
  std::vector<RigidVelocity> obstacles;
};

/// What a parameter perturbs. Every parameter is one scalar theta with a
/// perturbation of unit size per unit theta:
///  - OriginPosition / InsertionPosition: the end point moves by direction_G [m].
///  - ObstacleTranslation: the surface frame S moves by direction_G [m] (with
///    everything fixed in S).
///  - ObstacleRotation: S rotates about its own origin with angular displacement
///    direction_G [rad] (e.g. a body-frame axis, or the axis of an Euler angle).
///  - Radius: sphere or cylinder radius [m] (shape change, S fixed; closed form).
///  - Dimension: size `index` of the surface [m] (S fixed): sphere / cylinder 0 =
///    radius (closed form, as Radius); ellipsoid 0..2 = semi-axes A, B, C; torus
///    0 = major, 1 = minor radius. Numeric surfaces: the explicit geodesic variation
///    comes from a central difference of two single-geodesic shoots at fixed chart
///    coordinates (accuracy ~ shooting tolerance / step); everything else is exact.
/// For a body-frame component k of a position, pass direction_G = R_GB.col(k).
enum class ParameterKind { OriginPosition, InsertionPosition, ObstacleTranslation, ObstacleRotation, Radius, Dimension };
const char* toString(ParameterKind k);

struct PathParameter {
  ParameterKind kind = ParameterKind::OriginPosition;
  int obstacle = -1;  ///< obstacle index for Obstacle*, Radius and Dimension kinds
  Eigen::Vector3d direction_G = Eigen::Vector3d::UnitX();  ///< unused for Radius / Dimension
  std::string name;   ///< for messages / output
  int index = 0;      ///< Dimension only: which size (see ParameterKind)

  static PathParameter origin(const Eigen::Vector3d& dir_G, std::string name = {});
  static PathParameter insertion(const Eigen::Vector3d& dir_G, std::string name = {});
  static PathParameter translation(int obstacle, const Eigen::Vector3d& dir_G, std::string name = {});
  static PathParameter rotation(int obstacle, const Eigen::Vector3d& axis_G, std::string name = {});
  static PathParameter radius(int obstacle, std::string name = {});
  static PathParameter dimension(int obstacle, int index, std::string name = {});
};

struct SensitivityOptions {
  /// Also return d xi/d theta (4m x P natural variations of the active geodesics).
  bool want_dxi = false;
};

/// Result of one call: one configuration, n_q coordinates, P parameters.
struct PathSensitivity {
  bool ok = false;         ///< false: implicit part unavailable (see message); values still finite
  std::string message;
  double path_error = 0;   ///< ||eps||_inf at the evaluated path (derivatives assume eps = 0)
  int active_contacts = 0; ///< m
  double length = 0;                  ///< L [m] (Eq. 74)
  Eigen::RowVectorXd dlength;         ///< dL/dtheta (1 x P)
  Eigen::VectorXd moment_arm;         ///< r_j = -dL/dq_j = -(Eq. 81 with the rates of q_j) (n_q)
  Eigen::MatrixXd dmoment_arm;        ///< dr_j/dtheta (n_q x P)
  Eigen::MatrixXd dxi;                ///< d xi/d theta (4m x P), only if want_dxi
};

/// Sensitivities of the path held by `warm` (a WarmStart that solvePath has just
/// converged for `problem`; its geodesics and contact set define the path).
/// One call per configuration gives everything a moment-arm least-squares cost
/// sum_n |r_target - r(q_n, theta)|^2 needs: r (residuals) and dr/dtheta (Jacobian).
/// Contacts are held fixed: at a lift-off / touch-down boundary the derivative is
/// the one-sided derivative of the current contact set (a jump is expected there).
/// Throws WrappingError for inconsistent input (sizes, invalid warm start,
/// bad obstacle index, Radius / Dimension on an unsupported surface type or index)
/// with a message naming the parameter / coordinate / obstacle.
PathSensitivity calcPathSensitivity(const PathProblem& problem, const WarmStart& warm,
                                    const std::vector<CoordinateRates>& coordinates,
                                    const std::vector<PathParameter>& parameters,
                                    const SensitivityOptions& options = {});

}  // namespace sinew::wrapping
