// .osim document level: <OpenSimDocument Version>, <Model> name, units,
// gravity, markers, the sets sinew does not model (warned about or rejected),
// the separate actuator files, and Model's lookup helpers.
#include <cmath>
#include <functional>
#include <set>

#include <sinew/models/io.hpp>
#include "osim_reader.hpp"
#include "sinew/models/errors.hpp"
#include "sinew/models/model.hpp"

namespace sinew::models {
namespace {

using detail::XmlContext;

// Format versions of the arm26 copies this reader was checked against.
constexpr int kOldestTestedVersion = 10901;
constexpr int kNewestTestedVersion = 40000;

// Length of the valid UTF-8 sequence at s[i] (RFC 3629: no overlongs, no
// surrogates, <= U+10FFFF), 0 if invalid.
size_t utf8SequenceLength(const std::string& s, size_t i) {
  const auto b = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned c = b(i);
  if (c < 0x80) return 1;
  size_t n = c >= 0xC2 && c <= 0xDF ? 2 : c >= 0xE0 && c <= 0xEF ? 3 : c >= 0xF0 && c <= 0xF4 ? 4 : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((b(i + k) & 0xC0) != 0x80) return 0;
  const unsigned c1 = b(i + 1);
  if ((c == 0xE0 && c1 < 0xA0) || (c == 0xED && c1 > 0x9F) || (c == 0xF0 && c1 < 0x90) || (c == 0xF4 && c1 > 0x8F))
    return 0;
  return n;
}

// pugixml passes UTF-8 bytes through unchecked; names and values end up in
// JSON and .sto labels, so invalid UTF-8 is rejected here (found by fuzz_osim).
void checkUtf8(pugi::xml_document& doc, const std::string& text, const std::string& source) {
  auto valid = [](const char* p) {
    const std::string v(p);
    for (size_t i = 0; i < v.size();) {
      const size_t n = utf8SequenceLength(v, i);
      if (n == 0) return false;
      i += n;
    }
    return true;
  };
  struct Walker : pugi::xml_tree_walker {
    std::function<bool(const char*)> ok;
    pugi::xml_node bad;
    bool for_each(pugi::xml_node& n) override {
      if (n.type() == pugi::node_comment) return true;  // never read: any bytes allowed
      bool good = ok(n.name()) && ok(n.value());
      for (const pugi::xml_attribute& a : n.attributes()) good = good && ok(a.name()) && ok(a.value());
      if (!good) bad = n;
      return good;
    }
  } w;
  w.ok = valid;
  doc.traverse(w);
  if (!w.bad) return;
  int line = 1;
  const ptrdiff_t off = w.bad.offset_debug();
  for (ptrdiff_t i = 0; i < off && i < static_cast<ptrdiff_t>(text.size()); ++i) line += text[static_cast<size_t>(i)] == '\n';
  const pugi::xml_node el = w.bad.type() == pugi::node_element ? w.bad : w.bad.parent();
  const std::string name = valid(el.name()) ? std::string(el.name()).substr(0, 64) : "?";
  throw ParseError(source + ":" + std::to_string(line) + ": invalid UTF-8 in <" + name + "> (expected UTF-8 text)");
}

pugi::xml_document parseXml(const std::string& text, const std::string& source) {
  pugi::xml_document doc;
  const pugi::xml_parse_result res = doc.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_auto);
  if (!res) {
    int line = 1;
    for (ptrdiff_t i = 0; i < res.offset && i < static_cast<ptrdiff_t>(text.size()); ++i) line += text[static_cast<size_t>(i)] == '\n';
    if (res.status == pugi::status_no_document_element) {
      throw ParseError(source + ": no XML element found (expected an OpenSim XML document, e.g. an .osim file)");
    }
    throw ParseError(source + ":" + std::to_string(line) + ": malformed XML: " + res.description());
  }
  checkUtf8(doc, text, source);
  return doc;
}

void readMarkers(XmlContext& ctx, const pugi::xml_node& set, Model& model) {
  std::set<std::string> names;
  for (const pugi::xml_node& el : detail::setObjects(set)) {
    if (std::string(el.name()) != "Marker") ctx.fail(el, std::string("unsupported marker type <") + el.name() + ">");
    Marker m;
    m.name = el.attribute("name").value();
    if (!names.insert(m.name).second) ctx.fail(el, "duplicate marker name '" + m.name + "'");
    const pugi::xml_node frame = detail::firstChildOf(el, {"socket_parent_frame", "body"});
    if (!frame) ctx.fail(el, "expected <socket_parent_frame> or <body> naming the marker's body");
    m.body = detail::resolveBody(ctx, frame, ctx.toText(frame), model);
    m.location = ctx.childVec3(el, "location", {0, 0, 0});
    detail::warnUnhandledChildren(ctx, el, {"socket_parent_frame", "body", "location", "fixed"}, "Marker");
    model.markers.push_back(std::move(m));
  }
}

// Model-level elements: units must be SI; sets sinew does not model are
// warned about.
void checkModelLevel(XmlContext& ctx, const pugi::xml_node& m) {
  if (const pugi::xml_node u = m.child("length_units")) {
    const std::string v = detail::lowerCopy(ctx.toText(u));
    if (v != "meters" && v != "m" && v != "meter") ctx.fail(u, "expected length_units meters, got '" + ctx.toText(u) + "'");
  }
  if (const pugi::xml_node u = m.child("force_units")) {
    const std::string v = detail::lowerCopy(ctx.toText(u));
    if (v != "n" && v != "newtons" && v != "newton") ctx.fail(u, "expected force_units N, got '" + ctx.toText(u) + "'");
  }
  for (const char* set : {"ContactGeometrySet", "ControllerSet", "ProbeSet", "ComponentSet"}) {
    for (const pugi::xml_node& el : detail::setObjects(m.child(set))) {
      ctx.warn(std::string(set) + ": ignored <" + el.name() + "> '" + el.attribute("name").value() +
               "' (not modelled by sinew)");
    }
  }
  if (m.child("defaults").first_child()) ctx.warn("<defaults> block ignored (explicit properties and OpenSim 4 defaults used)");
  for (pugi::xml_node c = m.first_child(); c; c = c.next_sibling()) {
    if (c.type() == pugi::node_element && c.attribute("file")) {
      ctx.fail(c, std::string("<") + c.name() + " file=...> includes of other files are unsupported");
    }
  }
  detail::warnUnhandledChildren(ctx, m,
                                {"Ground", "gravity", "length_units", "force_units", "BodySet", "JointSet", "ForceSet",
                                 "MarkerSet", "ConstraintSet", "ContactGeometrySet", "ControllerSet", "ProbeSet",
                                 "ComponentSet", "defaults"},
                                "Model");
}

}  // namespace

