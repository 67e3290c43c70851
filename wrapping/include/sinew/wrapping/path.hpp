// Shortest muscle paths over an ordered list of wrapping obstacles: the Natural
// Geodesic Variation (NGV) method of Scholz2015 (see surface.hpp for the reference),
// plus lift-off / touch-down, automatic initialisation and a shortest-path check.
//
// Frames: G = ground, S = an obstacle's surface frame. X_GS maps S coordinates to G.
#pragma once

#include <sinew/wrapping/errors.hpp>
#include <sinew/wrapping/surface.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sinew::wrapping {

/// One wrapping obstacle: a surface placed in ground.
struct Obstacle {
  std::shared_ptr<const Surface> surface;
  Eigen::Isometry3d X_GS = Eigen::Isometry3d::Identity();  ///< pose of S in G
  Eigen::Vector3d v_GS = Eigen::Vector3d::Zero();  ///< velocity of S's origin [m/s], in G
  Eigen::Vector3d w_GS = Eigen::Vector3d::Zero();  ///< angular velocity of S [rad/s], in G
  std::optional<Eigen::Vector3d> hint_G;  ///< ground point near the wanted contact (fixes the side)
  /// The caller has decided that the path wraps this obstacle (e.g. OpenSim's
  /// one-sided WrapCylinder quadrant rule, wrapping/include/sinew/wrapping/opensim_cylinder.hpp and docs/arm26_model.md §8): it starts in
  /// contact on the hint's side even where the straight line misses it (a wrap
  /// around the far side is then a stationary path, not the shortest). It is still
  /// released when its geodesic length goes negative or its contact stops pressing
  /// on the surface, and is not forced again within the same solve.
  bool forced = false;
  std::string name;  ///< for messages
};

/// The (constant during a solve) description of one path.
struct PathProblem {
  Eigen::Vector3d origin_G = Eigen::Vector3d::Zero();
  Eigen::Vector3d insertion_G = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_origin_G = Eigen::Vector3d::Zero();     ///< [m/s], in G
  Eigen::Vector3d v_insertion_G = Eigen::Vector3d::Zero();  ///< [m/s], in G
  std::vector<Obstacle> obstacles;                          ///< ordered O -> I
};

namespace detail {
/// Reusable buffers of the Newton solve (no heap allocation per iteration once
/// sized). Opaque to callers; defined in wrapping/src/ngv/workspace.hpp.
struct Workspace;
struct WorkspaceDeleter {
  void operator()(Workspace* w) const;
};
}  // namespace detail

/// Caller-owned warm-start state, one per path (and per thread). Copying a
/// WarmStart copies the geodesics and contact flags but not the buffers.
struct WarmStart {
  bool valid = false;
  std::vector<GeodesicParams> geodesics;  ///< per obstacle, in S (meaningful when in_contact)
  std::vector<bool> in_contact;           ///< per obstacle

  WarmStart() = default;
  WarmStart(const WarmStart& o) : valid(o.valid), geodesics(o.geodesics), in_contact(o.in_contact) {}
  WarmStart& operator=(const WarmStart& o) {
    valid = o.valid;
    geodesics = o.geodesics;
    in_contact = o.in_contact;
    return *this;
  }
  WarmStart(WarmStart&&) = default;
  WarmStart& operator=(WarmStart&&) = default;

  /// Buffers reused across solves (created on first use).
  std::unique_ptr<detail::Workspace, detail::WorkspaceDeleter> workspace;
};

struct SolverOptions {
  /// Converged when ||eps||_inf <= tolerance (Scholz2015 Sec. 6.1 reached 2e-9 with
  /// 2 iterations per step; 1e-10 is reachable in 1-3 iterations near a solution).
  double tolerance = 1e-10;
  /// Newton iterations allowed for a cold start / recovery.
  int max_iterations = 50;
  /// If > 0 and the warm start is valid: at most this many Newton iterations
  /// (Scholz2015 Sec. 6 uses 1-2 per time step). The result is then MaxIterations
  /// when ||eps|| > tolerance, but the path is still the best available one.
  int max_warm_iterations = 0;
  /// Backtracking line search on ||eps|| (damped Newton) for poor starts.
  bool line_search = true;
  /// Detect touch-down and lift-off of obstacles (otherwise the contact set of the
  /// warm start, or of initialisation, is kept).
  bool contact_changes = true;
  /// Check at the solution that every contact presses on its surface (kn <= 0 at
  /// P and Q) and that the path is a local length minimum (Jacobi criterion, see
  /// path_solve.cpp); release or re-initialise from the straight line otherwise.
  /// Also releases a contact on a convex obstacle (Surface::isConvex) without a hint
  /// when the straight segment between its neighbouring path points clears it.
  bool check_shortest = true;
  /// Reject a converged path whose straight segment passes through an obstacle other
  /// than the ones it leaves or reaches (solved again cold from a warm start, else
  /// Failed). Off for OpenSim muscle paths, whose wrap objects act independently
  /// (a quadrant- or range-limited wrap object may be passed through).
  bool check_crossing = true;
};

