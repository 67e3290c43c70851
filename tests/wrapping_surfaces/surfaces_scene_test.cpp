// `sinew wrap` scene shapes backed by the numeric surfaces (forward/src/wrap_shapes_numeric.cpp).
#include <sinew/forward/wrap_scene.hpp>

#include <sinew/wrapping/surfaces_shapes.hpp>

#include <gtest/gtest.h>

namespace sinew::forward {
namespace {

using nlohmann::json;

json sceneWith(const json& obstacle) {
  json o = obstacle;
  o["position"] = {0, 0, 0};
  o["hint"] = {0, 0, 1};
  json scene = {{"origin", {-1.0, 0.05, 0.05}}, {"insertion", {1.0, -0.05, 0.1}}};
  scene["obstacles"] = json::array({o});
  return scene;
}

TEST(NumericSceneShapes, EveryShapeParsesAndSolves) {
  const json shapes[] = {
      {{"shape", "ellipsoid"}, {"radii", {0.4, 0.3, 0.2}}},
      {{"shape", "torus"}, {"major_radius", 0.3}, {"minor_radius", 0.1}, {"orientation", {1.5707963, 0, 0}}},
      {{"shape", "elliptic_torus"}, {"major_radius", 0.3}, {"tube_radii", {0.1, 0.05}}, {"orientation", {1.5707963, 0, 0}}},
      {{"shape", "patch"}, {"domain", {-1, 1, -1, 1}}, {"degree", 2}, {"coefficients", {0.2, 0, 0, -0.3, 0, -0.2}},
       {"tolerance", 1e-9}},
      {{"shape", "implicit_ellipsoid"}, {"radii", {0.4, 0.3, 0.2}}},
      {{"shape", "superellipsoid"}, {"radii", {0.4, 0.3, 0.2}}, {"exponent", 4}}};
  for (const json& s : shapes) {
    const wrapping::PathProblem pb = parseWrapScene(sceneWith(s), "inline");
    ASSERT_EQ(pb.obstacles.size(), 1u);
    EXPECT_EQ(pb.obstacles[0].surface->typeName(), s["shape"].get<std::string>());
    wrapping::WarmStart ws;
    const wrapping::PathSolution sol = wrapping::solvePath(pb, ws);
    EXPECT_EQ(sol.status, wrapping::SolveStatus::Converged) << s.dump() << ": " << sol.message;
    EXPECT_TRUE(sol.obstacles[0].in_contact) << s.dump();
    EXPECT_GT(sol.length, 2.0) << s.dump();
  }
}

TEST(NumericSceneShapes, PatchFromThePointFileFitsTheRibcage) {
  json o = {{"shape", "patch"}, {"domain", {-0.12, 0.12, 0.0, 0.3}}, {"degree", 4},
            {"points_file", std::string(SINEW_DATA_DIR) + "/scenes/ribcage_points.csv"}, {"position", {0, 0, -0.1}}};
  json scene = {{"origin", {-0.3, 0.15, -0.05}}, {"insertion", {0.3, 0.15, -0.05}}};
  scene["obstacles"] = json::array({o});
  const wrapping::PathProblem pb = parseWrapScene(scene, "inline");
  const auto* patch = dynamic_cast<const wrapping::PolynomialPatchSurface*>(pb.obstacles[0].surface.get());
  ASSERT_NE(patch, nullptr);
  double h[6];
  patch->height(0, 0.15, h);
  EXPECT_NEAR(h[0], 0.10, 0.005);  // barrel crest of the generator (make_ribcage_points.py)
}

TEST(NumericSceneShapes, BadInputNamesObstacleAndField) {
  auto message = [](const json& obstacle) {
    try {
      parseWrapScene(sceneWith(obstacle), "scene.json");
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"shape", "ellipsoid"}, {"radii", {0.4, 0.3}}}).find("obstacles[0].radii"), std::string::npos);
  EXPECT_NE(message({{"shape", "torus"}, {"major_radius", 0.1}, {"minor_radius", 0.3}}).find("obstacles[0]"),
            std::string::npos);
  EXPECT_NE(message({{"shape", "elliptic_torus"}, {"major_radius", 0.3}}).find("tube_radii"), std::string::npos);
  EXPECT_NE(message({{"shape", "patch"}, {"domain", {0, 1, 0, 1}}}).find("coefficients"), std::string::npos);
  EXPECT_NE(message({{"shape", "patch"}, {"domain", {0, 1, 0, 1}}, {"points_file", "/nonexistent.csv"}})
                .find("cannot open"),
            std::string::npos);
  EXPECT_NE(message({{"shape", "superellipsoid"}, {"radii", {1, 1, 1}}, {"exponent", 1.0}}).find("exponent"),
            std::string::npos);
}

}  // namespace
}  // namespace sinew::forward