const Body* Model::findBody(const std::string& n) const {
  for (const auto& b : bodies) {
    if (b.name == n) return &b;
  }
  return nullptr;
}

const WrapObject* Model::findWrapObject(const std::string& n) const {
  for (const auto& w : wrap_objects) {
    if (w.name == n) return &w;
  }
  return nullptr;
}

const Muscle* Model::findMuscle(const std::string& n) const {
  for (const auto& m : muscles) {
    if (m.name == n) return &m;
  }
  return nullptr;
}

std::vector<const Coordinate*> Joint::allCoordinates() const {
  std::vector<const Coordinate*> out;
  if (coordinate) out.push_back(&*coordinate);
  for (const auto& c : coordinates) out.push_back(&c);
  return out;
}

std::vector<const Coordinate*> Model::coordinates() const {
  std::vector<const Coordinate*> out;
  for (const auto& j : joints) {
    for (const Coordinate* c : j.allCoordinates()) out.push_back(c);
  }
  return out;
}

std::vector<std::string> Model::rotationalCoordinateNames() const {
  std::vector<std::string> out;
  for (const Coordinate* c : coordinates()) {
    if (c->rotational) out.push_back(c->name);
  }
  return out;
}

Model readOsimString(const std::string& xml, const std::string& source_name) {
  const pugi::xml_document doc = parseXml(xml, source_name);
  XmlContext ctx(source_name, xml);
  const pugi::xml_node root = doc.document_element();
  if (std::string(root.name()) != "OpenSimDocument") {
    ctx.fail(root, std::string("expected root element <OpenSimDocument>, got <") + root.name() + ">");
  }
  const pugi::xml_node model_el = root.child("Model");
  if (!model_el) ctx.fail(root, "expected a <Model> element, found none");

  Model model;
  model.source_file = source_name;
  model.name = model_el.attribute("name").value();
  const std::string version = root.attribute("Version").value();
  char* end = nullptr;
  const long v = std::strtol(version.c_str(), &end, 10);
  if (version.empty() || *end != '\0' || v <= 0) {
    ctx.fail(root, "expected a numeric Version attribute (e.g. Version=\"40000\"), got '" + version + "'");
  }
  model.format_version = static_cast<int>(v);
  if (v < kOldestTestedVersion || v > kNewestTestedVersion) {
    ctx.warn("format version " + version + " is outside the tested range " + std::to_string(kOldestTestedVersion) +
             "..." + std::to_string(kNewestTestedVersion));
  }
  if (const pugi::xml_node g = model_el.child("gravity")) model.gravity = ctx.toVec3(g);

  checkModelLevel(ctx, model_el);
  detail::readBodiesAndJoints(ctx, model_el, model);
  detail::readConstraintSet(ctx, model_el.child("ConstraintSet"), model);
  detail::readForceSet(ctx, model_el.child("ForceSet"), model);
  readMarkers(ctx, model_el.child("MarkerSet"), model);
  model.warnings = ctx.takeWarnings();
  return model;
}

