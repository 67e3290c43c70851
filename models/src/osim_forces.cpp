// .osim forces: Thelen2003Muscle, Thelen2003Muscle_Deprecated and Millard2012EquilibriumMuscle (parameters,
// GeometryPath path points and path wraps) and CoordinateActuator. Property
// names of every format version are accepted (pennation_angle and Vmax of
// 1.x/2.x files; MusclePointSet/MuscleWrapSet of 1.x files). Properties the
// file omits take the OpenSim 4.x class defaults (docs/arm26_model.md §5).
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "osim_function.hpp"
#include "osim_reader.hpp"

namespace sinew::models::detail {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Millard2012EquilibriumMuscle defaults (OpenSim 4.x constructProperties).
constexpr double kMillardFiberDamping = 0.1;

std::string knownNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none)" : out;
}

// Coordinate named by a ConditionalPathPoint / MovingPathPoint: 4.0 socket path
// ("/jointset/knee_r/knee_angle_r", "../knee_angle_r": the last component) or a
// plain name (pre-4.0 <coordinate>, <x_coordinate>). Must be a coordinate of
// the model (coordinates are read before forces); fails at `el` otherwise.
std::string resolveCoordinate(const XmlContext& ctx, const pugi::xml_node& el, const Model& model) {
  const std::string ref = ctx.toText(el);
  const size_t slash = ref.find_last_of('/');
  std::string name = slash == std::string::npos ? ref : ref.substr(slash + 1);
  std::vector<std::string> known;
  for (const Coordinate* q : model.coordinates()) {
    if (q->name == name && !name.empty()) return name;
    known.push_back(q->name);
  }
  ctx.fail(el, "unknown coordinate reference '" + ref + "' (expected one of: " + knownNames(known) + ")");
}

// ConditionalPathPoint (1.x MuscleViaPoint): 4.0 <socket_coordinate>, 3.x
// <coordinate>, 1.x <coordinates>; <range> min max (OpenSim: in the path while
// min - 1e-5 <= q <= max + 1e-5, ConditionalPathPoint::isActive).
void readCondition(XmlContext& ctx, const pugi::xml_node& el, const Model& model, PathPoint& p) {
  const pugi::xml_node c = firstChildOf(el, {"socket_coordinate", "coordinate", "coordinates"});
  if (!c) ctx.fail(el, "expected <socket_coordinate> (or <coordinate>) naming the coordinate of the conditional point");
  p.condition_coordinate = resolveCoordinate(ctx, c, model);
  const pugi::xml_node r = ctx.require(el, "range");
  const std::vector<double> v = ctx.toDoubles(r, 2);
  p.condition_min = v[0];
  p.condition_max = v[1];
  if (p.condition_min > p.condition_max) ctx.fail(r, "expected range min <= max, got " + ctx.toText(r));
}

// MovingPathPoint (1.x MovingMusclePoint): per component k the function of
// <x_location> (1.x <XAttachment>) of the coordinate of <socket_x_coordinate>
// (pre-4.0 <x_coordinate>). As OpenSim 4 (MovingPathPoint derives from
// AbstractPathPoint, which has no location): a component without a function
// is OpenSim's default Constant(0); a component whose function has no
// coordinate is the function at 0 (MovingPathPoint::getLocation). A <location>
// element (pre-4.0 files) is ignored: the functions define the location.
void readMoving(XmlContext& ctx, const pugi::xml_node& el, const Model& model, PathPoint& p) {
  static const char* const kLocation[3] = {"x_location", "y_location", "z_location"};
  static const char* const kAttachment[3] = {"XAttachment", "YAttachment", "ZAttachment"};
  static const char* const kSocket[3] = {"socket_x_coordinate", "socket_y_coordinate", "socket_z_coordinate"};
  static const char* const kCoordinate[3] = {"x_coordinate", "y_coordinate", "z_coordinate"};
  p.location = {0, 0, 0};
  bool any = false;
  for (size_t k = 0; k < 3; ++k) {
    const pugi::xml_node holder = firstChildOf(el, {kLocation[k], kAttachment[k]});
    if (!holder) continue;
    const pugi::xml_node fn = functionChild(holder);
    if (!fn) ctx.fail(holder, std::string("expected a function element (e.g. <SimmSpline>) in <") + holder.name() + ">");
    FunctionPtr f = readFunction(ctx, fn);
    any = true;
    const pugi::xml_node c = firstChildOf(el, {kSocket[k], kCoordinate[k]});
    if (c && !ctx.toText(c).empty()) {
      p.location_coordinates[k] = resolveCoordinate(ctx, c, model);
      p.location_functions[k] = std::move(f);
    } else {
      p.location[k] = f->value(0.0);  // no coordinate: OpenSim evaluates at 0
    }
  }
  if (!any) ctx.fail(el, "expected <x_location>, <y_location> or <z_location> functions on the moving path point");
  if (el.child("location")) {
    ctx.warn("MovingPathPoint: <location> ignored (the x/y/z_location functions define the location, as in OpenSim 4)");
  }
}

