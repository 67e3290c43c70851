// JSON wrapping scenes for `sinew wrap` (schema: docs/wrapping_surfaces.md):
//   {"origin": [x,y,z], "insertion": [x,y,z],
//    "origin_velocity": [..], "insertion_velocity": [..],          (optional, m/s)
//    "obstacles": [{"shape": "cylinder", "radius": r, "position": [..],
//                   "orientation": [rx,ry,rz],    (body-fixed X-Y-Z Euler, rad)
//                   "hint": [..], "linear_velocity": [..], "angular_velocity": [..],
//                   "name": "..."}, ...]}
// Angular velocity is about the obstacle's position, expressed in ground.
// Shapes come from a registry (name -> factory): the analytic and numeric
// shapes are built in, registerWrapShape adds more.
#pragma once

#include <sinew/forward/errors.hpp>
#include <sinew/wrapping/path.hpp>

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace sinew::forward {

/// Builds a surface from one obstacle's JSON object. `where` names the obstacle
/// for messages (e.g. "scene.json: obstacles[2]"); throw SceneError on bad input.
using WrapShapeFactory =
    std::function<std::shared_ptr<const wrapping::Surface>(const nlohmann::json& obstacle, const std::string& where)>;

/// Register (or replace) a shape name, e.g. registerWrapShape("my_shape", &makeMyShape).
bool registerWrapShape(const std::string& name, WrapShapeFactory factory);
std::vector<std::string> wrapShapeNames();
/// Build the surface of one shape object ({"shape": name, ...}) through the
/// registry (used by `sinew simulate` scenes). Throws SceneError naming `where`.
std::shared_ptr<const wrapping::Surface> makeWrapShape(const nlohmann::json& obj, const std::string& where);

/// Field helpers for factories: each throws SceneError naming `where` and `key`.
double sceneNumber(const nlohmann::json& obj, const std::string& key, const std::string& where);
double scenePositive(const nlohmann::json& obj, const std::string& key, const std::string& where);
Eigen::Vector3d sceneVector3(const nlohmann::json& obj, const std::string& key, const std::string& where);

/// Rotation of a body-fixed X-Y-Z Euler sequence: R = Rx(rx) Ry(ry) Rz(rz).
Eigen::Matrix3d bodyFixedXYZ(const Eigen::Vector3d& angles);

/// Parse a scene (source names the file in messages). Throws SceneError.
wrapping::PathProblem parseWrapScene(const nlohmann::json& scene, const std::string& source);
/// Read and parse a scene file. Throws SceneError (unreadable file, bad JSON, bad scene).
wrapping::PathProblem readWrapSceneFile(const std::string& path);

/// The result as JSON: status, iterations, path_error, length, length_dot, message,
/// obstacles[{in_contact, geodesic_length, P, Q}] (P, Q null when not in contact).
nlohmann::json wrapResultToJson(const wrapping::PathSolution& s);

}  // namespace sinew::forward