Model readOsim(const std::string& path) { return readOsimString(readTextFile(path), path); }

namespace detail {
// One <PointActuator> or <TorqueActuator> (bodies checked against `model`);
// defined below, also used by the model's ForceSet (osim_forces.cpp).
BodyActuator readBodyActuator(XmlContext& ctx, const pugi::xml_node& el, const Model& model);
}  // namespace detail

namespace {

// The actuator set element of a separate actuator file (<OpenSimDocument><ForceSet>
// or a bare <ActuatorSet>/<ForceSet> root).
pugi::xml_node actuatorSet(XmlContext& ctx, const pugi::xml_document& doc) {
  pugi::xml_node set = doc.document_element();
  if (std::string(set.name()) == "OpenSimDocument") {
    set = detail::firstChildOf(set, {"ForceSet", "ActuatorSet"});
    if (!set) ctx.fail(doc.document_element(), "expected a <ForceSet> element, found none");
  }
  const std::string root = set.name();
  if (root != "ForceSet" && root != "ActuatorSet") {
    ctx.fail(set, "expected root <OpenSimDocument>, <ForceSet> or <ActuatorSet>, got <" + root + ">");
  }
  return set;
}

bool isBodyActuatorType(const std::string& type) { return type == "PointActuator" || type == "TorqueActuator"; }

// CoordinateActuators and (when `body` is given, which needs `model`) Point/TorqueActuators.
std::vector<CoordinateActuator> readActuatorsImpl(const std::string& path, const Model* model,
                                                  std::vector<BodyActuator>* body) {
  const std::string text = readTextFile(path);
  const pugi::xml_document doc = parseXml(text, path);
  XmlContext ctx(path, text);
  const pugi::xml_node set = actuatorSet(ctx, doc);
  std::vector<CoordinateActuator> out;
  std::set<std::string> names;
  for (const pugi::xml_node& el : detail::setObjects(set)) {
    const std::string type = el.name();
    const std::string name = el.attribute("name").value();
    if (type == "CoordinateActuator") {
      out.push_back(detail::readCoordinateActuator(ctx, el, model));
    } else if (body && isBodyActuatorType(type)) {
      body->push_back(detail::readBodyActuator(ctx, el, *model));
    } else if (isBodyActuatorType(type)) {
      ctx.fail(el, "<" + type + "> '" + name +
                       "' is a body actuator: read this file with models::readActuatorFile (readActuators takes "
                       "CoordinateActuators only)");
    } else {
      ctx.fail(el, "unsupported actuator type <" + type + "> (expected CoordinateActuator" +
                       std::string(body ? ", PointActuator or TorqueActuator)" : ")"));
    }
    if (!names.insert(name).second) ctx.fail(el, "duplicate actuator name '" + name + "'");
  }
  return out;
}

}  // namespace

std::vector<CoordinateActuator> readActuators(const std::string& path) {
  return readActuatorsImpl(path, nullptr, nullptr);
}

