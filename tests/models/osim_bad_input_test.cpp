// Malformed .osim and actuator files: each case throws ParseError naming the
// file, the line, the XML element path and what was expected.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "osim_fixtures.hpp"

namespace sm = sinew::models;
using fixtures::expectOsimError;
using fixtures::kTiny4;
using fixtures::kTinyOld;
using fixtures::replaced;

TEST(OsimBadInput, MissingFileAndMalformedXml) {
  try {
    sm::readOsim("/nonexistent/arm99.osim");
    FAIL();
  } catch (const sm::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/arm99.osim"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
  }
  try {
    sm::readOsimString(replaced(kTiny4, "</BodySet>", "</BodySett>"), "tiny.osim");
    FAIL();
  } catch (const sm::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("tiny.osim:"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("malformed XML"), std::string::npos);
  }
  expectOsimError(replaced(kTiny4, "Version=\"40000\"", "Version=\"four\""), {"Version", "'four'"});
}

TEST(OsimBadInput, UnknownBodyReferences) {
  expectOsimError(replaced(kTiny4, "<socket_parent_frame>/bodyset/link</socket_parent_frame>\n              <location>0.05 -0.2 0</location>",
                           "<socket_parent_frame>/bodyset/lnk</socket_parent_frame>\n              <location>0.05 -0.2 0</location>"),
                  {"Thelen2003Muscle[@name='m1']", "PathPoint[@name='m1-P2']/socket_parent_frame", "unknown body reference '/bodyset/lnk'",
                   "expected one of: ground, link"});
  expectOsimError(replaced(kTiny4, "<socket_parent>/bodyset/link</socket_parent>", "<socket_parent>/bodyset/arm</socket_parent>"),
                  {"PinJoint[@name='pin']/frames/PhysicalOffsetFrame[@name='link_offset']/socket_parent", "'/bodyset/arm'"});
  expectOsimError(replaced(kTiny4, "<Marker name=\"tip\"><socket_parent_frame>/bodyset/link", "<Marker name=\"tip\"><socket_parent_frame>/bodyset/foot"),
                  {"Marker[@name='tip']", "'/bodyset/foot'"});
  expectOsimError(replaced(kTinyOld, "<parent_body>ground</parent_body>", "<parent_body>torso</parent_body>"),
                  {"CustomJoint[@name='hinge']/parent_body", "unknown body reference 'torso'"});
  expectOsimError(replaced(kTinyOld, "<body>link</body>", "<body>lnk</body>"), {"PathPoint[@name='p2']/body", "'lnk'"});
}

