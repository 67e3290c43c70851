// .osim bodies, joints and coordinates, in both layouts:
//  * OpenSim 4 (Version 40000): <Ground>, <BodySet>, <JointSet> whose joints
//    own <frames> (PhysicalOffsetFrame with socket_parent) and name them in
//    socket_parent_frame / socket_child_frame;
//  * pre-4.0 (10901 ... 30000): the ground is the body without a joint; every
//    other body nests its joint (<Joint><CustomJoint>) with <parent_body>,
//    location_in_parent, orientation_in_parent, location, orientation. The
//    offset frames get the names OpenSim 4 gives them on conversion
//    ("<body>_offset").
// Supported joints: WeldJoint, PinJoint (about Z), SliderJoint (along X),
// CustomJoint (up to six TransformAxes, each a function of at most one of the
// joint's coordinates; Joint::spatial), GimbalJoint, UniversalJoint,
// PlanarJoint (as Custom joints), BallJoint and FreeJoint.
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "osim_function.hpp"
#include "osim_reader.hpp"

namespace sinew::models::detail {
namespace {

struct JointDraft {
  Joint joint;
  pugi::xml_node el;
};

std::vector<std::string> splitWords(const std::string& s) {
  std::istringstream ss(s);
  std::vector<std::string> out;
  std::string w;
  while (ss >> w) out.push_back(w);
  return out;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none)" : out;
}

// A body with no mass and no inertia on a joint with coordinates, and nothing
// massive below it, has a singular mass matrix: Simbody's accelerations and
// reactions come out NaN (reported against a temporary output file, issue 24).
void requireMassOnMovingSubtrees(const XmlContext& ctx, const std::map<std::string, pugi::xml_node>& body_els,
                                 const Model& model) {
  std::map<std::string, const Body*> bodies;
  for (const Body& b : model.bodies) bodies[b.name] = &b;
  std::multimap<std::string, std::string> children;
  for (const Joint& j : model.joints) children.emplace(j.parent_frame.body, j.child_frame.body);
  std::map<std::string, bool> massive;  // subtree has mass (memoised; the tree is acyclic after orderJoints)
  std::function<bool(const std::string&)> hasMass = [&](const std::string& name) {
    if (const auto m = massive.find(name); m != massive.end()) return m->second;
    const auto b = bodies.find(name);
    bool any = b != bodies.end() && b->second->mass > 0;
    for (auto [c, end] = children.equal_range(name); !any && c != end; ++c) any = hasMass(c->second);
    return massive[name] = any;
  };
  for (const Joint& j : model.joints) {
    const auto b = bodies.find(j.child_frame.body);
    if (b == bodies.end() || j.allCoordinates().empty() || hasMass(b->first)) continue;
    const auto el = body_els.find(b->first);
    if (el == body_els.end()) continue;
    ctx.fail(el->second, "body '" + b->first + "' and every body below it have zero mass, but joint '" + j.name +
                             "' moves it (a singular mass matrix; expected mass > 0 somewhere in that subtree, or "
                             "a WeldJoint)");
  }
}

Body readBody(const XmlContext& ctx, const pugi::xml_node& el) {
  Body b;
  b.name = el.attribute("name").value();
  if (b.name.empty()) ctx.fail(el, "expected a name attribute on the body");
  const pugi::xml_node mass = el.child("mass");
  b.mass = mass ? ctx.toDouble(mass) : 0.0;
  if (mass) requireNonNegative(ctx, mass, b.mass, false, "mass");
  b.com = ctx.childVec3(el, "mass_center", {0, 0, 0});
  if (const pugi::xml_node in = el.child("inertia")) {
    const std::vector<double> v = ctx.toDoubles(in, 6);
    std::copy(v.begin(), v.end(), b.inertia.begin());
    for (int i = 0; i < 3; ++i) requireNonNegative(ctx, in, b.inertia[i], false, "principal moment of inertia");
  } else {
    const char* names[6] = {"inertia_xx", "inertia_yy", "inertia_zz", "inertia_xy", "inertia_xz", "inertia_yz"};
    for (int i = 0; i < 6; ++i) {
      const pugi::xml_node c = el.child(names[i]);
      b.inertia[i] = c ? ctx.toDouble(c) : 0.0;
      if (c && i < 3) requireNonNegative(ctx, c, b.inertia[i], false, names[i]);
    }
  }
  // Simbody stores inertia per unit mass: a massless body cannot carry one
  // (it failed later as Simbody's "Internal bug detected", issue 24).
  if (b.mass == 0 && std::any_of(b.inertia.begin(), b.inertia.end(), [](double v) { return v != 0; }))
    ctx.fail(mass ? mass : el, "body '" + b.name +
                                   "': zero mass with a non-zero inertia (expected mass > 0, or all inertia zero)");
  return b;
}

Coordinate readCoordinate(XmlContext& ctx, const pugi::xml_node& el) {
  Coordinate c;
  c.name = el.attribute("name").value();
  if (c.name.empty()) ctx.fail(el, "expected a name attribute on the coordinate");
  c.default_value = ctx.childDouble(el, "default_value", 0.0);
  c.default_speed = ctx.childDouble(el, "default_speed_value", 0.0);
  if (const pugi::xml_node r = el.child("range")) {
    const std::vector<double> v = ctx.toDoubles(r, 2);
    if (v[0] > v[1]) ctx.fail(r, "expected range min <= max, got " + ctx.toText(r));
    c.range_min = v[0];
    c.range_max = v[1];
  }
  c.clamped = ctx.childBool(el, "clamped", false);
  c.locked = ctx.childBool(el, "locked", false);
  // OpenSim Coordinate: a <prescribed_function> (of time) makes a PrescribedMotion
  // constraint, enforced only with <prescribed>true; <prescribed>true without a
  // function is reset to false ("it cannot be prescribed").
  const pugi::xml_node pf = el.child("prescribed_function");
  const pugi::xml_node pfn = pf ? functionChild(pf) : pugi::xml_node();
  if (ctx.childBool(el, "prescribed", false)) {
    if (pfn) {
      c.prescribed_function = readFunction(ctx, pfn);
    } else {
      ctx.warn("Coordinate '" + c.name + "': <prescribed>true without a <prescribed_function>: not prescribed (as OpenSim)");
    }
  }
  warnUnhandledChildren(ctx, el,
                        {"default_value", "default_speed_value", "initial_value", "range", "clamped", "locked",
                         "motion_type", "prescribed_function", "prescribed", "is_free_to_satisfy_constraints"},
                        "Coordinate");
  return c;
}

// Checks an explicit <motion_type> against what the joint implies.
void checkMotionType(const XmlContext& ctx, const pugi::xml_node& coord_el, bool rotational) {
  const pugi::xml_node mt = coord_el.child("motion_type");
  if (!mt) return;
  const std::string t = lowerCopy(ctx.toText(mt));
  const std::string expected = rotational ? "rotational" : "translational";
  if (t != expected) ctx.fail(mt, "expected motion_type " + expected + " for this joint axis, got '" + t + "'");
}

// One TransformAxis as read: slot index 0..5 (rotation1..3, translation1..3).
struct AxisDraft {
  TransformAxis axis;
  pugi::xml_node el;
  bool present = false;
};

bool isIdentity(const FunctionPtr& f) {
  return f && f->typeName() == "LinearFunction" && f->value(0.0) == 0.0 && f->value(1.0) == 1.0;
}

bool isZeroConstant(const FunctionPtr& f) { return !f || (f->isConstant() && f->value(0.0) == 0.0); }

// Reads a CustomJoint SpatialTransform: all six slots (absent slots are
// constant 0). Axes of slots that move are normalised (OpenSim normalises them).
std::array<AxisDraft, 6> readSpatialTransform(const XmlContext& ctx, const pugi::xml_node& st) {
  static const char* kSlots[6] = {"rotation1", "rotation2", "rotation3", "translation1", "translation2", "translation3"};
  std::array<AxisDraft, 6> out;
  for (int k = 0; k < 6; ++k) out[size_t(k)].axis.axis = {k % 3 == 0 ? 1.0 : 0.0, k % 3 == 1 ? 1.0 : 0.0, k % 3 == 2 ? 1.0 : 0.0};
  for (pugi::xml_node ax = st.child("TransformAxis"); ax; ax = ax.next_sibling("TransformAxis")) {
    const std::string slot = ax.attribute("name").value();
    const auto* it = std::find_if(std::begin(kSlots), std::end(kSlots), [&](const char* n) { return slot == n; });
    if (it == std::end(kSlots)) ctx.fail(ax, "expected TransformAxis name rotation1..3 or translation1..3, got '" + slot + "'");
    AxisDraft& d = out[size_t(it - std::begin(kSlots))];
    if (d.present) ctx.fail(ax, "TransformAxis '" + slot + "' is given twice");
    d.present = true;
    d.el = ax;
    const pugi::xml_node axis_el = ctx.require(ax, "axis");
    d.axis.axis = ctx.toVec3(axis_el);
    const std::vector<std::string> coords = splitWords(ctx.childText(ax, "coordinates"));
    if (coords.size() > 1) {
      ctx.fail(ax, "TransformAxis driven by " + std::to_string(coords.size()) +
                       " coordinates is unsupported (expected at most one: OpenSim's function types are of one variable)");
    }
    const pugi::xml_node fn = functionChild(ax);
    if (fn) d.axis.function = readFunction(ctx, fn);
    if (coords.size() == 1) {
      d.axis.coordinate = coords[0];
      if (!fn) d.axis.function = makeLinear(1.0, 0.0);  // OpenSim's default for a driven axis
    } else if (d.axis.function && !d.axis.function->isConstant()) {
      ctx.fail(fn, "expected <Constant> (or a MultiplierFunction of one) for a TransformAxis without coordinate, got <" +
                       d.axis.function->typeName() + ">");
    }
  }
  return out;
}

// Custom joints: OpenSim normalises the axes of slots that move.
void normaliseMovingAxis(const XmlContext& ctx, AxisDraft& d) {
  if (d.axis.coordinate.empty() && isZeroConstant(d.axis.function)) return;
  double n = 0;
  for (double v : d.axis.axis) n += v * v;
  n = std::sqrt(n);
  if (!(n > 1e-12) || !std::isfinite(n)) ctx.fail(d.el.child("axis"), "expected a non-zero finite axis for a TransformAxis that moves");
  for (double& v : d.axis.axis) v /= n;
}

// Coordinates listed by a joint: 4.0 <coordinates>, older <CoordinateSet>.
std::vector<pugi::xml_node> coordinateElements(const pugi::xml_node& joint_el) {
  std::vector<pugi::xml_node> out;
  if (const pugi::xml_node c = joint_el.child("coordinates")) {
    for (pugi::xml_node e = c.child("Coordinate"); e; e = e.next_sibling("Coordinate")) out.push_back(e);
  }
  for (const pugi::xml_node& e : setObjects(joint_el.child("CoordinateSet"))) out.push_back(e);
  return out;
}

// A CustomJoint: one driven slot with the identity function and every other
// slot constant 0 stays a Pin/Slider (exactly the mobilizer the engine had
// before), no driven slot and no offset is a Weld, anything else is Custom.
void readCustomJoint(XmlContext& ctx, const pugi::xml_node& el, const std::vector<pugi::xml_node>& coord_els,
                     const std::vector<std::string>& coord_names, Joint& joint) {
  const pugi::xml_node st = ctx.require(el, "SpatialTransform");
  std::array<AxisDraft, 6> axes = readSpatialTransform(ctx, st);
  int driven = 0, moving = 0, simple = -1;
  for (int k = 0; k < 6; ++k) {
    const TransformAxis& a = axes[size_t(k)].axis;
    if (!a.coordinate.empty()) {
      ++driven;
      if (std::find(coord_names.begin(), coord_names.end(), a.coordinate) == coord_names.end()) {
        ctx.fail(axes[size_t(k)].el.child("coordinates"), "unknown coordinate reference '" + a.coordinate +
                                                              "' (expected one of the joint's coordinates: " +
                                                              joinNames(coord_names) + ")");
      }
      if (isIdentity(a.function)) simple = k;
    }
    if (!a.coordinate.empty() || !isZeroConstant(a.function)) ++moving;
  }
  if (moving == 0 && coord_els.empty()) {
    joint.type = JointType::Weld;
    return;
  }
  if (driven == 1 && moving == 1 && simple >= 0 && coord_els.size() == 1) {
    const bool rotational = simple < 3;
    // Only the driven axis must be unit: the constant-0 axes carry no motion
    // (arm26's rotation3 axes are unit only to 2.6e-6); used as given.
    // |axis| within kAxisNormaliseTolerance of 1 is normalised with a warning
    // (OpenSim hands the axis to Simbody, which makes it a UnitVec3): leg6dof9musc's
    // ankle_r axis '-0.105 -0.174 0.979' has |axis| = 0.99987. Farther off fails.
    normaliseNearUnitAxis(ctx, axes[size_t(simple)].el.child("axis"), axes[size_t(simple)].axis.axis, joint.name);
    checkMotionType(ctx, coord_els[0], rotational);
    Coordinate c = readCoordinate(ctx, coord_els[0]);
    c.rotational = rotational;
    joint.type = rotational ? JointType::Pin : JointType::Slider;
    joint.axis = axes[size_t(simple)].axis.axis;
    joint.coordinate = c;
    return;
  }
  joint.type = JointType::Custom;
  for (int k = 0; k < 6; ++k) {
    normaliseMovingAxis(ctx, axes[size_t(k)]);
    joint.spatial[size_t(k)] = axes[size_t(k)].axis;
  }
  for (const pugi::xml_node& ce : coord_els) {
    Coordinate c = readCoordinate(ctx, ce);
    // OpenSim: a coordinate driving any rotation is rotational (reported as
    // <coord>_moment), one driving only translations is translational.
    bool rot = false, used = false;
    for (int k = 0; k < 6; ++k) {
      if (axes[size_t(k)].axis.coordinate != c.name) continue;
      used = true;
      if (k < 3) rot = true;
    }
    if (!used) ctx.warn("CustomJoint '" + joint.name + "': coordinate '" + c.name + "' drives no TransformAxis");
    c.rotational = used ? rot : true;
    if (const pugi::xml_node mt = ce.child("motion_type"); mt && used) checkMotionType(ctx, ce, rot);
    joint.coordinates.push_back(c);
  }
}

// GimbalJoint (body-fixed X-Y-Z rotations), UniversalJoint (X then Y),
// PlanarJoint (rotation about Z, translations along X and Y of the parent
// frame): OpenSim builds them on Simbody's Gimbal, Universal and Planar
// mobilizers, whose speeds are the coordinates' rates; the same motion is a
// Custom joint of identity axes (FunctionBased: body-fixed rotation sequence,
// translations in the parent frame).
void readFixedAxesJoint(XmlContext& ctx, const std::string& type, const std::vector<pugi::xml_node>& coord_els,
                        Joint& joint) {
  struct Slot {
    int slot;  // 0..2 rotation1..3, 3..5 translation1..3
    Vec3 axis;
  };
  std::vector<Slot> slots;
  if (type == "GimbalJoint") slots = {{0, {1, 0, 0}}, {1, {0, 1, 0}}, {2, {0, 0, 1}}};
  if (type == "UniversalJoint") slots = {{0, {1, 0, 0}}, {1, {0, 1, 0}}};
  if (type == "PlanarJoint") slots = {{0, {0, 0, 1}}, {3, {1, 0, 0}}, {4, {0, 1, 0}}};
  if (coord_els.size() != slots.size()) {
    ctx.fail(coord_els.empty() ? pugi::xml_node() : coord_els[0].parent(),
             type + " expects " + std::to_string(slots.size()) + " coordinates, got " + std::to_string(coord_els.size()));
  }
  joint.type = JointType::Custom;
  // Unused slots: constant 0 about / along the remaining unit axes.
  joint.spatial[1].axis = {0, 1, 0};
  joint.spatial[2].axis = {0, 0, 1};
  joint.spatial[4].axis = {0, 1, 0};
  joint.spatial[5].axis = {0, 0, 1};
  if (type == "PlanarJoint") {
    joint.spatial[1].axis = {1, 0, 0};
    joint.spatial[2].axis = {0, 1, 0};
  }
  for (size_t k = 0; k < slots.size(); ++k) {
    const bool rotational = slots[k].slot < 3;
    checkMotionType(ctx, coord_els[k], rotational);
    Coordinate c = readCoordinate(ctx, coord_els[k]);
    c.rotational = rotational;
    TransformAxis& ax = joint.spatial[size_t(slots[k].slot)];
    ax.coordinate = c.name;
    ax.axis = slots[k].axis;
    ax.function = makeLinear(1.0, 0.0);
    joint.coordinates.push_back(c);
  }
}

// BallJoint (rotations X, Y, Z) and FreeJoint (the same, then translations X,
// Y, Z): OpenSim builds them on Simbody's Ball and Free mobilizers and sets
// Euler angles (Model::initializeState: setUseEulerAngles(true)), so the
// coordinates are the body-fixed X-Y-Z angles (then the translation in the
// parent offset frame); their speeds are w_FM (and v_FM) in the parent offset
// frame, which the engine maps from the coordinates' rates.
void readBallOrFreeJoint(XmlContext& ctx, const pugi::xml_node& el, const std::string& type,
                         const std::vector<pugi::xml_node>& coord_els, const std::vector<std::string>& coord_names,
                         Joint& joint) {
  const bool ball = type == "BallJoint";
  const size_t n = ball ? 3 : 6;
  if (coord_els.size() != n) {
    ctx.fail(el, type + " expects " + std::to_string(n) + " coordinates (" +
                     (ball ? "rotations X, Y, Z" : "rotations X, Y, Z, then translations X, Y, Z") + "), got " +
                     std::to_string(coord_els.size()) + " (" + joinNames(coord_names) + ")");
  }
  joint.type = ball ? JointType::Ball : JointType::Free;
  for (size_t k = 0; k < n; ++k) {
    const bool rotational = k < 3;
    checkMotionType(ctx, coord_els[k], rotational);
    Coordinate c = readCoordinate(ctx, coord_els[k]);
    c.rotational = rotational;
    joint.coordinates.push_back(c);
  }
}

// Fills type, axis and coordinate of `joint` from its XML (either layout).
void readJointKinematics(XmlContext& ctx, const pugi::xml_node& el, Joint& joint) {
  const std::string type = el.name();
  joint.source_type = type;
  if (ctx.childBool(el, "reverse", false)) ctx.fail(el.child("reverse"), "reversed joints are unsupported (expected reverse false)");
  const std::vector<pugi::xml_node> coord_els = coordinateElements(el);
  std::vector<std::string> coord_names;
  for (const auto& c : coord_els) coord_names.push_back(c.attribute("name").value());

  auto requireCoordinates = [&](size_t n) {
    if (coord_els.size() != n) {
      ctx.fail(el, type + " expects " + std::to_string(n) + " coordinate(s), got " + std::to_string(coord_els.size()) +
                       " (" + joinNames(coord_names) + ")");
    }
  };
  auto setCoordinate = [&](const pugi::xml_node& coord_el, bool rotational) {
    checkMotionType(ctx, coord_el, rotational);
    Coordinate c = readCoordinate(ctx, coord_el);
    c.rotational = rotational;
    joint.coordinate = c;
  };

  if (type == "WeldJoint") {
    requireCoordinates(0);
    joint.type = JointType::Weld;
  } else if (type == "PinJoint") {
    requireCoordinates(1);
    joint.type = JointType::Pin;
    joint.axis = {0, 0, 1};
    setCoordinate(coord_els[0], true);
  } else if (type == "SliderJoint") {
    requireCoordinates(1);
    joint.type = JointType::Slider;
    joint.axis = {1, 0, 0};
    setCoordinate(coord_els[0], false);
  } else if (type == "CustomJoint") {
    readCustomJoint(ctx, el, coord_els, coord_names, joint);
  } else if (type == "GimbalJoint" || type == "UniversalJoint" || type == "PlanarJoint") {
    readFixedAxesJoint(ctx, type, coord_els, joint);
  } else if (type == "BallJoint" || type == "FreeJoint") {
    readBallOrFreeJoint(ctx, el, type, coord_els, coord_names, joint);
  } else {
    ctx.fail(el, "unsupported joint type <" + type +
                     "> (supported: WeldJoint, PinJoint, SliderJoint, CustomJoint, GimbalJoint, UniversalJoint, "
                     "PlanarJoint, BallJoint, FreeJoint)");
  }
}

OffsetFrame readOffsetFrame4(const XmlContext& ctx, const pugi::xml_node& el, const Model& model) {
  if (std::string(el.name()) != "PhysicalOffsetFrame") {
    ctx.fail(el, std::string("unsupported frame type <") + el.name() + "> (expected PhysicalOffsetFrame)");
  }
  OffsetFrame f;
  f.name = el.attribute("name").value();
  const pugi::xml_node parent = ctx.require(el, "socket_parent");
  f.body = resolveBody(ctx, parent, ctx.toText(parent), model);
  f.translation = ctx.childVec3(el, "translation", {0, 0, 0});
  f.orientation = ctx.childVec3(el, "orientation", {0, 0, 0});
  return f;
}

// A 4.0 joint socket: one of the joint's own frames, or a body directly.
OffsetFrame resolveSocket4(const XmlContext& ctx, const pugi::xml_node& socket, const std::vector<OffsetFrame>& frames,
                           const Model& model) {
  const std::string ref = ctx.toText(socket);
  const std::string last = ref.substr(ref.find_last_of('/') == std::string::npos ? 0 : ref.find_last_of('/') + 1);
  for (const auto& f : frames) {
    if (f.name == ref || f.name == last) return f;
  }
  OffsetFrame direct;
  direct.body = resolveBody(ctx, socket, ref, model);
  direct.name = direct.body;
  return direct;
}

JointDraft readJoint4(XmlContext& ctx, const pugi::xml_node& el, const Model& model) {
  JointDraft d;
  d.el = el;
  d.joint.name = el.attribute("name").value();
  if (d.joint.name.empty()) ctx.fail(el, "expected a name attribute on the joint");
  std::vector<OffsetFrame> frames;
  for (pugi::xml_node f = el.child("frames").first_child(); f; f = f.next_sibling()) {
    if (f.type() == pugi::node_element) frames.push_back(readOffsetFrame4(ctx, f, model));
  }
  d.joint.parent_frame = resolveSocket4(ctx, ctx.require(el, "socket_parent_frame"), frames, model);
  d.joint.child_frame = resolveSocket4(ctx, ctx.require(el, "socket_child_frame"), frames, model);
  readJointKinematics(ctx, el, d.joint);
  warnUnhandledChildren(ctx, el,
                        {"socket_parent_frame", "socket_child_frame", "frames", "coordinates", "SpatialTransform",
                         "reverse"},
                        std::string(el.name()) + " '" + d.joint.name + "'");
  return d;
}

// Pre-4.0 joint nested in its child body.
JointDraft readJointOld(XmlContext& ctx, const pugi::xml_node& el, const std::string& child_body, const Model& model) {
  JointDraft d;
  d.el = el;
  d.joint.name = el.attribute("name").value();
  if (d.joint.name.empty()) d.joint.name = child_body + "_joint";
  const pugi::xml_node parent = ctx.require(el, "parent_body");
  const std::string parent_body = resolveBody(ctx, parent, ctx.toText(parent), model);
  d.joint.parent_frame = {parent_body + "_offset", parent_body, ctx.childVec3(el, "location_in_parent", {0, 0, 0}),
                          ctx.childVec3(el, "orientation_in_parent", {0, 0, 0})};
  d.joint.child_frame = {child_body + "_offset", child_body, ctx.childVec3(el, "location", {0, 0, 0}),
                         ctx.childVec3(el, "orientation", {0, 0, 0})};
  readJointKinematics(ctx, el, d.joint);
  warnUnhandledChildren(ctx, el,
                        {"parent_body", "location_in_parent", "orientation_in_parent", "location", "orientation",
                         "CoordinateSet", "SpatialTransform", "reverse"},
                        std::string(el.name()) + " '" + d.joint.name + "'");
  return d;
}

// Orders joints parent-before-child (stable: keeps file order where it can)
// and checks that the joints form a tree rooted at ground.
void orderJoints(const XmlContext& ctx, std::vector<JointDraft>& drafts, const std::map<std::string, pugi::xml_node>& body_els,
                 Model& model) {
  std::map<std::string, const JointDraft*> child_of;
  std::set<std::string> joint_names;
  for (const auto& d : drafts) {
    if (!joint_names.insert(d.joint.name).second) ctx.fail(d.el, "duplicate joint name '" + d.joint.name + "'");
    const std::string& child = d.joint.child_frame.body;
    if (child == model.ground_name) ctx.fail(d.el, "joint '" + d.joint.name + "' has the ground as its child body");
    if (child == d.joint.parent_frame.body) ctx.fail(d.el, "joint '" + d.joint.name + "' connects body '" + child + "' to itself");
    if (child_of.count(child)) {
      ctx.fail(d.el, "body '" + child + "' is already the child of joint '" + child_of[child]->joint.name +
                         "' (closed kinematic loops are unsupported)");
    }
    child_of[child] = &d;
  }
  for (const auto& b : model.bodies) {
    if (!child_of.count(b.name)) ctx.fail(body_els.at(b.name), "body '" + b.name + "' has no joint connecting it to the model");
  }
  std::set<std::string> placed = {model.ground_name};
  std::vector<bool> done(drafts.size(), false);
  for (size_t n = 0; n < drafts.size();) {
    bool progress = false;
    for (size_t i = 0; i < drafts.size(); ++i) {
      if (done[i] || !placed.count(drafts[i].joint.parent_frame.body)) continue;
      model.joints.push_back(drafts[i].joint);
      placed.insert(drafts[i].joint.child_frame.body);
      done[i] = true;
      progress = true;
      ++n;
    }
    if (!progress) {
      for (size_t i = 0; i < drafts.size(); ++i) {
        if (!done[i]) ctx.fail(drafts[i].el, "joint '" + drafts[i].joint.name + "' is part of a cycle not connected to ground");
      }
    }
  }
  std::set<std::string> coords;
  for (size_t i = 0; i < drafts.size(); ++i) {
    const auto& c = drafts[i].joint.coordinate;
    if (c && !coords.insert(c->name).second) ctx.fail(drafts[i].el, "duplicate coordinate name '" + c->name + "'");
  }
}

}  // namespace