std::vector<CoordinateActuator> readActuators(const std::string& path, const Model& model) {
  return readActuatorsImpl(path, &model, nullptr);
}

ActuatorFile readActuatorFile(const std::string& path, const Model& model) {
  ActuatorFile f;
  f.coordinate = readActuatorsImpl(path, &model, &f.body);
  return f;
}

namespace detail {

// OpenSim PointActuator (body, point, point_is_global, direction, force_is_global)
// and TorqueActuator (bodyA, bodyB, axis, torque_is_global); both: optimal_force,
// min/max_control, isDisabled/appliesForce. The direction is normalized, as
// OpenSim's UnitVec3(direction) does.
BodyActuator readBodyActuator(XmlContext& ctx, const pugi::xml_node& el, const Model& model) {
  BodyActuator a;
  const std::string type = el.name();
  a.name = el.attribute("name").value();
  if (a.name.empty()) ctx.fail(el, "expected a name attribute on the " + type);
  std::set<std::string> handled{"optimal_force", "min_control", "max_control", "appliesForce", "isDisabled"};
  const char* dir_tag = "direction";
  if (type == "PointActuator") {
    a.kind = BodyActuator::Kind::Point;
    const pugi::xml_node b = ctx.require(el, "body");
    a.body = resolveBody(ctx, b, ctx.toText(b), model);
    a.point = ctx.childVec3(el, "point", {0, 0, 0});
    a.point_is_global = ctx.childBool(el, "point_is_global", false);
    a.force_is_global = ctx.childBool(el, "force_is_global", false);
    handled.insert({"body", "point", "point_is_global", "direction", "force_is_global"});
  } else if (type == "TorqueActuator") {
    a.kind = BodyActuator::Kind::Torque;
    dir_tag = "axis";
    const pugi::xml_node b = ctx.require(el, "bodyA");
    a.body = resolveBody(ctx, b, ctx.toText(b), model);
    if (const pugi::xml_node bb = el.child("bodyB"); bb && !ctx.toText(bb).empty()) {
      a.body_b = resolveBody(ctx, bb, ctx.toText(bb), model);
      if (a.body_b == model.ground_name) a.body_b.clear();
    }
    a.force_is_global = ctx.childBool(el, "torque_is_global", true);
    handled.insert({"bodyA", "bodyB", "axis", "torque_is_global"});
  } else {
    ctx.fail(el, "expected <PointActuator> or <TorqueActuator>, got <" + type + ">");
  }
  if (a.body == model.ground_name) ctx.fail(el, type + " '" + a.name + "' acts on the ground");
  const Vec3 d = ctx.childVec3(el, dir_tag, {1, 0, 0});
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!(n > 0) || !std::isfinite(n))
    ctx.fail(el.child(dir_tag) ? el.child(dir_tag) : el, std::string("expected a non-zero <") + dir_tag + ">");
  a.direction = {d[0] / n, d[1] / n, d[2] / n};
  readActuatorControls(ctx, el, a.optimal_force, a.min_control, a.max_control, a.applies_force);
  warnUnhandledChildren(ctx, el, handled, type + " '" + a.name + "'");
  return a;
}

}  // namespace detail

}  // namespace sinew::models

namespace sinew::models {

const char* jointTypeName(JointType t) {
  switch (t) {
    case JointType::Weld: return "Weld";
    case JointType::Pin: return "Pin";
    case JointType::Slider: return "Slider";
    case JointType::Custom: return "Custom";
    case JointType::Ball: return "Ball";
    case JointType::Free: return "Free";
  }
  return "?";
}

const char* wrapShapeName(WrapShape s) {
  switch (s) {
    case WrapShape::Cylinder: return "WrapCylinder";
    case WrapShape::Sphere: return "WrapSphere";
    case WrapShape::Ellipsoid: return "WrapEllipsoid";
    case WrapShape::Torus: return "WrapTorus";
  }
  return "?";
}

const char* muscleTypeName(MuscleType t) {
  switch (t) {
    case MuscleType::Thelen2003: return "Thelen2003Muscle";
    case MuscleType::Millard2012Equilibrium: return "Millard2012EquilibriumMuscle";
    case MuscleType::Thelen2003Deprecated: return "Thelen2003Muscle_Deprecated";
  }
  return "?";
}

}  // namespace sinew::models
