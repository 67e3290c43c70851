// Benchmark scenes of `sinew bench wrapping` (Scholz2015 Sec. 6; see
// docs/benchmarks.md). A scene is a time-dependent placement of wrapping obstacles
// with fixed (or body-fixed) path ends. The scenes know nothing of any solver:
// bench_wrapping.cpp turns them into sinew::wrapping::PathProblem, and
// bench_cablepath.cpp into a Simbody CablePath, so both solve the same geometry.
//
// Reference: A. Scholz, M. Sherman, I. Stavness, S. Delp, A. Kecskemethy, "A fast
// multi-obstacle muscle wrapping method using natural geodesic variations",
// Multibody System Dynamics 36 (2016) 195-219, doi:10.1007/s11044-015-9451-0.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace sinew::bench {

enum class Shape { Cylinder, Sphere };  // cylinder: infinite, axis = local z

/// One obstacle at one instant, all in ground G.
struct ObstacleState {
  Shape shape = Shape::Cylinder;
  double radius = 1;                                        ///< [m]
  Eigen::Isometry3d X_GS = Eigen::Isometry3d::Identity();   ///< pose of the surface frame S
  Eigen::Vector3d v_GS = Eigen::Vector3d::Zero();           ///< velocity of S's origin [m/s]
  Eigen::Vector3d w_GS = Eigen::Vector3d::Zero();           ///< angular velocity [rad/s]
  Eigen::Vector3d hint_G = Eigen::Vector3d::Zero();         ///< point near the wanted contact
};

/// A whole scene at one instant.
struct SceneState {
  double t = 0;  ///< [s]
  Eigen::Vector3d origin_G = Eigen::Vector3d::Zero();
  Eigen::Vector3d insertion_G = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_origin_G = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_insertion_G = Eigen::Vector3d::Zero();
  std::vector<ObstacleState> obstacles;  ///< ordered origin -> insertion
};

/// Sec. 6.1 accuracy scene: sphere (r = 0.08 m) and cylinder (r = 0.04 m) rigidly
/// joined, the sphere centre on the cylinder axis; origin fixed in ground, insertion
/// fixed to the cylinder; the pair performs a spatial sinusoidal rotation about the
/// sphere centre. Obstacles: [sphere, cylinder].
void accuracyScene(double t, SceneState& out);

/// Sec. 6.3 speed scene (Table 1): n cylinders of radius 1 nominally at (3i, 0, 0)
/// with axis z, the path weaving over +y of even and -y of odd cylinders; each
/// cylinder performs sinusoidal translations (0.15 m) and rotations (0.12 rad
/// tilts about x and y, 0.5 rad spin about its axis) with its own phase, starting
/// from the nominal (planar) placement at t = 0. Ends fixed at (-3, 0, 0) and
/// (3n, 0, 0).
void speedScene(int n, double t, SceneState& out);

/// Weaving-cylinders scene: n infinite cylinders of radius 1, axis z,
/// centred at (3i, y_i(t), 0) with y_i(t) = 0.1 sin(2 pi t + 0.7 i); origin
/// (-3, 0, 0), insertion (3n, 0, 0.6 (n + 1)); over +y of even and -y of odd
/// cylinders.
void weavingScene(int n, double t, SceneState& out);

/// Exact length of a scene whose cylinders are all parallel to ground z (e.g. the
/// weaving scene, or the speed scene at t = 0) with the path over the hinted side
/// of every cylinder: the cylinders unroll to a planar belt problem,
/// L = sqrt(L_xy^2 + dz^2) (helices and straight lines develop to one straight line).
/// If contacts_S != nullptr it receives per obstacle the contact points P, Q in the
/// obstacle's frame S (used to seed Simbody's CablePath).
double exactParallelCylinderLength(const SceneState& s,
                                   std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>* contacts_S =
                                       nullptr);

}  // namespace sinew::bench
