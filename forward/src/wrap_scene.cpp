// JSON scene parsing for `sinew wrap` and the shape registry.
#include <sinew/forward/wrap_scene.hpp>

#include "wrap_shapes_numeric.hpp"

#include <sinew/models/errors.hpp>
#include <sinew/models/json_read.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace sinew::forward {

namespace {

std::shared_ptr<const wrapping::Surface> makeSphere(const nlohmann::json& o, const std::string& where) {
  return std::make_shared<wrapping::SphereSurface>(scenePositive(o, "radius", where));
}
std::shared_ptr<const wrapping::Surface> makeCylinder(const nlohmann::json& o, const std::string& where) {
  return std::make_shared<wrapping::CylinderSurface>(scenePositive(o, "radius", where));
}

// The registry, filled on first use with the analytic shapes and the numeric
// ones (wrap_shapes_numeric.cpp); registerWrapShape adds more.
std::map<std::string, WrapShapeFactory>& shapeRegistry() {
  static std::map<std::string, WrapShapeFactory> r = [] {
    std::map<std::string, WrapShapeFactory> m{{"sphere", &makeSphere}, {"cylinder", &makeCylinder}};
    detail::addNumericWrapShapes(m);
    return m;
  }();
  return r;
}

std::string typeOf(const nlohmann::json& j) { return j.type_name(); }

// "<where>: <key>" at a file's top level ("scene.json: origin"), "<where>.<key>"
// below an element that already names its place ("scene.json: obstacles[0].radius").
std::string field(const std::string& where, const std::string& key) {
  return where + (where.find(": ") == std::string::npos ? ": " : ".") + key;
}

Eigen::Vector3d optionalVector3(const nlohmann::json& obj, const std::string& key, const std::string& where) {
  if (!obj.contains(key) || obj.at(key).is_null()) return Eigen::Vector3d::Zero();
  return sceneVector3(obj, key, where);
}

}  // namespace

bool registerWrapShape(const std::string& name, WrapShapeFactory factory) {
  shapeRegistry()[name] = std::move(factory);
  return true;
}

std::vector<std::string> wrapShapeNames() {
  std::vector<std::string> names;
  for (const auto& kv : shapeRegistry()) names.push_back(kv.first);
  return names;
}

std::shared_ptr<const wrapping::Surface> makeWrapShape(const nlohmann::json& o, const std::string& where) {
  if (!o.is_object() || !o.contains("shape") || !o.at("shape").is_string())
    throw SceneError(where + ": missing string field 'shape'");
  const std::string shape = o.at("shape").get<std::string>();
  const auto it = shapeRegistry().find(shape);
  if (it == shapeRegistry().end()) {
    std::string known;
    for (const auto& n : wrapShapeNames()) known += (known.empty() ? "" : ", ") + n;
    throw SceneError(where + ".shape: unknown shape '" + shape + "' (known: " + known + ")");
  }
  return it->second(o, where);
}

double sceneNumber(const nlohmann::json& obj, const std::string& key, const std::string& where) {
  if (!obj.contains(key)) throw SceneError(where + ": missing field '" + key + "'");
  const auto& v = obj.at(key);
  if (!v.is_number())
    throw SceneError(field(where, key) + ": expected a number, got " + models::describeJson(v));
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw SceneError(field(where, key) + ": expected a finite number");
  return x;
}

double scenePositive(const nlohmann::json& obj, const std::string& key, const std::string& where) {
  const double x = sceneNumber(obj, key, where);
  if (!(x > 0)) {
    std::ostringstream s;
    s << field(where, key) << ": expected a positive number, got " << x;
    throw SceneError(s.str());
  }
  return x;
}

Eigen::Vector3d sceneVector3(const nlohmann::json& obj, const std::string& key, const std::string& where) {
  if (!obj.contains(key)) throw SceneError(where + ": missing field '" + key + "'");
  const auto& v = obj.at(key);
  if (!v.is_array() || v.size() != 3)
    throw SceneError(field(where, key) + ": expected an array of 3 numbers, got " + models::describeJson(v));
  Eigen::Vector3d out;
  for (int i = 0; i < 3; ++i) {
    if (!v[std::size_t(i)].is_number())
      throw SceneError(field(where, key) + "[" + std::to_string(i) + "]: expected a number, got " +
                       models::describeJson(v[std::size_t(i)]));
    out[i] = v[std::size_t(i)].get<double>();
    if (!std::isfinite(out[i]))
      throw SceneError(field(where, key) + "[" + std::to_string(i) + "]: expected a finite number");
  }
  return out;
}