enum class SolveStatus { Converged, MaxIterations, Failed };
const char* toString(SolveStatus s);

/// What happened to an obstacle's contact during this solve.
enum class ContactEvent { None, TouchDown, LiftOff, Released };

/// Which rule placed an obstacle's first contact (its wrap side) when the solve
/// started from the straight line O -> I (docs/wrapping_surfaces.md, "Cold starts
/// with no preferred side"). Ordered from the ordinary rule to the fallback: a
/// solution's summary is the largest of its obstacles' rules.
enum class ColdStartRule {
  None,          ///< no cold start gave this path (warm start), or no contact at it
  StraightLine,  ///< the side the straight line passes (its point deepest inside)
  Hint,          ///< the obstacle's hint_G chose the side
  Forced,        ///< a forced obstacle (Obstacle::forced) started on its hint's side
  /// The line has no preferred side (it crosses a cylinder's axis, a sphere's or
  /// ellipsoid's centre, a torus's core circle): the nearest-perpendicular rule.
  NearestPerpendicular,
};
/// "none", "straight_line", "hint", "forced", "nearest_perpendicular".
const char* toString(ColdStartRule r);

struct ObstacleSolution {
  bool in_contact = false;
  double geodesic_length = 0;                       ///< [m], 0 when !in_contact
  Eigen::Vector3d P_G = Eigen::Vector3d::Zero();    ///< contact start point (in G)
  Eigen::Vector3d Q_G = Eigen::Vector3d::Zero();    ///< contact end point (in G)
  Eigen::Vector3d t_P_G = Eigen::Vector3d::Zero();  ///< geodesic tangent at P (in G)
  Eigen::Vector3d t_Q_G = Eigen::Vector3d::Zero();  ///< geodesic tangent at Q (in G)
  ContactEvent event = ContactEvent::None;
  /// The rule that placed this obstacle's contact at the last cold start of the solve.
  ColdStartRule cold_start_rule = ColdStartRule::None;
};

struct PathSolution {
  SolveStatus status = SolveStatus::Failed;
  int iterations = 0;      ///< Newton iterations in this solve (all attempts)
  double path_error = 0;   ///< ||eps||_inf (Scholz2015 Eq. 16) at the returned path
  double length = 0;       ///< [m], Scholz2015 Eq. 74
  double length_dot = 0;   ///< [m/s], Scholz2015 Eq. 81
  std::vector<ObstacleSolution> obstacles;
  /// Straight-segment end points in order O, (P_i, Q_i for active i), I, and the
  /// owner of each: -1 origin, -2 insertion, i >= 0 obstacle index.
  std::vector<Eigen::Vector3d> points_G;
  std::vector<int> point_owner;
  /// Straight-segment lengths [m], points_G.size()/2 of them: segment k joins
  /// points_G[2k] and points_G[2k+1] (geodesic i joins its P_i and Q_i in between).
  std::vector<double> segment_lengths;
  std::string message;  ///< empty when nothing noteworthy happened
  /// The largest of the obstacles' cold_start_rule: None when the returned path did
  /// not come from a cold start, NearestPerpendicular when that rule decided a side.
  ColdStartRule cold_start_rule = ColdStartRule::None;
};

/// Solve one path. Never throws on numerical trouble and never returns NaN: on
/// failure it keeps the last good path of `warm` (or the straight line) and says so
/// in status/message. Throws WrappingError for an invalid problem (null
/// surface, origin/insertion inside an obstacle).
PathSolution solvePath(const PathProblem& problem, WarmStart& warm, const SolverOptions& options = {});

/// Sample the solved path as a polyline in G (for output/plots): straight segments
/// and `per_geodesic` points along each active geodesic.
std::vector<Eigen::Vector3d> samplePath(const PathProblem& problem, const WarmStart& warm,
                                        int per_geodesic = 16);

}  // namespace sinew::wrapping