std::vector<PathPoint> readPathPoints(XmlContext& ctx, const pugi::xml_node& set, const std::string& muscle,
                                      const Model& model) {
  std::vector<PathPoint> points;
  for (const pugi::xml_node& el : setObjects(set)) {
    const std::string type = el.name();
    const bool conditional = type == "ConditionalPathPoint" || type == "MuscleViaPoint";
    const bool moving = type == "MovingPathPoint" || type == "MovingMusclePoint";
    if (type != "PathPoint" && type != "MusclePoint" && !conditional && !moving) {
      ctx.fail(el, "unsupported path point type <" + type +
                       "> (expected PathPoint, ConditionalPathPoint or MovingPathPoint)");
    }
    PathPoint p;
    p.name = el.attribute("name").value();
    const pugi::xml_node frame = firstChildOf(el, {"socket_parent_frame", "body"});
    if (!frame) ctx.fail(el, "expected <socket_parent_frame> or <body> naming the path point's body");
    p.body = resolveBody(ctx, frame, ctx.toText(frame), model);
    if (moving) {
      readMoving(ctx, el, model, p);
    } else {
      p.location = ctx.toVec3(ctx.require(el, "location"));
      if (conditional) readCondition(ctx, el, model, p);
    }
    points.push_back(std::move(p));
  }
  if (points.size() < 2) {
    ctx.fail(set, "muscle '" + muscle + "': expected at least 2 path points, got " +
                                                std::to_string(points.size()));
  }
  return points;
}

std::vector<PathWrap> readPathWraps(XmlContext& ctx, const pugi::xml_node& set, size_t n_points, const Model& model) {
  std::vector<PathWrap> wraps;
  for (const pugi::xml_node& el : setObjects(set)) {
    const std::string type = el.name();
    if (type != "PathWrap" && type != "MuscleWrap") {
      ctx.fail(el, "unsupported path wrap type <" + type + "> (expected PathWrap)");
    }
    PathWrap w;
    w.name = el.attribute("name").value();
    if (w.name.empty()) w.name = wraps.empty() ? "pathwrap" : "pathwrap" + std::to_string(wraps.size() + 1);
    const pugi::xml_node obj = ctx.require(el, "wrap_object");
    w.wrap_object = ctx.toText(obj);
    if (!model.findWrapObject(w.wrap_object)) {
      std::vector<std::string> known;
      for (const auto& o : model.wrap_objects) known.push_back(o.name);
      ctx.fail(obj, "unknown wrap object reference '" + w.wrap_object + "' (expected one of: " + knownNames(known) + ")");
    }
    if (const pugi::xml_node m = el.child("method")) {
      w.method = lowerCopy(ctx.toText(m));
      if (w.method != "hybrid" && w.method != "midpoint" && w.method != "axial") {
        ctx.fail(m, "expected method hybrid, midpoint or axial, got '" + ctx.toText(m) + "'");
      }
    }
    if (const pugi::xml_node r = el.child("range")) {
      const std::vector<double> v = ctx.toDoubles(r, 2);
      for (int i = 0; i < 2; ++i) {
        const double k = v[static_cast<size_t>(i)];
        const bool valid = k == -1 || (k == std::floor(k) && k >= 1 && k <= static_cast<double>(n_points));
        if (!valid) {
          ctx.fail(r, "expected range entries -1 (whole path) or a 1-based path point index in 1.." +
                          std::to_string(n_points) + ", got " + ctx.toText(r));
        }
        w.range[static_cast<size_t>(i)] = static_cast<int>(k);
      }
      if (w.range[0] != -1 && w.range[1] != -1 && w.range[0] > w.range[1]) {
        ctx.fail(r, "expected range start <= end, got " + ctx.toText(r));
      }
    }
    wraps.push_back(std::move(w));
  }
  return wraps;
}

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// Reads a numeric muscle property into `target` (unchanged if absent) and
// remembers that it was handled.
struct PropertyReader {
  XmlContext& ctx;
  const pugi::xml_node& el;
  std::set<std::string>& handled;

