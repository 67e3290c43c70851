// Plain description of a musculoskeletal model as read from an OpenSim .osim
// file. No Simbody types: the engine assembles a Simbody system from this.
// Units: SI (m, kg, kg·m², N, s, rad). All points/frames are expressed in the
// frame of the named body unless stated.
//
// Supported .osim subset (format versions 10901 ... 40500, both the OpenSim 4
// layout with <Ground>/<JointSet>/sockets and the older one with joints nested
// in bodies; docs/gait.md):
//  * Body: mass, mass_center, inertia (6 numbers or inertia_xx ... inertia_yz).
//  * WeldJoint, PinJoint (about Z), SliderJoint (along X), GimbalJoint,
//    UniversalJoint, PlanarJoint (as Custom joints of identity axes), CustomJoint: one
//    identity axis -> Pin/Slider, else JointType::Custom (up to six
//    TransformAxes, each a function (function.hpp) of at most one coordinate);
//    BallJoint, FreeJoint (JointType::Ball / Free: body-fixed X-Y-Z angles,
//    then translations in the parent frame; speeds are angular velocities).
//    Offset frames: 4.0 PhysicalOffsetFrames in the joint's <frames> or a body
//    directly; older location(_in_parent)/orientation(_in_parent).
//  * Coordinate: default_value, default_speed_value, range, clamped, locked.
//  * CoordinateCouplerConstraint (one independent coordinate, or several with a
//    MultivariatePolynomialFunction).
//  * Thelen2003Muscle, Millard2012EquilibriumMuscle (with the properties of its
//    four curves), CoordinateActuator, PointActuator,
//    TorqueActuator; PathPoint/MusclePoint, ConditionalPathPoint,
//    MovingPathPoint, PathWrap/MuscleWrap; WrapCylinder, WrapSphere,
//    WrapEllipsoid, WrapTorus; Marker; gravity.
// Rejected with ParseError: other joint, function and constraint types,
// reversed joints, other wrap object types, non-SI units, file includes.
// Ignored with an entry in Model::warnings: other force types, contact
// geometry, controllers, probes, components, prescribed coordinate motion,
// properties sinew does not use (e.g. pre-4.0 damping, Vmax0).
#pragma once

#include <sinew/models/function.hpp>
#include <sinew/muscles/millard2012.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace sinew::models {

using Vec3 = std::array<double, 3>;

// Stands for an unbounded limit (coordinate range, actuator control bounds);
// OpenSim's "infinity" is read as ±kUnbounded.
constexpr double kUnbounded = 1e300;

struct Body {
  std::string name;
  double mass = 0;               // [kg]
  Vec3 com{0, 0, 0};             // [m] in body frame
  std::array<double, 6> inertia{0, 0, 0, 0, 0, 0};  // about COM, body frame: Ixx Iyy Izz Ixy Ixz Iyz
};

// A frame fixed on a body: translation [m] and body-fixed X-Y-Z Euler angles [rad].
struct OffsetFrame {
  std::string name;   // OpenSim 4 name, e.g. "r_humerus_offset" (synthesized for old formats)
  std::string body;   // body the frame is attached to
  Vec3 translation{0, 0, 0};
  Vec3 orientation{0, 0, 0};
};

enum class JointType { Weld, Pin, Slider, Custom, Ball, Free };

struct Coordinate {
  std::string name;
  bool rotational = true;        // false: translational
  double default_value = 0;      // [rad] or [m]
  double default_speed = 0;
  double range_min = -kUnbounded, range_max = kUnbounded;
  bool clamped = false;
  bool locked = false;
  /// OpenSim <prescribed>true with a <prescribed_function> of time t [s]:
  /// q = f(t) (a Simbody PrescribedMotion constraint); null when not prescribed.
  FunctionPtr prescribed_function{};
};

// One slot of an OpenSim SpatialTransform (rotation1..3, translation1..3):
// displacement function(q) of at most one of the joint's coordinates about /
// along `axis` (expressed in the parent offset frame; rotations applied in
// order, each about its axis as carried by the previous ones, then the
// translations, as Simbody's MobilizedBody::FunctionBased defines them).
struct TransformAxis {
  std::string coordinate;   // empty: no coordinate (function is constant)
  Vec3 axis{1, 0, 0};
  FunctionPtr function;     // null: constant 0
};

// A joint. Weld, Pin and Slider have at most one coordinate (`coordinate`):
// for Pin the child rotates about `axis` (unit vector, expressed in the parent
// offset frame; equals child offset frame at q = 0); for Slider it translates
// along `axis`. A CustomJoint that is not one of those (several driven axes,
// non-identity functions, constant offsets) is JointType::Custom: its
// coordinates are `coordinates` (file order) and its motion `spatial`.
// BallJoint / FreeJoint (OpenSim: Simbody's Ball / Free with Euler angles):
// `coordinates` are the body-fixed X-Y-Z angles of the child offset frame in
// the parent one (Free: then the translation, expressed in the parent offset
// frame); the mobilizer's speeds are the angular velocity (and velocity) in the
// parent offset frame, not the coordinates' rates (docs/gait.md).
struct Joint {
  std::string name;
  JointType type = JointType::Weld;
  std::string source_type;       // OpenSim class name it came from (CustomJoint, PinJoint, ...)
  OffsetFrame parent_frame;      // on parent body
  OffsetFrame child_frame;       // on child body
  Vec3 axis{0, 0, 1};
  std::optional<Coordinate> coordinate;  // Weld/Pin/Slider
  std::vector<Coordinate> coordinates;   // Custom, Ball (3), Free (6)
  std::array<TransformAxis, 6> spatial;  // Custom only: rotation1..3, translation1..3

