// Scene JSON parsing for `sinew simulate`: schema, defaults, bad input messages,
// prescribed motion, and the bundled scenes.
#include <gtest/gtest.h>

#include "sim_fixtures.hpp"

#include <cmath>
#include <string>

namespace {

using namespace sinew;

void expectError(const std::string& text, const std::string& needle) {
  try {
    test::sceneFrom(text);
    FAIL() << "no error for: " << text;
  } catch (const forward::SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(SimulateScene, ParsesPendulum) {
  const forward::SimSceneSpec s = test::sceneFrom(test::pendulumScene(R"("shape": "cylinder", "radius": 0.1)", 0.5,
                                                                      2.0, 1e-7));
  ASSERT_EQ(s.bodies.size(), 1u);
  EXPECT_EQ(s.bodies[0].kind, forward::SimBodyKind::PointMass);
  ASSERT_EQ(s.cables.size(), 1u);
  EXPECT_EQ(s.cables[0].stiffness, 400);
  EXPECT_EQ(s.cables[0].damping, 0.5);
  ASSERT_TRUE(s.cables[0].obstacles[0].initial.has_value());
  EXPECT_EQ(s.integrator.type, "rkm");
  EXPECT_EQ(s.integrator.accuracy, 1e-7);
  EXPECT_EQ(s.end_time, 2.0);
}

TEST(SimulateScene, BadInputNamesTheField) {
  expectError(R"({"bodies": [{"name": "m", "type": "rocket"}]})", "bodies[0].type: unknown body type 'rocket'");
  expectError(R"({"bodies": [{"name": "m", "type": "point_mass", "mass": -1}]})", "bodies[0].mass");
  expectError(R"({"bodies": [{"name": "m", "type": "point_mass", "mass": 1}],
                  "cables": [{"origin": {"point": [0,0,0]}, "insertion": {"body": "x"}, "stiffness": 1}]})",
              "cables[0].insertion.body: unknown body 'x'");
  expectError(R"({"surfaces": [{"name": "s", "shape": "blob"}]})", "unknown shape 'blob'");
  expectError(R"({"surfaces": [{"name": "s", "shape": "sphere", "radius": 0}]})", "radius");
  expectError(R"({"integrator": {"type": "cpodes"}})", "unknown integrator 'cpodes'");
  expectError(R"({"time": {"end": -1}})", "time.end");
  expectError(R"({"gravty": [0, 0, 0]})", "unknown field 'gravty'");
  expectError(R"({"bodies": [{"name": "m", "type": "point_mass", "mass": 1}],
                  "cables": [{"origin": {"body": "m"}, "insertion": {"body": "m"}, "stiffness": 1}]})",
              "same body");
  expectError(R"({"bodies": [{"name": "m", "type": "point_mass", "mass": 1}],
                  "cables": [{"origin": {}, "insertion": {"body": "m"}, "stiffness": 1,
                              "obstacles": ["nothing"]}]})",
              "unknown surface 'nothing'");
}

// A prescribed slider follows p(t) = p0 + d a sin(2 pi f t + phase) exactly.
TEST(SimulateScene, PrescribedSinusoid) {
  const forward::SimSceneSpec spec = test::sceneFrom(R"({
    "gravity": [0, 0, -9.81],
    "bodies": [{"name": "carrier", "type": "prescribed", "position": [0.1, 0.2, 0.3],
                "direction": [0, 0, 2], "amplitude": 0.05, "frequency": 0.4, "phase": 0.3},
               {"name": "mass", "type": "point_mass", "mass": 0.5, "position": [0.5, 0.2, 0.0]}],
    "surfaces": [{"name": "ball", "body": "carrier", "shape": "sphere", "radius": 0.05}],
    "cables": [{"origin": {"body": "ground", "point": [-0.5, 0.2, 0.0]}, "insertion": {"body": "mass"},
                "obstacles": [{"surface": "ball", "hint": [0, 0, 1]}], "stiffness": 100, "rest_length": 0.9}],
    "time": {"end": 1.0, "output_interval": 0.1}})");
  forward::SceneSystem sys(spec);
  int frames = 0;
  double worst = 0;
  forward::runScene(sys, sys.initialState(), [&](const SimTK::State& s) {
    const nlohmann::json poses = sys.bodyPoses(s);
    const double z = poses["carrier"]["position"][2].get<double>();
    const double z_expected = 0.3 + 0.05 * std::sin(2 * M_PI * 0.4 * s.getTime() + 0.3);
    worst = std::max(worst, std::abs(z - z_expected));
    ++frames;
  });
  EXPECT_EQ(frames, 11);
  EXPECT_LT(worst, 1e-12);
}

TEST(SimulateScene, BundledScenesParse) {
  for (const char* name : {"pendulum_cylinder.json", "pendulum_sphere.json", "ribcage.json"}) {
    const std::string path = std::string(SINEW_DATA_DIR) + "/scenes/" + name;
    const forward::SimSceneSpec s = forward::readSimSceneFile(path, &forward::makeWrapShape);
    EXPECT_FALSE(s.cables.empty()) << name;
  }
}

}  // namespace