  bool number(std::initializer_list<const char*> names, double& target) {
    for (const char* n : names) handled.insert(n);
    const pugi::xml_node c = firstChildOf(el, names);
    if (c) target = ctx.toDouble(c);
    return bool(c);
  }
  void flag(const char* name, bool& target) {
    handled.insert(name);
    if (const pugi::xml_node c = el.child(name)) target = ctx.toBool(c);
  }
  double check(const char* name, double v, double lo, double hi, bool lo_open = false) {
    const pugi::xml_node c = el.child(name);
    const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
    if (!ok) {
      const bool hi_inf = hi == std::numeric_limits<double>::infinity();
      const std::string range = std::string(lo_open ? "(" : "[") + fmt(lo) + ", " + (hi_inf ? "inf)" : fmt(hi) + "]");
      if (c) ctx.fail(c, std::string("expected ") + name + " in " + range + ", got " + ctx.toText(c));
      ctx.fail(el, std::string("expected ") + name + " in " + range + ", got " + fmt(v));
    }
    return v;
  }
};

// Millard2012EquilibriumMuscle's four curve objects (OpenSim 4 <ActiveForceLengthCurve
// name="...">; an OpenSim 3 file may wrap the object in a property element of
// the same name). Absent properties keep the OpenSim 4 defaults; the optional
// ones of FiberForceLengthCurve / TendonForceLengthCurve are all given or all
// computed from the strains as OpenSim's ensureCurveUpToDate does. Checks are
// OpenSim's (SmoothSegmentedFunctionFactory create*Curve, Millard's slopes near
// v_max); a violation fails at the property naming the muscle, curve and property.
// Curves: muscles/millard2012.hpp; [Millard2013] J. Biomech. Eng. 135(2):021005.
void readMillardCurves(XmlContext& ctx, const pugi::xml_node& el, const std::string& owner, MuscleParams& p) {
  constexpr double kSqrtEps = 1.4901161193847656e-08;
  MillardCurveProperties& c = p.millard;
  auto curveNode = [&](const char* curve) {
    pugi::xml_node n = el.child(curve);
    if (n && !n.attribute("name") && n.child(curve)) n = n.child(curve);
    return n;
  };
  // OpenSim's optional properties (FiberForceLengthCurve's and
  // TendonForceLengthCurve's stiffnesses, toe force and curviness): an empty
  // element is a property with no value, as OpenSim writes an unset optional
  // property (<stiffness_at_one_norm_force />), i.e. absent.
  auto given = [](const pugi::xml_node& n, const char* prop) {
    const pugi::xml_node v = n.child(prop);
    if (!v) return false;
    const std::string text = v.text().get();
    const bool blank = text.find_first_not_of(" \t\r\n") == std::string::npos;
    const std::string p = prop;
    return !(blank && (p == "stiffness_at_low_force" || p == "stiffness_at_one_norm_force" || p == "curviness" ||
                       p == "norm_force_at_toe_end"));
  };
  // Reads the listed properties of `curve`; warns about any other child.
  auto readCurve = [&](const char* curve, std::initializer_list<std::pair<const char*, double*>> props) {
    const pugi::xml_node n = curveNode(curve);
    std::set<std::string> names;
    for (const auto& [name, target] : props) {
      names.insert(name);
      if (given(n, name)) *target = ctx.toDouble(n.child(name));
    }
    if (n) warnUnhandledChildren(ctx, n, names, owner + " " + curve);
    return n;
  };
  // Fails at the property (or the curve / muscle element) unless `ok`.
  auto need = [&](bool ok, const pugi::xml_node& n, const char* curve, const char* prop, const std::string& expected,
                  double v) {
    if (ok) return;
    const pugi::xml_node at = n && n.child(prop) ? n.child(prop) : (n ? n : el);
    ctx.fail(at, owner + " " + curve + ": expected " + prop + " " + expected + ", got " + fmt(v));
  };

  auto& a = c.active_force_length;
  const char* A = "ActiveForceLengthCurve";
  const pugi::xml_node an = readCurve(A, {{"min_norm_active_fiber_length", &a.min_norm_active_fiber_length},
                                          {"transition_norm_fiber_length", &a.transition_norm_fiber_length},
                                          {"max_norm_active_fiber_length", &a.max_norm_active_fiber_length},
                                          {"shallow_ascending_slope", &a.shallow_ascending_slope},
                                          {"minimum_value", &a.minimum_value}});
  need(a.min_norm_active_fiber_length >= 0, an, A, "min_norm_active_fiber_length", ">= 0", a.min_norm_active_fiber_length);
  need(a.transition_norm_fiber_length > a.min_norm_active_fiber_length + kSqrtEps, an, A,
       "transition_norm_fiber_length", "> min_norm_active_fiber_length", a.transition_norm_fiber_length);
  need(a.transition_norm_fiber_length < 1 - kSqrtEps, an, A, "transition_norm_fiber_length", "< 1",
       a.transition_norm_fiber_length);
  need(a.max_norm_active_fiber_length > 1 + kSqrtEps, an, A, "max_norm_active_fiber_length", "> 1",
       a.max_norm_active_fiber_length);
  need(a.minimum_value >= 0, an, A, "minimum_value", ">= 0", a.minimum_value);
  const double slope_max = (1 - a.minimum_value) / (1 - a.transition_norm_fiber_length);
  need(a.shallow_ascending_slope >= 0 && a.shallow_ascending_slope < slope_max, an, A, "shallow_ascending_slope",
       "in [0, " + fmt(slope_max) + ")", a.shallow_ascending_slope);

  auto& v = c.force_velocity;
  const char* V = "ForceVelocityCurve";
  const pugi::xml_node vn = readCurve(V, {{"concentric_slope_at_vmax", &v.concentric_slope_at_vmax},
                                          {"concentric_slope_near_vmax", &v.concentric_slope_near_vmax},
                                          {"isometric_slope", &v.isometric_slope},
                                          {"eccentric_slope_at_vmax", &v.eccentric_slope_at_vmax},
                                          {"eccentric_slope_near_vmax", &v.eccentric_slope_near_vmax},
                                          {"max_eccentric_velocity_force_multiplier",
                                           &v.max_eccentric_velocity_force_multiplier},
                                          {"concentric_curviness", &v.concentric_curviness},
                                          {"eccentric_curviness", &v.eccentric_curviness}});
  const double fmax = v.max_eccentric_velocity_force_multiplier;
  need(fmax > 1, vn, V, "max_eccentric_velocity_force_multiplier", "> 1", fmax);
  need(v.concentric_slope_at_vmax >= 0 && v.concentric_slope_at_vmax < 1, vn, V, "concentric_slope_at_vmax",
       "in [0, 1)", v.concentric_slope_at_vmax);
  need(v.concentric_slope_near_vmax > v.concentric_slope_at_vmax && v.concentric_slope_near_vmax <= 1 &&
           v.concentric_slope_near_vmax >= kSqrtEps,
       vn, V, "concentric_slope_near_vmax", "in (concentric_slope_at_vmax, 1]", v.concentric_slope_near_vmax);
  need(v.isometric_slope > 1, vn, V, "isometric_slope", "> 1", v.isometric_slope);
  need(v.eccentric_slope_at_vmax >= 0 && v.eccentric_slope_at_vmax < fmax - 1, vn, V, "eccentric_slope_at_vmax",
       "in [0, max_eccentric_velocity_force_multiplier - 1)", v.eccentric_slope_at_vmax);
  need(v.eccentric_slope_near_vmax >= v.eccentric_slope_at_vmax && v.eccentric_slope_near_vmax < fmax - 1 &&
           v.eccentric_slope_near_vmax >= kSqrtEps,
       vn, V, "eccentric_slope_near_vmax", "in [eccentric_slope_at_vmax, max_eccentric_velocity_force_multiplier - 1)",
       v.eccentric_slope_near_vmax);
  need(v.concentric_curviness >= 0 && v.concentric_curviness <= 1, vn, V, "concentric_curviness", "in [0, 1]",
       v.concentric_curviness);
  need(v.eccentric_curviness >= 0 && v.eccentric_curviness <= 1, vn, V, "eccentric_curviness", "in [0, 1]",
       v.eccentric_curviness);

  auto& f = c.fiber_force_length;
  const char* F = "FiberForceLengthCurve";
  const pugi::xml_node fn = readCurve(F, {{"strain_at_zero_force", &f.strain_at_zero_force},
                                          {"strain_at_one_norm_force", &f.strain_at_one_norm_force},
                                          {"stiffness_at_low_force", &f.stiffness_at_low_force},
                                          {"stiffness_at_one_norm_force", &f.stiffness_at_one_norm_force},
                                          {"curviness", &f.curviness}});
  need(f.strain_at_one_norm_force > f.strain_at_zero_force, fn, F, "strain_at_one_norm_force",
       "> strain_at_zero_force (" + fmt(f.strain_at_zero_force) + ")", f.strain_at_one_norm_force);
  // FiberForceLengthCurve::ensureCurveUpToDate: the optional properties all or none.
  const int f_given = int(given(fn, "stiffness_at_low_force")) + int(given(fn, "stiffness_at_one_norm_force")) +
                      int(given(fn, "curviness"));
  if (f_given == 0) {
    f.stiffness_at_one_norm_force =
        muscles::defaultFiberStiffnessAtOneNormForce(f.strain_at_zero_force, f.strain_at_one_norm_force);
    f.stiffness_at_low_force = muscles::kDefaultFiberStiffnessAtLowForce;
    f.curviness = muscles::kDefaultFiberCurviness;
  } else if (f_given != 3) {
    ctx.fail(fn, owner + " " + F + ": expected stiffness_at_low_force, stiffness_at_one_norm_force and curviness "
                 "all given or all absent (OpenSim computes them from the strains), got " + std::to_string(f_given) + " of 3");
  }
  const double k_lin = 1 / (f.strain_at_one_norm_force - f.strain_at_zero_force);
  need(f.stiffness_at_one_norm_force > k_lin, fn, F, "stiffness_at_one_norm_force",
       "> 1/(strain_at_one_norm_force - strain_at_zero_force) = " + fmt(k_lin), f.stiffness_at_one_norm_force);
  need(f.stiffness_at_low_force > 0 && f.stiffness_at_low_force < k_lin, fn, F, "stiffness_at_low_force",
       "in (0, " + fmt(k_lin) + ")", f.stiffness_at_low_force);
  need(f.curviness >= 0 && f.curviness <= 1, fn, F, "curviness", "in [0, 1]", f.curviness);

  auto& t = c.tendon_force_length;
  const char* T = "TendonForceLengthCurve";
  const pugi::xml_node tn = readCurve(T, {{"strain_at_one_norm_force", &t.strain_at_one_norm_force},
                                          {"stiffness_at_one_norm_force", &t.stiffness_at_one_norm_force},
                                          {"norm_force_at_toe_end", &t.norm_force_at_toe_end},
                                          {"curviness", &t.curviness}});
  const int t_given = int(given(tn, "stiffness_at_one_norm_force")) + int(given(tn, "norm_force_at_toe_end")) +
                      int(given(tn, "curviness"));
  need(t.strain_at_one_norm_force > 0, tn, T, "strain_at_one_norm_force", "> 0", t.strain_at_one_norm_force);
  if (t_given == 0) {  // TendonForceLengthCurve::ensureCurveUpToDate
    t.stiffness_at_one_norm_force = muscles::defaultTendonStiffnessAtOneNormForce(t.strain_at_one_norm_force);
    t.norm_force_at_toe_end = muscles::kDefaultTendonNormForceAtToeEnd;
    t.curviness = muscles::kDefaultTendonCurviness;
  } else if (t_given != 3) {
    ctx.fail(tn, owner + " " + T + ": expected stiffness_at_one_norm_force, norm_force_at_toe_end and curviness "
                 "all given or all absent (OpenSim computes them from the strain), got " + std::to_string(t_given) + " of 3");
  }
  need(t.norm_force_at_toe_end > 0 && t.norm_force_at_toe_end < 1, tn, T, "norm_force_at_toe_end", "in (0, 1)",
       t.norm_force_at_toe_end);
  need(t.stiffness_at_one_norm_force > 1 / t.strain_at_one_norm_force, tn, T, "stiffness_at_one_norm_force",
       "> 1/strain_at_one_norm_force = " + fmt(1 / t.strain_at_one_norm_force), t.stiffness_at_one_norm_force);
  need(t.curviness >= 0 && t.curviness <= 1, tn, T, "curviness", "in [0, 1]", t.curviness);
  p.tendon_strain_at_one_norm_force = t.strain_at_one_norm_force;
}