  // Every coordinate of the joint (either field), in joint order.
  std::vector<const Coordinate*> allCoordinates() const;
};

// OpenSim CoordinateCouplerConstraint: q_dependent = f(q_independent).
// With several independent coordinates f is a MultivariatePolynomialFunction
// (OpenSim's function of several variables): `multivariate`, `function` null.
struct CoordinateCoupler {
  std::string name;
  std::string dependent;     // dependent_coordinate_name
  std::string independent;   // the first of independent_coordinate_names
  std::vector<std::string> independents{};  // all independent_coordinate_names, file order
  FunctionPtr function;      // f of one independent coordinate (scale_factor included)
  MultivariatePolynomialPtr multivariate{};  // f of several (scale_factor included)

  /// Independent coordinate names (`independents`, or {independent} when empty).
  std::vector<std::string> independentNames() const;
  /// f(x), d f / d x_i, d^2 f / d x_i d x_j; x per independentNames().
  double value(const std::vector<double>& x) const;
  double partial(const std::vector<double>& x, int i) const;
  double partial2(const std::vector<double>& x, int i, int j) const;
};

enum class WrapShape { Cylinder, Sphere, Ellipsoid, Torus };

struct WrapObject {
  std::string name;
  WrapShape shape = WrapShape::Cylinder;
  std::string body;
  Vec3 translation{0, 0, 0};
  Vec3 xyz_body_rotation{0, 0, 0};   // body-fixed X-Y-Z Euler [rad]
  double radius = 0;                 // cylinder, sphere
  double length = 0;                 // cylinder (OpenSim only; NGV cylinders are infinite)
  Vec3 dimensions{0, 0, 0};          // ellipsoid radii
  double inner_radius = 0, outer_radius = 0;  // torus (OpenSim WrapTorus)
  std::string quadrant = "all";      // "all", "x", "-x", "y", "-y", "z", "-z"
  bool active = true;
};

// PathPoint; ConditionalPathPoint (present only while `condition_coordinate`
// lies in [condition_min, condition_max], OpenSim's closed range);
// MovingPathPoint (location[k] = location_functions[k](location_coordinates[k])
// where a function is set, else location[k]).
struct PathPoint {
  std::string name;
  std::string body;
  Vec3 location{0, 0, 0};
  std::string condition_coordinate;              // empty: always present
  double condition_min = 0, condition_max = 0;   // [rad or m]
  std::array<FunctionPtr, 3> location_functions; // null: fixed component
  std::array<std::string, 3> location_coordinates;

  bool isConditional() const { return !condition_coordinate.empty(); }
  bool isMoving() const { return location_functions[0] || location_functions[1] || location_functions[2]; }
};

struct PathWrap {
  std::string name;
  std::string wrap_object;
  std::string method = "hybrid";
  std::array<int, 2> range{-1, -1};  // 1-based path-point indices; -1 -1 = whole path
};

// Thelen2003Deprecated: OpenSim's Thelen2003Muscle_Deprecated (2.x/3.x formulation;
// muscles/thelen2003_deprecated.hpp).
enum class MuscleType { Thelen2003, Millard2012Equilibrium, Thelen2003Deprecated };

// Millard2012EquilibriumMuscle curve properties as the file gives them, OpenSim 4
// defaults otherwise; the optional ones (FiberForceLengthCurve stiffnesses and
// curviness, TendonForceLengthCurve stiffness, toe force and curviness) as
// OpenSim computes them from the strains when the file sets none. One struct
// with the muscles module (muscles/millard2012.hpp), which holds the defaults.
using MillardCurveProperties = muscles::MillardCurveParams;

