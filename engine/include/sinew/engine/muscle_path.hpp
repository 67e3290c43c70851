// Muscle paths on a Simbody system: fixed path points on bodies, NGV wrapping
// obstacles assigned to path segments, and the exact path kinematics.
//
// A path with points p_0 .. p_n has segments k = 0 .. n-1 (p_k -> p_k+1). Each
// PathWrap obstacle belongs to one segment (OpenSim `range` when given, else the
// segment it intersects or lies nearest to at the default pose). A segment with
// obstacles is solved by sinew::wrapping::solvePath (Scholz2015 NGV), warm-started
// from the previous solve; a segment without obstacles is a straight line.
//
// The solved path is a polyline of "stations": path points and the geodesic end
// points P_i, Q_i, each fixed (at this instant) on a body. Length and lengthening
// speed follow Scholz2015 Eq. (74) and Eq. (81):
//   L = sum(straight segment lengths) + sum(geodesic lengths),
//   Ldot = sum over straight segments A->B of e . (v_B - v_A),  e = (B - A)/|B - A|,
// with v the ground velocity of the body-fixed station (the geodesic parts add
// nothing to first order: the path is a stationary length).
//
// Coordinate-dependent path points (OpenSim ConditionalPathPoint,
// MovingPathPoint), per frame:
// - a conditional point is in the path only while its coordinate q satisfies
//   min - 1e-5 <= q <= max + 1e-5 (OpenSim ConditionalPathPoint::isActive);
// - a moving point's location in its body is p_B[k] = f_k(clamp(q_k)) for each
//   component with a function (OpenSim MovingPathPoint::getLocation clamps q_k
//   to the coordinate's range), else the fixed p_B[k]. Its own motion in the
//   body, R_GB (f_k'(q_k) qdot_k e_k), is part of the station velocity in Eq. (81)
//   (f_k' = 0 where q_k is clamped: the exact derivative of the length; OpenSim's
//   getVelocity uses f_k' at the unclamped q_k), and its virtual-work dual is a
//   mobility force on q_k (applyMuscleMobilityForces; OpenSim GeometryPath::
//   produceForces, which however skips it for a segment within one body).
// - Obstacles stay on the segment of the full point list (all points, present
//   or not) they were assigned to at the default pose (OpenSim's PathWrap range
//   counts every path point, present or not). Each frame a segment between
//   consecutive present points A (index a) and B (index b) carries the obstacles
//   of full segments a .. b-1 in order (those of segments before the first / after
//   the last present point go to the first / last present segment): an obstacle
//   whose segment lost an end point wraps the segment that replaces it, as
//   OpenSim's applyWrapObjects scans a range inward to the present points.
#pragma once

#include <sinew/engine/assembly.hpp>
#include <sinew/wrapping/path.hpp>

#include <Simbody.h>

#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sinew::engine {

/// A point on a mobilized body: fixed, or (a MovingPathPoint at this frame)
/// moving in it with coordinate speeds.
struct Station {
  SimTK::MobilizedBodyIndex body;
  SimTK::Vec3 p_B;  ///< [m] in the body frame
  /// MovingPathPoint only: component k of p_B moves as dp_B_dq[k] * u[u_index[k]]
  /// (u_index -1: component fixed). dp_B_dq is d p_B[k] / d q_k at this frame.
  std::array<int, 3> u_index{{-1, -1, -1}};
  SimTK::Vec3 dp_B_dq{0};
  bool moves() const { return u_index[0] >= 0 || u_index[1] >= 0 || u_index[2] >= 0; }
};

/// The coordinate dependence of one path point (ConditionalPathPoint /
/// MovingPathPoint; see the header comment).
struct PathPointMotion {
  int condition_q = -1;                   ///< q index of the condition coordinate; -1: always present
  double condition_min = 0, condition_max = 0;
  std::array<models::FunctionPtr, 3> functions;  ///< null: component fixed at Station::p_B[k]
  std::array<int, 3> q_index{{-1, -1, -1}}, u_index{{-1, -1, -1}};
  std::array<double, 3> q_min{{0, 0, 0}}, q_max{{0, 0, 0}};  ///< the coordinates' ranges (clamp)
  bool isConditional() const { return condition_q >= 0; }
  bool isMoving() const { return functions[0] || functions[1] || functions[2]; }
};

