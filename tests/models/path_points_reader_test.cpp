// ConditionalPathPoint / MovingPathPoint reading: OpenSim 4 sockets and the
// pre-4.0 layouts (<coordinate>, <x_coordinate>, 1.x <XAttachment>,
// MuscleViaPoint / MovingMusclePoint), the two gait models, bad input.
#include "osim_fixtures.hpp"

#include <gtest/gtest.h>


using fixtures::expectOsimError;
using fixtures::kTiny4;
using fixtures::kTinyOld;
using fixtures::replaced;
using sinew::models::Model;
using sinew::models::readOsim;
using sinew::models::readOsimString;

namespace {

const std::string kP2_4 = R"(<PathPoint name="m1-P2">
              <socket_parent_frame>/bodyset/link</socket_parent_frame>
              <location>0.05 -0.2 0</location>
            </PathPoint>)";

const std::string kCond4 = R"(<ConditionalPathPoint name="via">
              <socket_parent_frame>/bodyset/link</socket_parent_frame>
              <location>0.01 -0.1 0.02</location>
              <socket_coordinate>/jointset/pin/q</socket_coordinate>
              <range>-0.5 0.25</range>
            </ConditionalPathPoint>
            <MovingPathPoint name="mov">
              <socket_parent_frame>/bodyset/link</socket_parent_frame>
              <socket_x_coordinate>/jointset/pin/q</socket_x_coordinate>
              <socket_y_coordinate>/jointset/pin/q</socket_y_coordinate>
              <x_location><LinearFunction name="function"><coefficients>0.5 0.1</coefficients></LinearFunction></x_location>
              <y_location><MultiplierFunction><function><SimmSpline><x>-1 0 1</x><y>0 0.2 0.3</y></SimmSpline></function><scale>2</scale></MultiplierFunction></y_location>
              <z_location><Constant><value>0.03</value></Constant></z_location>
            </MovingPathPoint>
            )";

int count(const Model& m, bool conditional) {
  int n = 0;
  for (const auto& mu : m.muscles)
    for (const auto& p : mu.path) n += conditional ? p.isConditional() : p.isMoving();
  return n;
}

}  // namespace

TEST(PathPointsReader, OpenSim4Sockets) {
  const Model m = readOsimString(replaced(kTiny4, kP2_4, kCond4 + kP2_4), "tiny.osim");
  const auto& path = m.muscles.at(0).path;
  ASSERT_EQ(path.size(), 4u);
  const auto& c = path[1];
  EXPECT_EQ(c.name, "via");
  EXPECT_EQ(c.body, "link");
  EXPECT_TRUE(c.isConditional());
  EXPECT_FALSE(c.isMoving());
  EXPECT_EQ(c.condition_coordinate, "q");
  EXPECT_DOUBLE_EQ(c.condition_min, -0.5);
  EXPECT_DOUBLE_EQ(c.condition_max, 0.25);
  EXPECT_DOUBLE_EQ(c.location[1], -0.1);
  const auto& v = path[2];
  EXPECT_TRUE(v.isMoving());
  EXPECT_FALSE(v.isConditional());
  EXPECT_EQ(v.body, "link");
  ASSERT_TRUE(v.location_functions[0] && v.location_functions[1]);
  EXPECT_EQ(v.location_coordinates[0], "q");
  EXPECT_EQ(v.location_coordinates[1], "q");
  EXPECT_DOUBLE_EQ(v.location_functions[0]->value(0.4), 0.5 * 0.4 + 0.1);
  EXPECT_NEAR(v.location_functions[1]->value(0.0), 0.4, 1e-12);
  // z: a function without a coordinate is constant: its value at 0.
  EXPECT_FALSE(v.location_functions[2]);
  EXPECT_DOUBLE_EQ(v.location[2], 0.03);
  EXPECT_FALSE(path[0].isConditional() || path[0].isMoving());
}