// Hill muscle parameters; defaults are OpenSim 4.x class defaults
// (docs/arm26_model.md §5) used when the file omits a property.
struct MuscleParams {
  double max_isometric_force = 0;         // [N]
  double optimal_fiber_length = 0;        // [m]
  double tendon_slack_length = 0;         // [m]
  double pennation_angle_at_optimal = 0;  // [rad]
  double max_contraction_velocity = 10;   // [optimal fibre lengths / s]
  double activation_time_constant = 0.01;   // [s]
  double deactivation_time_constant = 0.04; // [s]
  double FmaxTendonStrain = 0.033;
  double FmaxMuscleStrain = 0.6;
  double KshapeActive = 0.5;
  double KshapePassive = 4.0;
  double Af = 0.3;
  double Flen = 1.8;
  double fv_linear_extrap_threshold = 0.95;
  double maximum_pennation_angle = 1.4706289056333368;  // acos(0.1)
  double minimum_activation = 0.01;
  double default_activation = 0.05;
  double default_fiber_length = 0.1;
  bool ignore_tendon_compliance = false;
  bool ignore_activation_dynamics = false;
  // Millard2012EquilibriumMuscle only (0 for Thelen2003Muscle).
  double fiber_damping = 0;                    // default 0.1
  double tendon_strain_at_one_norm_force = 0;  // TendonForceLengthCurve, default 0.049
  MillardCurveProperties millard;              // the four curves (tendon strain also above)
  // Thelen2003Muscle_Deprecated only (Vmax is max_contraction_velocity).
  double Vmax0 = 5.0;     // max shortening velocity at zero activation [l_opt / s]
  double damping = 0.05;  // normalised parallel damping of the fibre
};

struct Muscle {
  std::string name;
  MuscleType type = MuscleType::Thelen2003;
  MuscleParams params;
  double min_control = 0.01;   // defaults to minimum_activation when omitted
  double max_control = 1.0;
  bool applies_force = true;
  std::vector<PathPoint> path;      // ordered origin ... insertion
  std::vector<PathWrap> wraps;      // ordered as in the file
};

struct CoordinateActuator {
  std::string name;
  std::string coordinate;
  double optimal_force = 1;
  double min_control = -kUnbounded, max_control = kUnbounded;
  bool applies_force = true;
};

// OpenSim PointActuator / TorqueActuator (e.g. pelvis residuals): a force
// (or torque) of magnitude optimal_force * control along `direction`.
struct BodyActuator {
  enum class Kind { Point, Torque };
  std::string name;
  Kind kind = Kind::Point;
  std::string body;            // PointActuator: body; TorqueActuator: bodyA
  std::string body_b;          // TorqueActuator: bodyB (reaction), empty = ground
  Vec3 point{0, 0, 0};         // PointActuator: point [m]
  bool point_is_global = false;
  Vec3 direction{1, 0, 0};     // unit; PointActuator direction / TorqueActuator axis
  bool force_is_global = false;  // PointActuator force_is_global / TorqueActuator torque_is_global
  double optimal_force = 1;
  double min_control = -kUnbounded, max_control = kUnbounded;
  bool applies_force = true;
};

struct Marker {
  std::string name;
  std::string body;
  Vec3 location{0, 0, 0};
};

struct Model {
  std::string name;
  std::string source_file;
  int format_version = 0;         // OpenSimDocument Version (e.g. 40000)
  Vec3 gravity{0, -9.80665, 0};   // [m/s²] in ground
  std::string ground_name = "ground";
  std::vector<Body> bodies;       // excluding ground
  std::vector<Joint> joints;      // each joint's child is a body; listed parent-before-child (tree order)
  std::vector<Muscle> muscles;
  std::vector<CoordinateActuator> actuators;
  std::vector<BodyActuator> body_actuators;
  std::vector<CoordinateCoupler> couplers;
  std::vector<WrapObject> wrap_objects;
  std::vector<Marker> markers;
  std::vector<std::string> warnings;  // what was ignored or defaulted, printed by the CLI

  // Lookup helpers (nullptr if absent).
  const Body* findBody(const std::string& name) const;
  const WrapObject* findWrapObject(const std::string& name) const;
  const Muscle* findMuscle(const std::string& name) const;
  // Coordinates in multibody-tree order.
  std::vector<const Coordinate*> coordinates() const;
  // Names of the rotational coordinates (for convertToRadiansIfInDegrees).
  std::vector<std::string> rotationalCoordinateNames() const;
};

// Display names: "Weld"/"Pin"/"Slider", "WrapCylinder"/..., "Thelen2003Muscle"/...
const char* jointTypeName(JointType t);
const char* wrapShapeName(WrapShape s);
const char* muscleTypeName(MuscleType t);

// Reads an .osim file (format versions 10901 … 40000). Throws sinew::models::ParseError
// naming the file and XML element path on malformed input.
Model readOsim(const std::string& path);
Model readOsimString(const std::string& xml, const std::string& source_name);

// Reads a separate actuator file (<OpenSimDocument><ForceSet> or a bare
// <ActuatorSet>/<ForceSet> root, of CoordinateActuators). Other actuator types
// throw ParseError. The overload taking a model also checks that every
// actuator's coordinate exists in it.
std::vector<CoordinateActuator> readActuators(const std::string& path);
std::vector<CoordinateActuator> readActuators(const std::string& path, const Model& model);

// Every actuator of a separate actuator file (same roots as readActuators):
// CoordinateActuators and the body actuators PointActuator / TorqueActuator
// (e.g. OpenSim's gait2392_SO_Residual_Actuators.xml pelvis residuals). Coordinates
// and bodies are checked against `model`; other types throw ParseError.
struct ActuatorFile {
  std::vector<CoordinateActuator> coordinate;
  std::vector<BodyActuator> body;
};
ActuatorFile readActuatorFile(const std::string& path, const Model& model);

}  // namespace sinew::models