/// A wrapping obstacle fixed on a body.
struct ObstacleDef {
  std::string name;             ///< wrap object name
  std::string pathwrap;         ///< PathWrap name
  SimTK::MobilizedBodyIndex body;
  SimTK::Transform X_BS;        ///< surface frame S in the body frame
  std::shared_ptr<const wrapping::Surface> surface;
  std::optional<SimTK::Vec3> hint_S;  ///< contact hint from OpenSim's quadrant, in S
  /// OpenSim WrapCylinder semantics (wrapping/opensim_cylinder.hpp; EngineOptions::
  /// opensim_cylinders). one_sided_axis 0 (x) / 1 (y) with one_sided_sign +-1: a
  /// quadrant-constrained cylinder of radius cylinder_radius, in the path only when
  /// OpenSim's rule says it wraps, and then forced onto that side; -1: two-sided.
  int one_sided_axis = -1;
  double one_sided_sign = 1;
  double cylinder_radius = 0;
  /// Half the cylinder's length [m]: a contact with both ends beyond it is left out
  /// (infinity: an infinite cylinder, or not a cylinder).
  double half_length = std::numeric_limits<double>::infinity();
};

/// Where an obstacle went and why (printed by the CLI, recorded in outputs).
struct WrapAssignment {
  std::string muscle, pathwrap, wrap_object;
  int segment = -1;         ///< 0-based: between path points segment+1 and segment+2 (1-based)
  bool from_range = false;  ///< true: OpenSim range, false: nearest at the default pose
  double distance = 0;      ///< [m] signed min distance segment-surface at the default pose
  std::string describe() const;
};

struct SegmentDef {
  int first_point = 0;            ///< segment joins points[first_point] and points[first_point+1]
  std::vector<int> obstacles;     ///< into MusclePathDef::obstacles, ordered along the segment
};

/// The constant description of one muscle path.
struct MusclePathDef {
  std::string muscle;
  std::vector<Station> points;         ///< origin .. insertion (moving points: location at the default pose)
  /// Per point (empty when every point is a fixed PathPoint).
  std::vector<PathPointMotion> motion;
  std::vector<ObstacleDef> obstacles;
  std::vector<SegmentDef> segments;    ///< one per consecutive point pair
  int numWrappedSegments() const;
  bool hasVariablePoints() const { return !motion.empty(); }
};

/// Builds every muscle's path description. Surfaces: WrapCylinder -> infinite
/// NGV cylinder, WrapSphere -> sphere, WrapEllipsoid -> the wrapping module's
/// ellipsoid, WrapTorus -> not supported. An inactive wrap object, or a shape
/// makeSurface() cannot build, is left out with a message in `warnings`
/// (ModelError instead when `strict`). `default_state` must be realized to
/// Position (used for the assignment).
std::vector<MusclePathDef> buildMusclePaths(const Assembly& assembly, const SimTK::State& default_state,
                                            std::vector<WrapAssignment>* assignments,
                                            std::vector<std::string>* warnings, bool strict);

/// Surface for a wrap object; nullptr (and `why`) when the shape is not supported.
/// Throws ModelError naming the wrap object for invalid sizes.
std::shared_ptr<const wrapping::Surface> makeSurface(const models::WrapObject& w, const std::string& file,
                                                     std::string* why);

/// Contact hint in S from OpenSim's quadrant ("x" -> on the +x side, "-y" -> on
/// the -y side, "all" -> none). Throws ModelError for an unknown quadrant.
std::optional<SimTK::Vec3> quadrantHint(const models::WrapObject& w, const std::string& file);

/// Signature of the per-segment path solver (default: sinew::wrapping::solvePath).
using PathSolverFn = wrapping::PathSolution (*)(const wrapping::PathProblem&, wrapping::WarmStart&,
                                                const wrapping::SolverOptions&);