Muscle readMuscle(XmlContext& ctx, const pugi::xml_node& el, const Model& model) {
  Muscle m;
  const std::string type = el.name();
  m.name = el.attribute("name").value();
  if (m.name.empty()) ctx.fail(el, "expected a name attribute on the muscle");
  m.type = type == "Thelen2003Muscle"              ? MuscleType::Thelen2003
           : type == "Thelen2003Muscle_Deprecated" ? MuscleType::Thelen2003Deprecated
                                                   : MuscleType::Millard2012Equilibrium;
  const bool deprecated = m.type == MuscleType::Thelen2003Deprecated;
  const std::string owner = type + " '" + m.name + "'";
  std::set<std::string> handled;
  PropertyReader r{ctx, el, handled};
  MuscleParams& p = m.params;
  constexpr double inf = std::numeric_limits<double>::infinity();

  // Path: 2.x-4.0 <GeometryPath>; 1.x MusclePointSet / MuscleWrapSet on the muscle.
  const pugi::xml_node gp = el.child("GeometryPath");
  const pugi::xml_node path_holder = gp ? gp : el;
  handled.insert({"GeometryPath", "MusclePointSet", "MuscleWrapSet"});
  const pugi::xml_node pp_set = firstChildOf(path_holder, {"PathPointSet", "MusclePointSet"});
  if (!pp_set) ctx.fail(el, "expected a GeometryPath with a PathPointSet");
  m.path = readPathPoints(ctx, pp_set, m.name, model);
  m.wraps = readPathWraps(ctx, firstChildOf(path_holder, {"PathWrapSet", "MuscleWrapSet"}), m.path.size(), model);
  if (gp) warnUnhandledChildren(ctx, gp, {"PathPointSet", "PathWrapSet"}, owner + " GeometryPath");

  // Hill parameters shared by both muscle types.
  for (const char* req : {"max_isometric_force", "optimal_fiber_length", "tendon_slack_length"}) {
    if (!el.child(req)) ctx.fail(el, std::string("expected a <") + req + "> element, found none");
  }
  r.number({"max_isometric_force"}, p.max_isometric_force);
  r.number({"optimal_fiber_length"}, p.optimal_fiber_length);
  r.number({"tendon_slack_length"}, p.tendon_slack_length);
  r.number({"pennation_angle_at_optimal", "pennation_angle"}, p.pennation_angle_at_optimal);
  r.number({"max_contraction_velocity", "Vmax"}, p.max_contraction_velocity);
  r.number({"activation_time_constant"}, p.activation_time_constant);
  r.number({"deactivation_time_constant"}, p.deactivation_time_constant);
  if (deprecated) p.minimum_activation = 0;  // ActivationFiberLengthMuscle_Deprecated: no activation floor
  r.number({"minimum_activation"}, p.minimum_activation);
  r.number({"default_activation"}, p.default_activation);
  r.flag("ignore_tendon_compliance", p.ignore_tendon_compliance);
  r.flag("ignore_activation_dynamics", p.ignore_activation_dynamics);

  // The Thelen 2003 curve properties both Thelen formulations share (Thelen 2003 Eqs. 1-3).
  auto readThelenCurves = [&] {
    r.number({"FmaxTendonStrain"}, p.FmaxTendonStrain);
    r.number({"FmaxMuscleStrain"}, p.FmaxMuscleStrain);
    r.number({"KshapeActive"}, p.KshapeActive);
    r.number({"KshapePassive"}, p.KshapePassive);
    r.number({"Af"}, p.Af);
    r.number({"Flen"}, p.Flen);
  };
  auto checkThelenCurves = [&] {
    r.check("FmaxTendonStrain", p.FmaxTendonStrain, 0, inf, true);
    r.check("FmaxMuscleStrain", p.FmaxMuscleStrain, 0, inf, true);
    r.check("KshapeActive", p.KshapeActive, 0, inf, true);
    r.check("KshapePassive", p.KshapePassive, 0, inf, true);
    r.check("Af", p.Af, 0, inf, true);
    r.check("Flen", p.Flen, 1, inf, true);
  };
  if (deprecated) {
    // Thelen2003Muscle_Deprecated (OpenSim Actuators/Thelen2003Muscle_Deprecated.cpp constructProperties).
    r.number({"Vmax0"}, p.Vmax0);
    r.number({"damping"}, p.damping);
    readThelenCurves();
    r.number({"default_fiber_length"}, p.default_fiber_length);
    r.check("Vmax0", p.Vmax0, 0, inf, true);
    r.check("damping", p.damping, 0, inf);
    checkThelenCurves();
    for (const char* ignored : {"ignore_tendon_compliance", "ignore_activation_dynamics", "maximum_pennation_angle"}) {
      handled.insert(ignored);
      if (el.child(ignored))
        ctx.warn(owner + ": <" + ignored + "> is not a Thelen2003Muscle_Deprecated property (ignored, as OpenSim)");
    }
    p.ignore_tendon_compliance = false;
    p.ignore_activation_dynamics = false;
    ctx.warn(owner + ": the deprecated formulation is used by forward simulation (sinew simulate); static "
             "optimization and muscle analysis use the Thelen2003Muscle rigid-tendon curves for it");
  } else if (m.type == MuscleType::Thelen2003) {
    readThelenCurves();
    r.number({"fv_linear_extrap_threshold"}, p.fv_linear_extrap_threshold);
    r.number({"maximum_pennation_angle"}, p.maximum_pennation_angle);
    r.number({"default_fiber_length"}, p.default_fiber_length);
    checkThelenCurves();
    r.check("fv_linear_extrap_threshold", p.fv_linear_extrap_threshold, 0, 1, true);
    r.check("maximum_pennation_angle", p.maximum_pennation_angle, 0, kPi / 2, true);
  } else {
    p.fiber_damping = kMillardFiberDamping;
    p.default_fiber_length = p.optimal_fiber_length;  // Millard default: l0
    r.number({"fiber_damping"}, p.fiber_damping);
    r.number({"maximum_pennation_angle"}, p.maximum_pennation_angle);
    r.number({"default_fiber_length"}, p.default_fiber_length);
    r.check("fiber_damping", p.fiber_damping, 0, inf);
    r.check("maximum_pennation_angle", p.maximum_pennation_angle, 0, kPi / 2);
    handled.insert({"ActiveForceLengthCurve", "ForceVelocityCurve", "FiberForceLengthCurve", "TendonForceLengthCurve"});
    readMillardCurves(ctx, el, owner, p);
    ctx.warn("Millard2012EquilibriumMuscle: static optimization and muscle analysis use its Millard 2012 curves "
             "(docs/muscles_millard.md); forward simulation (sinew simulate) still uses the Thelen 2003 formulation for it");
  }
  r.check("max_isometric_force", p.max_isometric_force, 0, inf);
  r.check("optimal_fiber_length", p.optimal_fiber_length, 0, inf, true);
  r.check("tendon_slack_length", p.tendon_slack_length, 0, inf);
  r.check(el.child("pennation_angle") ? "pennation_angle" : "pennation_angle_at_optimal", p.pennation_angle_at_optimal,
          0, kPi / 2);
  r.check(el.child("Vmax") && !el.child("max_contraction_velocity") ? "Vmax" : "max_contraction_velocity",
          p.max_contraction_velocity, 0, inf, true);
  r.check("activation_time_constant", p.activation_time_constant, 0, inf, true);
  r.check("deactivation_time_constant", p.deactivation_time_constant, 0, inf, true);
  r.check("minimum_activation", p.minimum_activation, 0, 1);
  r.check("default_activation", p.default_activation, 0, 1);

  if (m.type == MuscleType::Thelen2003 && p.minimum_activation < 0.01) {
    ctx.warn("Thelen2003Muscle: minimum_activation < 0.01 kept as read (OpenSim 4.x would reject it)");
  }
  // Controls: min_control defaults to minimum_activation (OpenSim 4).
  m.min_control = p.minimum_activation;
  r.number({"min_control"}, m.min_control);
  r.number({"max_control"}, m.max_control);
  if (m.max_control < m.min_control) {
    ctx.fail(el.child("max_control") ? el.child("max_control") : el,
             "expected max_control >= min_control (" + fmt(m.min_control) + ")");
  }
  handled.insert({"appliesForce", "isDisabled"});
  if (const pugi::xml_node a = el.child("appliesForce")) m.applies_force = ctx.toBool(a);
  if (const pugi::xml_node d = el.child("isDisabled")) m.applies_force = !ctx.toBool(d);

  // Properties of old formats that OpenSim 4's muscle model does not use.
  handled.insert({"optimal_force", "Vmax0", "damping", "muscle_model"});
  if (ctx.childDouble(el, "optimal_force", 1.0) != 1.0) {
    ctx.warn(owner + ": <optimal_force> " + ctx.childText(el, "optimal_force") + " ignored (muscle force is not scaled by it)");
  }
  for (const char* old : {"Vmax0", "damping", "muscle_model"}) {
    if (el.child(old)) ctx.warn(type + ": pre-4.0 property <" + old + "> ignored (not part of the OpenSim 4 model)");
  }
  warnUnhandledChildren(ctx, el, handled, owner);
  return m;
}

}  // namespace

