// Scene JSON parsing for `sinew wrap`: good scenes solve, bad scenes give errors
// that name the obstacle index and field.
#include <sinew/forward/wrap_scene.hpp>

#include <sinew/wrapping/path.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace sinew::forward {
namespace {

using nlohmann::json;

json goodScene() {
  return json::parse(R"({
    "origin": [-2, 0.1, 0], "insertion": [2, 0.1, 0.5],
    "origin_velocity": [0, 0.2, 0],
    "obstacles": [
      {"shape": "cylinder", "radius": 0.5, "position": [0, 0, 0], "orientation": [0.1, -0.2, 0.3],
       "hint": [0, 1, 0], "linear_velocity": [0, 0.1, 0], "angular_velocity": [0, 0, 1]},
      {"shape": "sphere", "radius": 0.3, "position": [1.2, -0.1, 0.3], "name": "head"}
    ]})");
}

// Expect parseWrapScene to throw a SceneError whose message contains all of `parts`.
void expectSceneError(const json& j, const std::vector<std::string>& parts) {
  try {
    parseWrapScene(j, "scene.json");
    ADD_FAILURE() << "expected SceneError for " << j.dump();
  } catch (const SceneError& e) {
    for (const auto& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
  }
}

TEST(WrapScene, ParsesAndSolves) {
  const wrapping::PathProblem pb = parseWrapScene(goodScene(), "scene.json");
  ASSERT_EQ(pb.obstacles.size(), 2u);
  EXPECT_EQ(pb.obstacles[0].surface->typeName(), "cylinder");
  EXPECT_EQ(pb.obstacles[1].name, "head");
  EXPECT_TRUE(pb.obstacles[0].hint_G.has_value());
  EXPECT_DOUBLE_EQ(pb.v_origin_G.y(), 0.2);
  EXPECT_DOUBLE_EQ(pb.obstacles[0].w_GS.z(), 1.0);
  // Body-fixed X-Y-Z: R = Rx Ry Rz, so R * e_z is the cylinder axis.
  const Eigen::Matrix3d R = pb.obstacles[0].X_GS.linear();
  EXPECT_NEAR((R - bodyFixedXYZ(Eigen::Vector3d(0.1, -0.2, 0.3))).norm(), 0, 1e-15);
  const Eigen::Vector3d ez_expected(std::sin(-0.2), -std::sin(0.1) * std::cos(-0.2), std::cos(0.1) * std::cos(-0.2));
  EXPECT_NEAR((R.col(2) - ez_expected).norm(), 0, 1e-14);
  wrapping::WarmStart ws;
  const wrapping::PathSolution s = wrapping::solvePath(pb, ws, {});
  EXPECT_EQ(s.status, wrapping::SolveStatus::Converged) << s.message;
  const json out = wrapResultToJson(s);
  EXPECT_EQ(out["status"], "converged");
  ASSERT_EQ(out["obstacles"].size(), 2u);
  EXPECT_TRUE(out["obstacles"][0]["in_contact"].get<bool>());
  EXPECT_EQ(out["obstacles"][0]["P"].size(), 3u);
  EXPECT_TRUE(std::isfinite(out["length_dot"].get<double>()));
  EXPECT_GT(out["length"].get<double>(), (pb.insertion_G - pb.origin_G).norm());
}

TEST(WrapScene, UnknownShape) {
  json j = goodScene();
  j["obstacles"][1]["shape"] = "cone";
  expectSceneError(j, {"obstacles[1]", "shape", "cone", "cylinder", "sphere"});
}

TEST(WrapScene, MisspelledKeysAreErrorsListingTheKnownOnes) {
  // "orientaton" used to be ignored silently (the obstacle kept the identity orientation).
  json j = goodScene();
  j["obstacles"][0]["orientaton"] = j["obstacles"][0]["orientation"];
  j["obstacles"][0].erase("orientation");
  expectSceneError(j, {"obstacles[0]", "unknown key 'orientaton'", "orientation", "radius", "hint"});
  json t = goodScene();
  t["insertion_velocty"] = json::array({0, 0, 0});
  expectSceneError(t, {"scene.json", "unknown key 'insertion_velocty'", "insertion_velocity", "obstacles"});
  json n = goodScene();
  n["obstacles"][1]["radii"] = json::array({1, 1, 1});  // a key of another shape
  expectSceneError(n, {"obstacles[1]", "unknown key 'radii'"});
}

TEST(WrapScene, NegativeRadius) {
  json j = goodScene();
  j["obstacles"][0]["radius"] = -0.5;
  expectSceneError(j, {"obstacles[0]", "radius", "positive", "-0.5"});
}

TEST(WrapScene, OriginInsideSurface) {
  json j = goodScene();
  j["origin"] = {1.2, -0.1, 0.35};
  expectSceneError(j, {"obstacles[1]", "origin", "inside"});
}

TEST(WrapScene, MissingFields) {
  json j = goodScene();
  j.erase("insertion");
  expectSceneError(j, {"scene.json", "insertion", "missing"});
  j = goodScene();
  j["obstacles"][0].erase("position");
  expectSceneError(j, {"obstacles[0]", "position", "missing"});
  j = goodScene();
  j["obstacles"][1].erase("radius");
  expectSceneError(j, {"obstacles[1]", "radius", "missing"});
  j = goodScene();
  j["obstacles"][0].erase("shape");
  expectSceneError(j, {"obstacles[0]", "shape"});
}

TEST(WrapScene, WrongTypes) {
  json j = goodScene();
  j["obstacles"][0]["hint"] = {1, 2};
  expectSceneError(j, {"obstacles[0]", "hint", "3 numbers"});
  j = goodScene();
  j["origin"] = "here";
  expectSceneError(j, {"origin", "3 numbers"});
  j = goodScene();
  j["obstacles"] = 5;
  expectSceneError(j, {"obstacles", "array"});
}

TEST(WrapScene, RegistryAcceptsNewShapes) {
  registerWrapShape("ball", [](const json& o, const std::string& where) {
    return std::make_shared<wrapping::SphereSurface>(scenePositive(o, "diameter", where) / 2);
  });
  json j = goodScene();
  j["obstacles"][1] = {{"shape", "ball"}, {"diameter", 0.6}, {"position", {1.2, -0.1, 0.3}}};
  const wrapping::PathProblem pb = parseWrapScene(j, "scene.json");
  EXPECT_EQ(pb.obstacles[1].surface->typeName(), "sphere");
}

}  // namespace
}  // namespace sinew::forward