TEST(PathPointsReader, Pre40Layouts) {
  // 3.x: <coordinate>, <x_coordinate>, <body>, <location> on the moving point (ignored).
  const std::string p2 = R"(<PathPoint name="p2"><location>0.05 -0.2 0</location><body>link</body></PathPoint>)";
  const std::string pts3 = R"(<ConditionalPathPoint name="via"><location>0.01 -0.1 0.02</location><body>link</body>
            <range>-0.5 0.25</range><coordinate>q</coordinate></ConditionalPathPoint>
          <MovingPathPoint name="mov"><location>9 9 9</location><body>link</body>
            <x_location><SimmSpline><x>-1 0 1</x><y>0 0.2 0.3</y></SimmSpline></x_location>
            <x_coordinate>q</x_coordinate>
            <z_location><LinearFunction><coefficients>0 0.07</coefficients></LinearFunction></z_location>
            <z_coordinate>q</z_coordinate></MovingPathPoint>
          )";
  const Model m = readOsimString(replaced(kTinyOld, p2, pts3 + p2), "tiny_old.osim");
  const auto& path = m.muscles.at(0).path;
  ASSERT_EQ(path.size(), 4u);
  EXPECT_EQ(path[1].condition_coordinate, "q");
  EXPECT_DOUBLE_EQ(path[1].condition_max, 0.25);
  const auto& v = path[2];
  ASSERT_TRUE(v.location_functions[0] && v.location_functions[2]);
  EXPECT_FALSE(v.location_functions[1]);
  EXPECT_EQ(v.location_coordinates[2], "q");
  EXPECT_DOUBLE_EQ(v.location[1], 0.0);  // OpenSim 4: no function -> Constant(0); <location> ignored
  EXPECT_NEAR(v.location_functions[2]->value(0.3), 0.07, 1e-15);

  // 1.x: MuscleViaPoint <coordinates>, MovingMusclePoint <XAttachment>.
  const std::string pts1 = R"(<MuscleViaPoint name=""><location>0.01 -0.1 0.02</location><body>link</body>
            <range>-0.5 0.25</range><coordinates>q</coordinates></MuscleViaPoint>
          <MovingMusclePoint name=""><location>0 0 0</location><body>link</body>
            <XAttachment><SimmSpline><x>-1 0 1</x><y>0 0.2 0.3</y></SimmSpline></XAttachment>
            <x_coordinate>q</x_coordinate></MovingMusclePoint>
          )";
  const Model m1 = readOsimString(replaced(kTinyOld, p2, pts1 + p2), "tiny_old.osim");
  const auto& path1 = m1.muscles.at(0).path;
  ASSERT_EQ(path1.size(), 4u);
  EXPECT_TRUE(path1[1].isConditional());
  EXPECT_EQ(path1[1].condition_coordinate, "q");
  EXPECT_TRUE(path1[2].isMoving());
  EXPECT_EQ(path1[2].location_coordinates[0], "q");
}

TEST(PathPointsReader, BadInput) {
  const std::string bad_coord = replaced(kCond4, "<socket_coordinate>/jointset/pin/q<", "<socket_coordinate>/jointset/pin/knee<");
  expectOsimError(replaced(kTiny4, kP2_4, bad_coord + kP2_4),
                  {"ConditionalPathPoint", "unknown coordinate reference '/jointset/pin/knee'", "expected one of: q"});
  const std::string bad_x = replaced(kCond4, "<socket_x_coordinate>/jointset/pin/q<", "<socket_x_coordinate>hip<");
  expectOsimError(replaced(kTiny4, kP2_4, bad_x + kP2_4), {"socket_x_coordinate", "unknown coordinate reference 'hip'"});
  const std::string no_range = replaced(kCond4, "<range>-0.5 0.25</range>", "");
  expectOsimError(replaced(kTiny4, kP2_4, no_range + kP2_4), {"ConditionalPathPoint", "range"});
  const std::string bad_range = replaced(kCond4, "<range>-0.5 0.25</range>", "<range>0.5 0.25</range>");
  expectOsimError(replaced(kTiny4, kP2_4, bad_range + kP2_4), {"range", "min <= max"});
  const std::string no_coord = replaced(kCond4, "<socket_coordinate>/jointset/pin/q</socket_coordinate>", "");
  expectOsimError(replaced(kTiny4, kP2_4, no_coord + kP2_4), {"ConditionalPathPoint", "socket_coordinate"});
  const std::string no_fn = R"(<MovingPathPoint name="mov"><socket_parent_frame>/bodyset/link</socket_parent_frame>
              <x_location></x_location></MovingPathPoint>
            )";
  expectOsimError(replaced(kTiny4, kP2_4, no_fn + kP2_4), {"x_location", "function"});
}

TEST(PathPointsReader, GaitModels) {
  const std::string g2392 = std::string(SINEW_DATA_DIR) + "/gait/gait2392/subject01_simbody.osim";
  const std::string g1018 = std::string(SINEW_DATA_DIR) + "/gait/gait10dof18musc/subject01.osim";
  const Model a = readOsim(g2392);
  EXPECT_EQ(count(a, true), 26);
  EXPECT_EQ(count(a, false), 8);
  const Model b = readOsim(g1018);
  EXPECT_EQ(count(b, true), 8);
  EXPECT_EQ(count(b, false), 4);
  // rect_fem_r-P3: a moving point on tibia_r driven by knee_angle_r in x, y, z.
  bool found = false;
  for (const auto& mu : a.muscles)
    for (const auto& p : mu.path)
      if (p.name == "rect_fem_r-P3") {
        found = true;
        EXPECT_EQ(p.body, "tibia_r");
        for (int k = 0; k < 3; ++k) {
          EXPECT_TRUE(p.location_functions[k]);
          EXPECT_EQ(p.location_coordinates[k], "knee_angle_r");
        }
        // x_location: 0.988523 * SimmSpline, knot (0, 0.0617576).
        EXPECT_NEAR(p.location_functions[0]->value(0.0), 0.988523 * 0.0617576, 1e-9);
      }
  EXPECT_TRUE(found);
}