void readActuatorControls(const XmlContext& ctx, const pugi::xml_node& el, double& optimal_force, double& min_control,
                          double& max_control, bool& applies_force) {
  optimal_force = ctx.childDouble(el, "optimal_force", 1.0);
  if (el.child("optimal_force")) requireNonNegative(ctx, el.child("optimal_force"), optimal_force, true, "optimal_force");
  // OpenSim writes unbounded controls as "infinity"; stored as ±kUnbounded.
  min_control = std::max(-kUnbounded, ctx.childDouble(el, "min_control", -kUnbounded, true));
  max_control = std::min(kUnbounded, ctx.childDouble(el, "max_control", kUnbounded, true));
  if (max_control < min_control) ctx.fail(el, "expected max_control >= min_control");
  if (const pugi::xml_node ap = el.child("appliesForce")) applies_force = ctx.toBool(ap);
  if (const pugi::xml_node d = el.child("isDisabled")) applies_force = !ctx.toBool(d);
}

CoordinateActuator readCoordinateActuator(XmlContext& ctx, const pugi::xml_node& el, const Model* model) {
  CoordinateActuator a;
  a.name = el.attribute("name").value();
  if (a.name.empty()) ctx.fail(el, "expected a name attribute on the CoordinateActuator");
  const pugi::xml_node c = ctx.require(el, "coordinate");
  a.coordinate = ctx.toText(c);
  if (model) {
    bool found = false;
    std::vector<std::string> known;
    for (const Coordinate* q : model->coordinates()) {
      known.push_back(q->name);
      found = found || q->name == a.coordinate;
    }
    if (!found) {
      ctx.fail(c, "unknown coordinate reference '" + a.coordinate + "' (expected one of: " + knownNames(known) + ")");
    }
  }
  readActuatorControls(ctx, el, a.optimal_force, a.min_control, a.max_control, a.applies_force);
  warnUnhandledChildren(ctx, el,
                        {"coordinate", "optimal_force", "min_control", "max_control", "appliesForce", "isDisabled"},
                        "CoordinateActuator '" + a.name + "'");
  return a;
}

