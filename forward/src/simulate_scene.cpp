// Scene JSON parser for `sinew simulate` (schema: docs/simulate.md).
#include <sinew/forward/simulate.hpp>

#include <sinew/models/errors.hpp>
#include <sinew/models/json_read.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace sinew::forward {

using namespace engine;  // forward/ builds on the engine's muscle paths and errors

namespace {

using nlohmann::json;

void checkKeys(const json& o, const std::string& where, const std::set<std::string>& allowed) {
  for (auto it = o.begin(); it != o.end(); ++it)
    if (!allowed.count(it.key())) {
      std::string known;
      for (const auto& k : allowed) known += (known.empty() ? "" : ", ") + k;
      throw SceneError(where + ": unknown field '" + it.key() + "' (expected one of: " + known + ")");
    }
}

// "<where>: <key>" at a file's top level ("scene.json: gravity"), "<where>.<key>"
// below an element that already names its place ("scene.json: bodies[0].mass").
std::string field(const std::string& where, const std::string& key) {
  return where + (where.find(": ") == std::string::npos ? ": " : ".") + key;
}

const json& member(const json& o, const std::string& key, const std::string& where) {
  if (!o.is_object() || !o.contains(key)) throw SceneError(where + ": missing field '" + key + "'");
  return o.at(key);
}

double number(const json& o, const std::string& key, const std::string& where) {
  const json& v = member(o, key, where);
  if (!v.is_number()) throw SceneError(field(where, key) + ": expected a number, got " + models::describeJson(v));
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw SceneError(field(where, key) + ": expected a finite number");
  return x;
}

double numberOr(const json& o, const std::string& key, const std::string& where, double fallback) {
  return o.contains(key) ? number(o, key, where) : fallback;
}

double nonNegative(const json& o, const std::string& key, const std::string& where, double fallback) {
  const double x = numberOr(o, key, where, fallback);
  if (x < 0) throw SceneError(field(where, key) + ": expected a number >= 0, got " + std::to_string(x));
  return x;
}

double positive(const json& o, const std::string& key, const std::string& where) {
  const double x = number(o, key, where);
  if (!(x > 0)) throw SceneError(field(where, key) + ": expected a positive number, got " + std::to_string(x));
  return x;
}

Eigen::Vector3d vector3(const json& o, const std::string& key, const std::string& where) {
  const json& v = member(o, key, where);
  if (!v.is_array() || v.size() != 3)
    throw SceneError(field(where, key) + ": expected an array of 3 numbers, got " + models::describeJson(v));
  Eigen::Vector3d out;
  for (std::size_t i = 0; i < 3; ++i) {
    if (!v[i].is_number() || !std::isfinite(v[i].get<double>()))
      throw SceneError(field(where, key) + "[" + std::to_string(i) + "]: expected a finite number, got " +
                          models::describeJson(v[i]));
    out[Eigen::Index(i)] = v[i].get<double>();
  }
  return out;
}

Eigen::Vector3d vector3Or(const json& o, const std::string& key, const std::string& where,
                          const Eigen::Vector3d& fallback) {
  return o.contains(key) ? vector3(o, key, where) : fallback;
}

std::string str(const json& o, const std::string& key, const std::string& where) {
  const json& v = member(o, key, where);
  if (!v.is_string() || v.get<std::string>().empty())
    throw SceneError(field(where, key) + ": expected a non-empty string, got " + models::describeJson(v));
  return v.get<std::string>();
}

bool boolean(const json& o, const std::string& key, const std::string& where, bool fallback) {
  if (!o.contains(key)) return fallback;
  if (!o.at(key).is_boolean()) throw SceneError(field(where, key) + ": expected true or false");
  return o.at(key).get<bool>();
}

// Body-fixed X-Y-Z Euler angles [rad] (as `sinew wrap` scenes and OpenSim).
Eigen::Matrix3d rotationXYZ(const Eigen::Vector3d& a) {
  return (Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

SimBodySpec parseBody(const json& b, const std::string& where) {
  if (!b.is_object()) throw SceneError(where + ": expected an object");
  SimBodySpec s;
  s.name = str(b, "name", where);
  if (s.name == "ground") throw SceneError(where + ".name: 'ground' is reserved");
  const std::string type = str(b, "type", where);
  if (type == "fixed") {
    s.kind = SimBodyKind::Fixed;
    checkKeys(b, where, {"name", "type", "position", "orientation", "mass"});
  } else if (type == "point_mass") {
    s.kind = SimBodyKind::PointMass;
    checkKeys(b, where, {"name", "type", "position", "velocity", "mass"});
    s.mass = positive(b, "mass", where);
    s.velocity = vector3Or(b, "velocity", where, Eigen::Vector3d::Zero());
  } else if (type == "prescribed") {
    s.kind = SimBodyKind::Prescribed;
    checkKeys(b, where, {"name", "type", "position", "orientation", "mass", "direction", "amplitude", "frequency",
                         "phase"});
    const Eigen::Vector3d d = vector3(b, "direction", where);
    if (d.norm() < 1e-12) throw SceneError(where + ".direction: expected a non-zero vector");
    s.direction = d.normalized();
    s.amplitude = number(b, "amplitude", where);
    s.frequency = nonNegative(b, "frequency", where, 0);
    s.phase = numberOr(b, "phase", where, 0);
  } else {
    throw SceneError(where + ".type: unknown body type '" + type + "' (expected fixed, point_mass, prescribed)");
  }
  if (b.contains("mass") && s.kind != SimBodyKind::PointMass) s.mass = positive(b, "mass", where);
  s.position = vector3Or(b, "position", where, Eigen::Vector3d::Zero());
  if (b.contains("orientation")) s.R_GB = rotationXYZ(vector3(b, "orientation", where));
  return s;
}

void requireKnownBody(const std::set<std::string>& body_names, const std::string& name, const std::string& where) {
  if (!body_names.count(name)) throw SceneError(where + ": unknown body '" + name + "'");
}

// "bodies": returns the body names, "ground" included.
std::set<std::string> parseBodies(const json& scene, const std::string& source, SimSceneSpec& spec) {
  std::set<std::string> body_names{"ground"};
  if (scene.contains("bodies")) {
    const json& bodies = scene.at("bodies");
    if (!bodies.is_array()) throw SceneError(source + ": bodies: expected an array");
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      const std::string where = source + ": bodies[" + std::to_string(i) + "]";
      SimBodySpec b = parseBody(bodies[i], where);
      if (!body_names.insert(b.name).second) throw SceneError(where + ".name: duplicate body '" + b.name + "'");
      spec.bodies.push_back(std::move(b));
    }
  }
  return body_names;
}

SimSurfaceSpec parseSurface(const json& o, const std::string& where, const SimShapeFactory& shapes,
                            const std::set<std::string>& body_names, std::set<std::string>& surface_names) {
  if (!o.is_object()) throw SceneError(where + ": expected an object");
  SimSurfaceSpec s;
  s.name = str(o, "name", where);
  if (!surface_names.insert(s.name).second) throw SceneError(where + ".name: duplicate surface '" + s.name + "'");
  s.body = o.contains("body") ? str(o, "body", where) : "ground";
  requireKnownBody(body_names, s.body, where + ".body");
  s.shape = str(o, "shape", where);
  try {
    s.surface = shapes(o, where);
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    throw SceneError(e.what());
  }
  if (!s.surface) throw SceneError(where + ".shape: unknown shape '" + s.shape + "'");
  s.X_BS.translation() = vector3Or(o, "position", where, Eigen::Vector3d::Zero());
  if (o.contains("orientation")) s.X_BS.linear() = rotationXYZ(vector3(o, "orientation", where));
  s.params = o;
  return s;
}

// "surfaces": returns the surface names.
std::set<std::string> parseSurfaces(const json& scene, const std::string& source, const SimShapeFactory& shapes,
                                    const std::set<std::string>& body_names, SimSceneSpec& spec) {
  std::set<std::string> surface_names;
  if (scene.contains("surfaces")) {
    const json& surfs = scene.at("surfaces");
    if (!surfs.is_array()) throw SceneError(source + ": surfaces: expected an array");
    for (std::size_t i = 0; i < surfs.size(); ++i) {
      const std::string where = source + ": surfaces[" + std::to_string(i) + "]";
      spec.surfaces.push_back(parseSurface(surfs[i], where, shapes, body_names, surface_names));
    }
  }
  return surface_names;
}

// A cable's "origin" and "insertion": {"body": ..., "point": [x, y, z]}.
void parseCableEnds(const json& c, const std::string& where, const std::set<std::string>& body_names,
                    SimCableSpec& cs) {
  for (const char* end : {"origin", "insertion"}) {
    const std::string w = where + "." + end;
    const json& e = member(c, end, where);
    if (!e.is_object()) throw SceneError(w + ": expected {\"body\": ..., \"point\": [x, y, z]}");
    checkKeys(e, w, {"body", "point"});
    const std::string body = e.contains("body") ? str(e, "body", w) : "ground";
    requireKnownBody(body_names, body, w + ".body");
    const Eigen::Vector3d p = vector3Or(e, "point", w, Eigen::Vector3d::Zero());
    if (std::string(end) == "origin") {
      cs.origin_body = body;
      cs.origin_B = p;
    } else {
      cs.insertion_body = body;
      cs.insertion_B = p;
    }
  }
}

// One entry of a cable's "obstacles": a surface name, or {"surface", "hint", "initial"}.
SimCableObstacle parseCableObstacle(const json& o, const std::string& w, const std::set<std::string>& surface_names) {
  if (o.is_string()) {
    SimCableObstacle co;
    co.surface = o.get<std::string>();
    if (!surface_names.count(co.surface)) throw SceneError(w + ": unknown surface '" + co.surface + "'");
    return co;
  }
  if (!o.is_object()) throw SceneError(w + ": expected a surface name or an object");
  checkKeys(o, w, {"surface", "hint", "initial"});
  SimCableObstacle co;
  co.surface = str(o, "surface", w);
  if (!surface_names.count(co.surface)) throw SceneError(w + ".surface: unknown surface '" + co.surface + "'");
  if (o.contains("hint")) co.hint_S = vector3(o, "hint", w);
  if (o.contains("initial")) {
    const json& g = o.at("initial");
    const std::string wg = w + ".initial";
    checkKeys(g, wg, {"point", "direction", "length"});
    wrapping::GeodesicParams gp;
    gp.p_S = vector3(g, "point", wg);
    gp.t_S = vector3(g, "direction", wg);
    if (gp.t_S.norm() < 1e-12) throw SceneError(wg + ".direction: expected a non-zero vector");
    gp.length = positive(g, "length", wg);
    co.initial = gp;
  }
  return co;
}

SimCableSpec parseCable(const json& c, std::size_t i, const std::string& where,
                        const std::set<std::string>& body_names, const std::set<std::string>& surface_names,
                        std::set<std::string>& cable_names) {
  if (!c.is_object()) throw SceneError(where + ": expected an object");
  checkKeys(c, where, {"name", "origin", "insertion", "obstacles", "stiffness", "rest_length", "damping"});
  SimCableSpec cs;
  cs.name = c.contains("name") ? str(c, "name", where) : "cable" + std::to_string(i);
  if (!cable_names.insert(cs.name).second) throw SceneError(where + ".name: duplicate cable '" + cs.name + "'");
  parseCableEnds(c, where, body_names, cs);
  if (cs.origin_body == cs.insertion_body)
    throw SceneError(where + ": origin and insertion on the same body '" + cs.origin_body +
                        "' (the cable would do nothing)");
  cs.stiffness = positive(c, "stiffness", where);
  cs.rest_length = nonNegative(c, "rest_length", where, 0);
  cs.damping = nonNegative(c, "damping", where, 0);
  if (c.contains("obstacles")) {
    const json& obs = c.at("obstacles");
    if (!obs.is_array()) throw SceneError(where + ".obstacles: expected an array");
    for (std::size_t k = 0; k < obs.size(); ++k)
      cs.obstacles.push_back(parseCableObstacle(obs[k], where + ".obstacles[" + std::to_string(k) + "]", surface_names));
  }
  return cs;
}

void parseCables(const json& scene, const std::string& source, const std::set<std::string>& body_names,
                 const std::set<std::string>& surface_names, SimSceneSpec& spec) {
  if (!scene.contains("cables")) return;
  const json& cables = scene.at("cables");
  if (!cables.is_array()) throw SceneError(source + ": cables: expected an array");
  std::set<std::string> cable_names;
  for (std::size_t i = 0; i < cables.size(); ++i) {
    const std::string where = source + ": cables[" + std::to_string(i) + "]";
    spec.cables.push_back(parseCable(cables[i], i, where, body_names, surface_names, cable_names));
  }
}

void parseIntegrator(const json& scene, const std::string& source, SimSceneSpec& spec) {
  if (!scene.contains("integrator")) return;
  const json& g = scene.at("integrator");
  const std::string w = source + ": integrator";
  checkKeys(g, w, {"type", "accuracy", "max_step", "min_step"});
  if (g.contains("type")) spec.integrator.type = str(g, "type", w);
  const std::set<std::string> types{"rkm", "rkf", "rk3", "verlet"};
  if (!types.count(spec.integrator.type))
    throw SceneError(w + ".type: unknown integrator '" + spec.integrator.type +
                        "' (expected rkm, rkf, rk3, verlet; CPodes is not available)");
  if (g.contains("accuracy")) spec.integrator.accuracy = positive(g, "accuracy", w);
  spec.integrator.max_step = nonNegative(g, "max_step", w, 0);
  spec.integrator.min_step = nonNegative(g, "min_step", w, 0);
}

void parseSolver(const json& scene, const std::string& source, SimSceneSpec& spec) {
  if (!scene.contains("solver")) return;
  const json& g = scene.at("solver");
  const std::string w = source + ": solver";
  checkKeys(g, w, {"tolerance", "max_iterations", "contact_changes", "check_shortest", "line_search"});
  if (g.contains("tolerance")) spec.solver.tolerance = positive(g, "tolerance", w);
  if (g.contains("max_iterations")) spec.solver.max_iterations = int(positive(g, "max_iterations", w));
  spec.solver.contact_changes = boolean(g, "contact_changes", w, spec.solver.contact_changes);
  spec.solver.check_shortest = boolean(g, "check_shortest", w, spec.solver.check_shortest);
  spec.solver.line_search = boolean(g, "line_search", w, spec.solver.line_search);
}

void parseTime(const json& scene, const std::string& source, SimSceneSpec& spec) {
  if (!scene.contains("time")) return;
  const json& g = scene.at("time");
  const std::string w = source + ": time";
  checkKeys(g, w, {"start", "end", "output_interval"});
  spec.start_time = numberOr(g, "start", w, 0);
  spec.end_time = number(g, "end", w);
  if (g.contains("output_interval")) spec.output_interval = positive(g, "output_interval", w);
  if (!(spec.end_time > spec.start_time))
    throw SceneError(w + ".end: expected end > start (" + std::to_string(spec.start_time) + "), got " +
                        std::to_string(spec.end_time));
}

}  // namespace

SimSceneSpec parseSimScene(const json& scene, const std::string& source, const SimShapeFactory& shapes) {
  if (!scene.is_object()) throw SceneError(source + ": expected a JSON object at the top level");
  checkKeys(scene, source, {"description", "gravity", "bodies", "surfaces", "cables", "integrator", "solver", "time"});
  SimSceneSpec spec;
  spec.source = source;
  spec.gravity = vector3Or(scene, "gravity", source, spec.gravity);
  const std::set<std::string> body_names = parseBodies(scene, source, spec);
  const std::set<std::string> surface_names = parseSurfaces(scene, source, shapes, body_names, spec);
  parseCables(scene, source, body_names, surface_names, spec);
  parseIntegrator(scene, source, spec);
  parseSolver(scene, source, spec);
  parseTime(scene, source, spec);
  return spec;
}

SimSceneSpec readSimSceneFile(const std::string& path, const SimShapeFactory& shapes) {
  namespace fs = std::filesystem;
  json j;
  try {
    j = models::readJsonFile(path);  // regular file, bounded depth
  } catch (const models::ParseError& e) {
    throw SceneError(e.what());
  }
  // Relative data files ("points_file") are looked up next to the scene first.
  if (j.is_object() && j.contains("surfaces") && j.at("surfaces").is_array()) {
    const fs::path dir = fs::path(path).parent_path();
    for (auto& s : j.at("surfaces"))
      if (s.is_object() && s.contains("points_file") && s.at("points_file").is_string()) {
        const fs::path p = s.at("points_file").get<std::string>();
        if (p.is_relative() && fs::exists(dir / p)) s["points_file"] = (dir / p).string();
      }
  }
  return parseSimScene(j, path, shapes);
}

}  // namespace sinew::forward