void normaliseNearUnitAxis(XmlContext& ctx, const pugi::xml_node& el, Vec3& a, const std::string& joint) {
  const double norm = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  if (std::abs(norm - 1.0) <= kAxisUnitTolerance) return;
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > kAxisNormaliseTolerance) {
    std::ostringstream ss;
    ss << "expected a unit axis (|axis| = 1 within " << kAxisNormaliseTolerance << "), got '" << ctx.toText(el)
       << "' with |axis| = ";
    ss.precision(12);
    ss << norm;
    ctx.fail(el, ss.str());
  }
  for (int k = 0; k < 3; ++k) a[size_t(k)] /= norm;
  std::ostringstream ss;
  ss.precision(9);
  ss << "joint '" << joint << "': axis '" << ctx.toText(el) << "' has |axis| = " << norm
     << ", normalised to unit length (as OpenSim/Simbody do)";
  ctx.warn(ss.str());
}

void requireNonNegative(const XmlContext& ctx, const pugi::xml_node& el, double v, bool strictly_positive,
                        const std::string& what) {
  if (!std::isfinite(v) || v < 0 || (strictly_positive && v == 0)) {
    ctx.fail(el, "expected " + what + (strictly_positive ? " > 0" : " >= 0") + ", got " + ctx.toText(el));
  }
}