BodyActuator readBodyActuator(XmlContext& ctx, const pugi::xml_node& el, const Model& model);  // osim_model.cpp

void readForceSet(XmlContext& ctx, const pugi::xml_node& force_set, Model& model) {
  std::set<std::string> names;
  for (const pugi::xml_node& el : setObjects(force_set)) {
    const std::string type = el.name();
    const std::string name = el.attribute("name").value();
    if (type == "Thelen2003Muscle" || type == "Thelen2003Muscle_Deprecated" || type == "Millard2012EquilibriumMuscle") {
      if (!names.insert(name).second) ctx.fail(el, "duplicate force name '" + name + "'");
      model.muscles.push_back(readMuscle(ctx, el, model));
    } else if (type == "CoordinateActuator") {
      if (!names.insert(name).second) ctx.fail(el, "duplicate force name '" + name + "'");
      model.actuators.push_back(readCoordinateActuator(ctx, el, &model));
    } else if (type == "PointActuator" || type == "TorqueActuator") {
      if (!names.insert(name).second) ctx.fail(el, "duplicate force name '" + name + "'");
      model.body_actuators.push_back(readBodyActuator(ctx, el, model));  // defined in osim_model.cpp
    } else {
      ctx.warn("ForceSet: ignored <" + type + "> '" + name +
               "' (unsupported force type: it applies no force in sinew; supported: Thelen2003Muscle, "
               "Thelen2003Muscle_Deprecated, Millard2012EquilibriumMuscle, CoordinateActuator, PointActuator, TorqueActuator)");
    }
  }
}

}  // namespace sinew::models::detail