TEST(OsimBadInput, UnknownCoordinateReferences) {
  expectOsimError(replaced(kTinyOld, "<coordinates>q</coordinates>", "<coordinates>qq</coordinates>"),
                  {"TransformAxis[@name='rotation3']/coordinates", "unknown coordinate reference 'qq'", "q"});
  expectOsimError(replaced(kTiny4, "</objects></ForceSet>",
                           "<CoordinateActuator name=\"res\"><coordinate>elbow</coordinate></CoordinateActuator></objects></ForceSet>"),
                  {"CoordinateActuator[@name='res']/coordinate", "unknown coordinate reference 'elbow'", "expected one of: q"});
  // Separate actuator file checked against a model.
  const std::string path = (std::filesystem::temp_directory_path() / ("sinew_bad_act_" + std::to_string(::getpid()) + ".xml")).string();
  {
    std::ofstream(path) << "<?xml version=\"1.0\"?>\n<OpenSimDocument Version=\"20302\">\n<ForceSet><objects>\n"
                           "<CoordinateActuator name=\"r\">\n<coordinate> nope </coordinate>\n</CoordinateActuator>\n"
                           "</objects></ForceSet></OpenSimDocument>\n";
  }
  const sm::Model m = sm::readOsimString(kTiny4, "tiny.osim");
  try {
    sm::readActuators(path, m);
    FAIL();
  } catch (const sm::ParseError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find(path + ":5: /OpenSimDocument/ForceSet/objects/CoordinateActuator[@name='r']/coordinate"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'nope'"), std::string::npos) << msg;
  }
  EXPECT_EQ(sm::readActuators(path).size(), 1u);  // no model: no check
  std::filesystem::remove(path);
}

TEST(OsimBadInput, UnknownWrapObjectReference) {
  expectOsimError(replaced(kTiny4, "<wrap_object>cyl</wrap_object>", "<wrap_object>sphere9</wrap_object>"),
                  {"PathWrap[@name='w']/wrap_object", "unknown wrap object reference 'sphere9'", "expected one of: cyl"});
  expectOsimError(replaced(kTiny4, "<range>-1 -1</range></PathWrap>", "<range>1 5</range></PathWrap>"),
                  {"PathWrap[@name='w']/range", "1..2", "got 1 5"});
}

TEST(OsimBadInput, NegativeMassAndInertia) {
  expectOsimError(replaced(kTiny4, "<mass>2.5</mass>", "<mass>-2.5</mass>"),
                  {"Body[@name='link']/mass", "expected mass >= 0, got -2.5"});
  expectOsimError(replaced(kTinyOld, "<inertia_yy>0.02</inertia_yy>", "<inertia_yy>-0.02</inertia_yy>"),
                  {"Body[@name='link']/inertia_yy", ">= 0"});
}

TEST(OsimBadInput, NegativeOrZeroWrapSizes) {
  expectOsimError(replaced(kTiny4, "<radius>0.02</radius>", "<radius>-0.02</radius>"),
                  {"WrapCylinder[@name='cyl']/radius", "expected radius > 0, got -0.02"});
  expectOsimError(replaced(kTiny4, "<radius>0.02</radius>", "<radius>0</radius>"), {"radius > 0"});
  expectOsimError(replaced(kTiny4, "<length>0.1</length>", "<length>-1</length>"), {"length >= 0"});
  expectOsimError(replaced(kTiny4, "<radius>0.02</radius>\n            <length>0.1</length>", ""),
                  {"WrapCylinder[@name='cyl']", "expected a <radius> element"});
  expectOsimError(replaced(replaced(kTiny4, "<WrapCylinder name=\"cyl\">", "<WrapEllipsoid name=\"cyl\"><dimensions>0.1 -0.2 0.1</dimensions>"),
                           "</WrapCylinder>", "</WrapEllipsoid>"),
                  {"WrapEllipsoid[@name='cyl']/dimensions", "ellipsoid radius > 0"});
  expectOsimError(replaced(kTiny4, "<quadrant>+y</quadrant>", "<quadrant>up</quadrant>"), {"quadrant", "'up'"});
}

TEST(OsimBadInput, NonUnitAxis) {
  expectOsimError(replaced(kTinyOld, "<axis>0.6 0 0.8</axis>", "<axis>0.6 0 0.9</axis>"),
                  {"CustomJoint[@name='hinge']/SpatialTransform/TransformAxis[@name='rotation3']/axis",
                   "expected a unit axis", "|axis| = 1.08"});
  // Just inside the tolerance is accepted.
  EXPECT_NO_THROW(sm::readOsimString(replaced(kTinyOld, "<axis>0.6 0 0.8</axis>", "<axis>0.6 0 0.8000005</axis>"), "x.osim"));
}

// opensim-models leg6dof9musc, leg39, Jumper, SoccerKick: ankle_r's axis
// '-0.105 -0.174 0.979' has |axis| = 0.99987. OpenSim loads them (Simbody makes
// the axis a UnitVec3); sinew normalises it with a warning naming the joint.
TEST(OsimBadInput, NearUnitPinAxisIsNormalisedWithAWarning) {
  const sm::Model m = sm::readOsimString(replaced(kTinyOld, "<axis>0.6 0 0.8</axis>", "<axis>-0.105 -0.174 0.979</axis>"), "x.osim");
  const sm::Joint* hinge = nullptr;
  for (const auto& j : m.joints) if (j.name == "hinge") hinge = &j;
  ASSERT_NE(hinge, nullptr);
  ASSERT_EQ(hinge->type, sm::JointType::Pin);
  const double n0 = std::sqrt(0.105 * 0.105 + 0.174 * 0.174 + 0.979 * 0.979);
  EXPECT_GT(std::abs(n0 - 1.0), 1e-6);  // the input really is off unit length
  const auto& a = hinge->axis;
  EXPECT_NEAR(std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), 1.0, 1e-12);
  EXPECT_NEAR(a[0], -0.105 / n0, 1e-12);
  EXPECT_NEAR(a[1], -0.174 / n0, 1e-12);
  EXPECT_NEAR(a[2], 0.979 / n0, 1e-12);
  bool warned = false;
  for (const auto& w : m.warnings) {
    warned = warned || (w.find("hinge") != std::string::npos && w.find("normalised") != std::string::npos &&
                        w.find("0.99987") != std::string::npos);
  }
  EXPECT_TRUE(warned) << (m.warnings.empty() ? std::string("no warnings") : m.warnings.front());
  // Beyond the normalisation tolerance (|axis| = 1.002) it is still an error.
  expectOsimError(replaced(kTinyOld, "<axis>0.6 0 0.8</axis>", "<axis>0.6 0 0.8016</axis>"),
                  {"TransformAxis[@name='rotation3']/axis", "expected a unit axis", "|axis| = 1.00"});
}

TEST(OsimBadInput, NonNumericAndNonFiniteValues) {
  expectOsimError(replaced(kTiny4, "<mass>2.5</mass>", "<mass>heavy</mass>"), {"Body[@name='link']/mass", "expected a finite number, got 'heavy'"});
  expectOsimError(replaced(kTiny4, "<mass>2.5</mass>", "<mass>nan</mass>"), {"/mass", "'nan'"});
  expectOsimError(replaced(kTiny4, "<max_isometric_force>100<", "<max_isometric_force>inf<"), {"max_isometric_force", "'inf'"});
  expectOsimError(replaced(kTiny4, "<mass_center>0 -0.1 0</mass_center>", "<mass_center>0 -0.1</mass_center>"),
                  {"mass_center", "expected 3 numbers, got 2"});
  expectOsimError(replaced(kTiny4, "<clamped>true</clamped>", "<clamped>yes please</clamped>"), {"clamped", "true or false"});
  expectOsimError(replaced(kTiny4, "<range>-1 1</range>", "<range>1 -1</range>"), {"Coordinate[@name='q']/range", "min <= max"});
}