bool isBodyOrGround(const Model& model, const std::string& name) {
  return name == model.ground_name || model.findBody(name) != nullptr;
}

std::string resolveBody(const XmlContext& ctx, const pugi::xml_node& el, const std::string& ref, const Model& model) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : ref + "/") {
    if (c == '/') {
      if (!cur.empty() && cur != ".." && cur != ".") parts.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!parts.empty()) {
    const std::string& last = parts.back();
    const bool plain = parts.size() == 1 || (parts.size() == 2 && parts[0] == "bodyset");
    if (plain && isBodyOrGround(model, last)) return last;
  }
  std::vector<std::string> known = {model.ground_name};
  for (const auto& b : model.bodies) known.push_back(b.name);
  ctx.fail(el, "unknown body reference '" + ref + "' (expected one of: " + joinNames(known) + ")");
}

void readBodiesAndJoints(XmlContext& ctx, const pugi::xml_node& model_el, Model& model) {
  const bool layout4 = model_el.child("Ground") || model_el.child("JointSet");
  const pugi::xml_node body_set = model_el.child("BodySet");
  std::map<std::string, pugi::xml_node> body_els;
  std::vector<std::pair<pugi::xml_node, pugi::xml_node>> old_joints;  // (joint element, body element)
  bool have_ground = false;

  // Bodies first: joints, frames and wrap objects refer to them by name.
  if (layout4) {
    if (const pugi::xml_node g = model_el.child("Ground")) {
      model.ground_name = g.attribute("name").value();
      if (model.ground_name.empty()) model.ground_name = "ground";
    }
  }
  for (const pugi::xml_node& el : setObjects(body_set)) {
    if (std::string(el.name()) != "Body") ctx.fail(el, std::string("unsupported body type <") + el.name() + "> (expected Body)");
    pugi::xml_node joint_el;
    if (!layout4) {
      for (pugi::xml_node c = el.child("Joint").first_child(); c; c = c.next_sibling()) {
        if (c.type() == pugi::node_element) joint_el = c;
      }
      if (!joint_el) {  // the ground body of pre-4.0 files
        if (have_ground) {
          ctx.fail(el, "second body without a joint after ground '" + model.ground_name +
                           "' (expected exactly one ground body)");
        }
        have_ground = true;
        model.ground_name = el.attribute("name").value();
        body_els[model.ground_name] = el;
        if (ctx.childDouble(el, "mass", 0.0) != 0.0) ctx.warn("ground body '" + model.ground_name + "': mass ignored");
        continue;
      }
    }
    Body b = readBody(ctx, el);
    if (body_els.count(b.name) || b.name == model.ground_name) ctx.fail(el, "duplicate body name '" + b.name + "'");
    body_els[b.name] = el;
    if (joint_el) old_joints.emplace_back(joint_el, el);
    std::set<std::string> handled = {"mass", "mass_center", "inertia", "inertia_xx", "inertia_yy", "inertia_zz",
                                     "inertia_xy", "inertia_xz", "inertia_yz", "WrapObjectSet", "Joint"};
    if (el.child("components").first_child()) ctx.warn("Body '" + b.name + "': <components> ignored");
    handled.insert("components");
    warnUnhandledChildren(ctx, el, handled, "Body '" + b.name + "'");
    model.bodies.push_back(std::move(b));
  }
  if (!layout4 && !have_ground) {
    ctx.fail(body_set ? body_set : model_el, "no ground body (expected one body without a joint)");
  }

  // Wrap objects (ground's and every body's).
  if (layout4) readWrapObjectSet(ctx, model_el.child("Ground").child("WrapObjectSet"), model.ground_name, model);
  for (const pugi::xml_node& el : setObjects(body_set)) {
    readWrapObjectSet(ctx, el.child("WrapObjectSet"), el.attribute("name").value(), model);
  }

  // Joints.
  std::vector<JointDraft> drafts;
  if (layout4) {
    for (const pugi::xml_node& el : setObjects(model_el.child("JointSet"))) drafts.push_back(readJoint4(ctx, el, model));
  } else {
    for (const auto& [joint_el, body_el] : old_joints) {
      drafts.push_back(readJointOld(ctx, joint_el, body_el.attribute("name").value(), model));
    }
  }
  orderJoints(ctx, drafts, body_els, model);
  requireMassOnMovingSubtrees(ctx, body_els, model);
}

}  // namespace sinew::models::detail