Eigen::Matrix3d bodyFixedXYZ(const Eigen::Vector3d& a) {
  return (Eigen::AngleAxisd(a.x(), Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(a.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a.z(), Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

namespace {

// Keys a wrap scene may hold (docs/commands.md, `sinew wrap`): a misspelled key is
// an error listing the known ones, never silently ignored.
void checkKeys(const nlohmann::json& obj, const std::set<std::string>& known, const std::string& where) {
  for (auto it = obj.begin(); it != obj.end(); ++it) {
    if (known.count(it.key())) continue;
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw SceneError(where + ": unknown key '" + it.key() + "' (known: " + list + ")");
  }
}

// Obstacle keys per built-in shape, besides the common ones; shapes registered
// elsewhere are not checked.
const std::set<std::string>* obstacleKeys(const std::string& shape) {
  static const std::map<std::string, std::set<std::string>> keys = [] {
    const std::set<std::string> common{"shape", "position", "orientation", "hint", "linear_velocity",
                                       "angular_velocity", "name"};
    const std::map<std::string, std::set<std::string>> own{
        {"sphere", {"radius"}},
        {"cylinder", {"radius"}},
        {"ellipsoid", {"radii", "tolerance"}},
        {"torus", {"major_radius", "minor_radius", "tolerance"}},
        {"elliptic_torus", {"major_radius", "tube_radii", "tolerance"}},
        {"patch", {"domain", "degree", "coefficients", "points", "points_file", "tolerance"}},
        {"implicit_ellipsoid", {"radii", "tolerance"}},
        {"superellipsoid", {"radii", "exponent", "tolerance"}}};
    std::map<std::string, std::set<std::string>> all;
    for (const auto& [name, k] : own) {
      all[name] = common;
      all[name].insert(k.begin(), k.end());
    }
    return all;
  }();
  const auto it = keys.find(shape);
  return it == keys.end() ? nullptr : &it->second;
}

}  // namespace

wrapping::PathProblem parseWrapScene(const nlohmann::json& scene, const std::string& source) {
  if (!scene.is_object()) throw SceneError(source + ": expected a JSON object at the top level");
  checkKeys(scene, {"origin", "insertion", "origin_velocity", "insertion_velocity", "obstacles"}, source);
  wrapping::PathProblem pb;
  pb.origin_G = sceneVector3(scene, "origin", source);
  pb.insertion_G = sceneVector3(scene, "insertion", source);
  pb.v_origin_G = optionalVector3(scene, "origin_velocity", source);
  pb.v_insertion_G = optionalVector3(scene, "insertion_velocity", source);
  if (scene.contains("obstacles")) {
    const auto& obs = scene.at("obstacles");
    if (!obs.is_array()) throw SceneError(source + ".obstacles: expected an array, got " + typeOf(obs));
    for (std::size_t i = 0; i < obs.size(); ++i) {
      const auto& o = obs[i];
      const std::string where = source + ": obstacles[" + std::to_string(i) + "]";
      if (!o.is_object()) throw SceneError(where + ": expected an object, got " + typeOf(o));
      if (!o.contains("shape")) throw SceneError(where + ": missing field 'shape'");
      if (!o.at("shape").is_string())
        throw SceneError(where + ".shape: expected a string, got " + models::describeJson(o.at("shape")));
      const std::string shape = o.at("shape").get<std::string>();
      const auto it = shapeRegistry().find(shape);
      if (it == shapeRegistry().end()) {
        std::string known;
        for (const auto& n : wrapShapeNames()) known += (known.empty() ? "" : ", ") + n;
        throw SceneError(where + ".shape: unknown shape '" + shape + "' (known: " + known + ")");
      }
      if (const auto* keys = obstacleKeys(shape)) checkKeys(o, *keys, where);
      wrapping::Obstacle ob;
      try {
        ob.surface = it->second(o, where);
      } catch (const SceneError&) {
        throw;
      } catch (const std::exception& e) {
        throw SceneError(where + ": " + e.what());
      }
      ob.X_GS.translation() = sceneVector3(o, "position", where);
      if (o.contains("orientation")) ob.X_GS.linear() = bodyFixedXYZ(sceneVector3(o, "orientation", where));
      if (o.contains("hint")) ob.hint_G = sceneVector3(o, "hint", where);
      ob.v_GS = optionalVector3(o, "linear_velocity", where);
      ob.w_GS = optionalVector3(o, "angular_velocity", where);
      if (o.contains("name")) {
        if (!o.at("name").is_string()) throw SceneError(where + ".name: expected a string");
        ob.name = o.at("name").get<std::string>();
      } else {
        ob.name = shape + std::to_string(i);
      }
      // Ends must lie outside every obstacle.
      const Eigen::Isometry3d X_SG = ob.X_GS.inverse();
      if (ob.surface->signedDistance(X_SG * pb.origin_G) <= 0)
        throw SceneError(where + ": the origin lies inside this " + shape);
      if (ob.surface->signedDistance(X_SG * pb.insertion_G) <= 0)
        throw SceneError(where + ": the insertion lies inside this " + shape);
      pb.obstacles.push_back(std::move(ob));
    }
  }
  return pb;
}

wrapping::PathProblem readWrapSceneFile(const std::string& path) {
  nlohmann::json j;
  try {
    j = models::readJsonFile(path);  // regular file, bounded depth
  } catch (const models::ParseError& e) {
    throw SceneError(e.what());
  }
  return parseWrapScene(j, path);
}

nlohmann::json wrapResultToJson(const wrapping::PathSolution& s) {
  auto vec = [](const Eigen::Vector3d& v) { return nlohmann::json::array({v.x(), v.y(), v.z()}); };
  nlohmann::json j;
  j["status"] = wrapping::toString(s.status);
  j["iterations"] = s.iterations;
  j["path_error"] = s.path_error;
  j["length"] = s.length;
  j["length_dot"] = s.length_dot;
  j["message"] = s.message;
  j["obstacles"] = nlohmann::json::array();
  for (const auto& o : s.obstacles) {
    nlohmann::json jo;
    jo["in_contact"] = o.in_contact;
    jo["geodesic_length"] = o.geodesic_length;
    jo["P"] = o.in_contact ? vec(o.P_G) : nlohmann::json(nullptr);
    jo["Q"] = o.in_contact ? vec(o.Q_G) : nlohmann::json(nullptr);
    j["obstacles"].push_back(jo);
  }
  return j;
}

}  // namespace sinew::forward