TEST(OsimBadInput, InvalidMuscleParameters) {
  expectOsimError(replaced(kTiny4, "<optimal_fiber_length>0.1<", "<optimal_fiber_length>0<"),
                  {"Thelen2003Muscle[@name='m1']/optimal_fiber_length", "expected optimal_fiber_length in (0"});
  expectOsimError(replaced(kTiny4, "<tendon_slack_length>0.2</tendon_slack_length>", ""),
                  {"Thelen2003Muscle[@name='m1']", "expected a <tendon_slack_length> element"});
  expectOsimError(replaced(kTiny4, "<max_isometric_force>100</max_isometric_force>",
                           "<max_isometric_force>100</max_isometric_force><pennation_angle_at_optimal>2</pennation_angle_at_optimal>"),
                  {"pennation_angle_at_optimal", "got 2"});
}

TEST(OsimBadInput, UnsupportedElementsAreErrors) {
  // Other joint types.
  std::string ellipsoid =
      replaced(replaced(kTiny4, "<PinJoint name=\"pin\">", "<EllipsoidJoint name=\"pin\">"), "</PinJoint>", "</EllipsoidJoint>");
  expectOsimError(ellipsoid, {"EllipsoidJoint[@name='pin']", "unsupported joint type <EllipsoidJoint>", "BallJoint"});
  // A BallJoint needs its three rotations.
  std::string ball = replaced(replaced(kTiny4, "<PinJoint name=\"pin\">", "<BallJoint name=\"pin\">"), "</PinJoint>", "</BallJoint>");
  expectOsimError(ball, {"BallJoint[@name='pin']", "BallJoint expects 3 coordinates", "got 1 (q)"});
  // A CustomJoint with a non-zero constant or a non-identity function is a
  // Custom (FunctionBased) joint now, not an error.
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"<Constant><value>0</value></Constant></function><coordinates></coordinates><axis>0 1 0</axis>",
            "<Constant><value>0.3</value></Constant></function><coordinates></coordinates><axis>0 1 0</axis>"},
           {"<LinearFunction><coefficients>1 0</coefficients>", "<LinearFunction><coefficients>2 0</coefficients>"}}) {
    const sm::Model m = sm::readOsimString(replaced(kTinyOld, from, to), "x.osim");
    ASSERT_EQ(m.joints.size(), 1u);
    EXPECT_EQ(m.joints[0].type, sm::JointType::Custom);
    EXPECT_EQ(m.joints[0].coordinates.size(), 1u);
  }
  // Unsupported function and constraint types name the element.
  expectOsimError(replaced(kTinyOld, "<LinearFunction><coefficients>1 0</coefficients></LinearFunction>",
                           "<StepFunction><start_time>0</start_time></StepFunction>"),
                  {"StepFunction", "unsupported function"});
  expectOsimError(replaced(kTiny4, "  </Model>", "<ConstraintSet><objects><WeldConstraint name=\"c\"/></objects></ConstraintSet></Model>"),
                  {"WeldConstraint[@name='c']", "unsupported constraint type <WeldConstraint>"});
  // Unsupported wrap object type.
  expectOsimError(replaced(replaced(kTiny4, "<WrapCylinder name=\"cyl\">", "<WrapDoubleCylinderObst name=\"cyl\">"), "</WrapCylinder>",
                           "</WrapDoubleCylinderObst>"),
                  {"WrapDoubleCylinderObst[@name='cyl']", "unsupported wrap object type"});
  // Non-SI units.
  expectOsimError(replaced(kTiny4, "<gravity>", "<length_units>mm</length_units><gravity>"), {"length_units", "meters"});
}

TEST(OsimBadInput, BrokenTrees) {
  // Body without a joint.
  expectOsimError(replaced(kTiny4, "    </objects></BodySet>", "      <Body name=\"loose\"><mass>1</mass></Body>\n    </objects></BodySet>"),
                  {"Body[@name='loose']", "no joint connecting it"});
  // Two joints onto the same child.
  const std::string twice = replaced(kTiny4, "<JointSet><objects>", R"(<JointSet><objects>
      <WeldJoint name="again"><socket_parent_frame>/ground</socket_parent_frame><socket_child_frame>/bodyset/link</socket_child_frame></WeldJoint>)");
  expectOsimError(twice, {"PinJoint[@name='pin']", "already the child of joint 'again'"});
  // Duplicate names.
  expectOsimError(replaced(kTiny4, "<Marker name=\"tip\">", "<Marker name=\"tip\"><socket_parent_frame>/ground</socket_parent_frame></Marker><Marker name=\"tip\">"),
                  {"duplicate marker name 'tip'"});
}