/// Mutable per-path solve state: warm starts and the latest solution.
struct MusclePathState {
  // Latest polyline of stations, origin .. insertion, with their ground positions.
  std::vector<Station> stations;
  std::vector<SimTK::Vec3> p_G;
  std::vector<char> straight;  ///< per polyline edge k (stations k -> k+1): 1 straight, 0 geodesic
  double length = 0;         ///< [m], Scholz2015 Eq. (74)
  double geodesic_length = 0;
  // Diagnostics of the latest solve (summed / maxed over wrapped segments).
  int iterations = 0;
  double path_error = 0;     ///< max ||eps||_inf over wrapped segments
  bool converged = true;
  std::vector<bool> in_contact;   ///< per obstacle (MusclePathDef::obstacles order)
  std::vector<char> wrap_skipped; ///< per obstacle: 1 when skipped (a segment end point inside it)
  std::string message;
  // One warm start per wrapped segment (indexed by segment).
  std::vector<wrapping::WarmStart> warm;
  std::vector<wrapping::PathProblem> problems;  // reused buffers
  std::vector<size_t> used_obstacles;           // per solve: segment obstacles not skipped (end point inside)
  std::vector<std::vector<size_t>> last_used;   // per segment: used_obstacles of the last solve (warm start valid)
  std::vector<char> off_cylinder;               // per solve: segment obstacles left out as beyond their length
  // Coordinate-dependent points (MusclePathDef::motion), per frame: the points with
  // their current location, which are present, and the merged segment buffer.
  std::vector<Station> points;
  std::vector<char> present;
  std::vector<int> present_points;  ///< indices of the present points, in order
  SegmentDef merged;
};

/// Solves one path at the state's configuration (state realized to Position).
/// Does not allocate once the buffers have their sizes (straight paths never).
void solveMusclePath(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state,
                     const MusclePathDef& def, MusclePathState& ps, PathSolverFn solver,
                     const wrapping::SolverOptions& options);

/// Scholz2015 Eq. (81): Ldot = sum e . (v_B - v_A) over straight segments, with
/// station velocities from the state (realized to Velocity) and the stations of
/// the latest solve.
double calcLengtheningSpeed(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state,
                            const MusclePathState& ps);

/// Every body's rotation and spatial velocity of one realized state, read once
/// (Simbody's per-call cache lookups dominate when many muscles share the
/// bodies, e.g. a moment-arm pass of 92 muscles).
struct BodyKinematics {
  std::vector<SimTK::Rotation> R_GB;
  std::vector<SimTK::SpatialVec> V_GB;  ///< angular, origin linear velocity in G
  const SimTK::Vector* u = nullptr;     ///< the state's speeds (moving points)
  void read(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state);
};

/// As above from a BodyKinematics of the same state; the same arithmetic as
/// MobilizedBody::findStationVelocityInGround, so the same result to the bit.
double calcLengtheningSpeed(const BodyKinematics& bk, const MusclePathState& ps);

/// Applies tension T [N] along the solved path: +T e at A on A's body and -T e at
/// B on B's body for each straight segment A->B (Scholz2015 Eq. 81 dual).
/// With MovingPathPoints, applyMuscleMobilityForces adds the rest of it.
void applyMuscleTension(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state,
                        const MusclePathState& ps, double tension,
                        SimTK::Vector_<SimTK::SpatialVec>& bodyForces);

/// The dual of a moving point's motion in its body: for each straight segment
/// A->B with a MovingPathPoint end, mobilityForces[u_k] += T e . (R_GA dp_A/dq_k)
/// at A and -= T e . (R_GB dp_B/dq_k) at B (also within one body). With
/// applyMuscleTension the generalized force is R * T exactly. Nothing for paths
/// without moving points.
void applyMuscleMobilityForces(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state,
                               const MusclePathState& ps, double tension, SimTK::Vector& mobilityForces);

}  // namespace sinew::engine
