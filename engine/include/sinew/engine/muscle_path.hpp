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
#pragma once

#include <sinew/engine/assembly.hpp>
#include <sinew/wrapping/path.hpp>

#include <Simbody.h>

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace sinew::engine {

/// A point fixed on a mobilized body.
struct Station {
  SimTK::MobilizedBodyIndex body;
  SimTK::Vec3 p_B;  ///< [m] in the body frame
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
  std::vector<Station> points;         ///< origin .. insertion
  std::vector<ObstacleDef> obstacles;
  std::vector<SegmentDef> segments;    ///< one per consecutive point pair
  int numWrappedSegments() const;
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
  std::string message;
  // One warm start per wrapped segment (indexed by segment).
  std::vector<wrapping::WarmStart> warm;
  std::vector<wrapping::PathProblem> problems;  // reused buffers
  std::vector<size_t> used_obstacles;           // per solve: segment obstacles not skipped (end point inside)
  std::vector<std::vector<size_t>> last_used;   // per segment: used_obstacles of the last solve (warm start valid)
  std::vector<char> off_cylinder;               // per solve: segment obstacles left out as beyond their length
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

/// Applies tension T [N] along the solved path: +T e at A on A's body and -T e at
/// B on B's body for each straight segment A->B (Scholz2015 Eq. 81 dual).
void applyMuscleTension(const SimTK::SimbodyMatterSubsystem& matter, const SimTK::State& state,
                        const MusclePathState& ps, double tension,
                        SimTK::Vector_<SimTK::SpatialVec>& bodyForces);

}  // namespace sinew::engine
