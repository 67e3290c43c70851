// .osim reader on tiny inline fixtures: both layouts, joint kinds, tree order,
// OpenSim 4 defaults, wrap shapes, Millard parameters, warnings.
#include <gtest/gtest.h>

#include <cmath>

#include "osim_fixtures.hpp"
#include "sinew/models/model_json.hpp"

namespace sm = sinew::models;
using fixtures::kTiny4;
using fixtures::kTinyOld;
using fixtures::replaced;

namespace {
bool hasWarning(const sm::Model& m, const std::string& fragment) {
  for (const auto& w : m.warnings) {
    if (w.find(fragment) != std::string::npos) return true;
  }
  return false;
}
}  // namespace

TEST(OsimReader, Layout4Fixture) {
  const sm::Model m = sm::readOsimString(kTiny4, "tiny.osim");
  EXPECT_EQ(m.name, "tiny");
  EXPECT_EQ(m.source_file, "tiny.osim");
  EXPECT_DOUBLE_EQ(m.gravity[1], -9.81);
  ASSERT_EQ(m.bodies.size(), 1u);
  EXPECT_DOUBLE_EQ(m.bodies[0].inertia[2], 0.03);
  ASSERT_EQ(m.joints.size(), 1u);
  const sm::Joint& j = m.joints[0];
  EXPECT_EQ(j.type, sm::JointType::Pin);
  EXPECT_EQ(j.source_type, "PinJoint");
  EXPECT_EQ(j.axis, (sm::Vec3{0, 0, 1}));  // PinJoint rotates about Z
  EXPECT_EQ(j.parent_frame.body, "ground");
  EXPECT_EQ(j.parent_frame.translation, (sm::Vec3{0, 1, 0}));
  ASSERT_TRUE(j.coordinate);
  EXPECT_DOUBLE_EQ(j.coordinate->default_value, 0.1);
  EXPECT_TRUE(j.coordinate->clamped);
  EXPECT_EQ(m.wrap_objects[0].quadrant, "y");  // "+y" normalised
  EXPECT_EQ(m.markers[0].body, "link");
  EXPECT_TRUE(m.warnings.empty());
}

TEST(OsimReader, OldLayoutWithDrivenAxisInRotation3) {
  const sm::Model m = sm::readOsimString(kTinyOld, "tiny_old.osim");
  EXPECT_EQ(m.ground_name, "ground");
  ASSERT_EQ(m.bodies.size(), 1u);  // ground is not a body
  EXPECT_DOUBLE_EQ(m.bodies[0].inertia[1], 0.02);
  const sm::Joint& j = m.joints.at(0);
  EXPECT_EQ(j.type, sm::JointType::Pin);
  EXPECT_EQ(j.axis, (sm::Vec3{0.6, 0, 0.8}));
  EXPECT_EQ(j.parent_frame.name, "ground_offset");  // synthesized OpenSim 4 names
  EXPECT_EQ(j.child_frame.name, "link_offset");
  EXPECT_EQ(j.parent_frame.translation, (sm::Vec3{0, 1, 0}));
  const sm::Muscle& mu = m.muscles.at(0);
  EXPECT_DOUBLE_EQ(mu.params.pennation_angle_at_optimal, 0.1);  // old name pennation_angle
  EXPECT_DOUBLE_EQ(mu.params.max_contraction_velocity, 8);      // old name Vmax
  EXPECT_EQ(mu.path[0].body, "ground");
  EXPECT_TRUE(mu.applies_force);
  EXPECT_TRUE(sm::readOsimString(replaced(kTinyOld, "<isDisabled>false", "<isDisabled>true"), "x.osim")
                  .muscles[0].applies_force == false);
}

TEST(OsimReader, SliderWeldAndCustomTranslation) {
  // SliderJoint translates along X.
  std::string xml = replaced(kTiny4, "<PinJoint name=\"pin\">", "<SliderJoint name=\"pin\">");
  xml = replaced(xml, "</PinJoint>", "</SliderJoint>");
  sm::Model m = sm::readOsimString(xml, "tiny.osim");
  EXPECT_EQ(m.joints[0].type, sm::JointType::Slider);
  EXPECT_EQ(m.joints[0].axis, (sm::Vec3{1, 0, 0}));
  EXPECT_FALSE(m.joints[0].coordinate->rotational);

  // WeldJoint has no coordinate; the muscle's path still reads.
  xml = replaced(kTiny4, "<PinJoint name=\"pin\">", "<WeldJoint name=\"pin\">");
  xml = replaced(xml, "</PinJoint>", "</WeldJoint>");
  xml = replaced(xml, R"(<Coordinate name="q"><default_value>0.1</default_value><range>-1 1</range><clamped>true</clamped></Coordinate>)", "");
  m = sm::readOsimString(xml, "tiny.osim");
  EXPECT_EQ(m.joints[0].type, sm::JointType::Weld);
  EXPECT_TRUE(m.coordinates().empty());

  // CustomJoint driving translation2 → Slider along that axis.
  xml = replaced(kTinyOld, "<coordinates>q</coordinates><axis>0.6 0 0.8</axis>", "<coordinates></coordinates><axis>0.6 0 0.8</axis>");
  xml = replaced(xml, "<LinearFunction><coefficients>1 0</coefficients></LinearFunction>", "<Constant><value>0</value></Constant>");
  xml = replaced(xml, R"(<TransformAxis name="translation1"><function><Constant><value>0</value></Constant></function><coordinates></coordinates><axis>1 0 0</axis>)",
                 R"(<TransformAxis name="translation2"><function><LinearFunction><coefficients>1 0</coefficients></LinearFunction></function><coordinates>q</coordinates><axis>0 1 0</axis>)");
  xml = replaced(xml, "<motion_type>rotational</motion_type>", "<motion_type>translational</motion_type>");
  m = sm::readOsimString(xml, "tiny_old.osim");
  EXPECT_EQ(m.joints[0].type, sm::JointType::Slider);
  EXPECT_EQ(m.joints[0].axis, (sm::Vec3{0, 1, 0}));
  EXPECT_FALSE(m.joints[0].coordinate->rotational);
}

TEST(OsimReader, JointsAreOrderedParentBeforeChild) {
  // Second body "hand" on "link", listed first in the JointSet.
  std::string xml = replaced(kTiny4, "    </objects></BodySet>", R"(      <Body name="hand"><mass>0.5</mass></Body>
    </objects></BodySet>)");
  xml = replaced(xml, "<JointSet><objects>", R"(<JointSet><objects>
      <WeldJoint name="wrist">
        <socket_parent_frame>/bodyset/link</socket_parent_frame>
        <socket_child_frame>/bodyset/hand</socket_child_frame>
      </WeldJoint>)");
  const sm::Model m = sm::readOsimString(xml, "tiny.osim");
  ASSERT_EQ(m.joints.size(), 2u);
  EXPECT_EQ(m.joints[0].name, "pin");
  EXPECT_EQ(m.joints[1].name, "wrist");
  EXPECT_EQ(m.joints[1].parent_frame.body, "link");  // socket straight to a body
  EXPECT_EQ(m.joints[1].parent_frame.translation, (sm::Vec3{0, 0, 0}));
}

TEST(OsimReader, ThelenDefaultsAndMinControlFollowsMinimumActivation) {
  sm::Model m = sm::readOsimString(kTiny4, "tiny.osim");
  const sm::MuscleParams& p = m.muscles[0].params;
  EXPECT_DOUBLE_EQ(p.max_contraction_velocity, 10);
  EXPECT_DOUBLE_EQ(p.activation_time_constant, 0.01);
  EXPECT_DOUBLE_EQ(p.deactivation_time_constant, 0.04);
  EXPECT_DOUBLE_EQ(p.FmaxTendonStrain, 0.033);
  EXPECT_DOUBLE_EQ(p.FmaxMuscleStrain, 0.6);
  EXPECT_DOUBLE_EQ(p.KshapeActive, 0.5);
  EXPECT_DOUBLE_EQ(p.KshapePassive, 4.0);
  EXPECT_DOUBLE_EQ(p.Af, 0.3);
  EXPECT_DOUBLE_EQ(p.Flen, 1.8);
  EXPECT_DOUBLE_EQ(p.fv_linear_extrap_threshold, 0.95);
  EXPECT_DOUBLE_EQ(p.maximum_pennation_angle, std::acos(0.1));
  EXPECT_DOUBLE_EQ(p.minimum_activation, 0.01);
  EXPECT_DOUBLE_EQ(p.default_activation, 0.05);
  EXPECT_DOUBLE_EQ(p.pennation_angle_at_optimal, 0.0);
  EXPECT_DOUBLE_EQ(m.muscles[0].min_control, 0.01);
  EXPECT_DOUBLE_EQ(m.muscles[0].max_control, 1.0);

  const std::string with = replaced(kTiny4, "<tendon_slack_length>0.2</tendon_slack_length>",
                                    "<tendon_slack_length>0.2</tendon_slack_length><minimum_activation>0.05</minimum_activation>"
                                    "<fv_linear_extrap_threshold>0.9</fv_linear_extrap_threshold>");
  m = sm::readOsimString(with, "tiny.osim");
  EXPECT_DOUBLE_EQ(m.muscles[0].params.minimum_activation, 0.05);
  EXPECT_DOUBLE_EQ(m.muscles[0].min_control, 0.05);  // omitted min_control = minimum_activation
  EXPECT_DOUBLE_EQ(m.muscles[0].params.fv_linear_extrap_threshold, 0.9);

  m = sm::readOsimString(replaced(with, "<minimum_activation>", "<min_control>0.02</min_control><minimum_activation>"), "tiny.osim");
  EXPECT_DOUBLE_EQ(m.muscles[0].min_control, 0.02);  // explicit wins
}

TEST(OsimReader, MillardParametersAndDefaults) {
  std::string xml = replaced(kTiny4, "<Thelen2003Muscle name=\"m1\">", "<Millard2012EquilibriumMuscle name=\"m1\">");
  xml = replaced(xml, "</Thelen2003Muscle>", "</Millard2012EquilibriumMuscle>");
  sm::Model m = sm::readOsimString(xml, "tiny.osim");
  ASSERT_EQ(m.muscles.size(), 1u);
  const sm::Muscle& mu = m.muscles[0];
  EXPECT_EQ(mu.type, sm::MuscleType::Millard2012Equilibrium);
  EXPECT_DOUBLE_EQ(mu.params.fiber_damping, 0.1);
  EXPECT_DOUBLE_EQ(mu.params.tendon_strain_at_one_norm_force, 0.049);
  EXPECT_DOUBLE_EQ(mu.params.default_fiber_length, 0.1);  // = optimal fibre length
  EXPECT_DOUBLE_EQ(mu.params.minimum_activation, 0.01);
  EXPECT_DOUBLE_EQ(mu.min_control, 0.01);

  xml = replaced(xml, "<tendon_slack_length>0.2</tendon_slack_length>",
                 "<tendon_slack_length>0.2</tendon_slack_length><fiber_damping>0.01</fiber_damping>"
                 "<TendonForceLengthCurve><strain_at_one_norm_force>0.1</strain_at_one_norm_force></TendonForceLengthCurve>"
                 "<ForceVelocityCurve><concentric_curviness>0.5</concentric_curviness></ForceVelocityCurve>");
  m = sm::readOsimString(xml, "tiny.osim");
  EXPECT_DOUBLE_EQ(m.muscles[0].params.fiber_damping, 0.01);
  EXPECT_DOUBLE_EQ(m.muscles[0].params.tendon_strain_at_one_norm_force, 0.1);
  EXPECT_DOUBLE_EQ(m.muscles[0].params.millard.force_velocity.concentric_curviness, 0.5);  // curves are read
  EXPECT_DOUBLE_EQ(m.muscles[0].params.millard.tendon_force_length.stiffness_at_one_norm_force, 1.375 / 0.1);
  EXPECT_FALSE(hasWarning(m, "ForceVelocityCurve")) << "the curve properties are used, not warned about";
}

TEST(OsimReader, SphereEllipsoidTorus) {
  const std::string cyl = R"(<WrapCylinder name="cyl">
            <xyz_body_rotation>0 0 0</xyz_body_rotation>
            <translation>0 -0.05 0</translation>
            <quadrant>+y</quadrant>
            <radius>0.02</radius>
            <length>0.1</length>
          </WrapCylinder>)";
  const std::string shapes = R"(<WrapSphere name="cyl"><radius>0.03</radius><quadrant>-z</quadrant><active>false</active></WrapSphere>
          <WrapEllipsoid name="ell"><dimensions>0.01 0.02 0.03</dimensions><xyz_body_rotation>0.1 0.2 0.3</xyz_body_rotation></WrapEllipsoid>
          <WrapTorus name="tor"><inner_radius>0.01</inner_radius><outer_radius>0.05</outer_radius></WrapTorus>)";
  const sm::Model m = sm::readOsimString(replaced(kTiny4, cyl, shapes), "tiny.osim");
  ASSERT_EQ(m.wrap_objects.size(), 3u);
  EXPECT_EQ(m.wrap_objects[0].shape, sm::WrapShape::Sphere);
  EXPECT_DOUBLE_EQ(m.wrap_objects[0].radius, 0.03);
  EXPECT_EQ(m.wrap_objects[0].quadrant, "-z");
  EXPECT_FALSE(m.wrap_objects[0].active);
  EXPECT_EQ(m.wrap_objects[1].dimensions, (sm::Vec3{0.01, 0.02, 0.03}));
  EXPECT_EQ(m.wrap_objects[1].xyz_body_rotation, (sm::Vec3{0.1, 0.2, 0.3}));
  EXPECT_EQ(m.wrap_objects[1].quadrant, "all");
  EXPECT_DOUBLE_EQ(m.wrap_objects[2].inner_radius, 0.01);
  EXPECT_DOUBLE_EQ(m.wrap_objects[2].outer_radius, 0.05);
  EXPECT_EQ(m.wrap_objects[2].body, "link");
}

TEST(OsimReader, CoordinateActuatorInModelAndUnsupportedForcesWarn) {
  const std::string extra = R"(<CoordinateActuator name="res"><coordinate>q</coordinate><optimal_force>10</optimal_force>
          <min_control>-infinity</min_control><max_control>5</max_control></CoordinateActuator>
        <CoordinateLimitForce name="lim"><coordinate>q</coordinate></CoordinateLimitForce>
      </objects></ForceSet>)";
  const sm::Model m = sm::readOsimString(replaced(kTiny4, "</objects></ForceSet>", extra), "tiny.osim");
  ASSERT_EQ(m.actuators.size(), 1u);
  EXPECT_EQ(m.actuators[0].coordinate, "q");
  EXPECT_DOUBLE_EQ(m.actuators[0].optimal_force, 10);
  EXPECT_EQ(m.actuators[0].min_control, -sm::kUnbounded);
  EXPECT_DOUBLE_EQ(m.actuators[0].max_control, 5);
  EXPECT_TRUE(hasWarning(m, "CoordinateLimitForce")) << "unsupported force must not be dropped silently";
  EXPECT_TRUE(hasWarning(m, "'lim'"));
}

TEST(OsimReader, UnknownPropertiesAndIgnoredSetsAreWarned) {
  std::string xml = replaced(kTiny4, "<max_isometric_force>", "<frobnication>3</frobnication><max_isometric_force>");
  xml = replaced(xml, "  </Model>", R"(    <ContactGeometrySet><objects><ContactSphere name="ball"/></objects></ContactGeometrySet>
    <ProbeSet><objects><JointInternalPowerProbe name="pp"/></objects></ProbeSet>
  </Model>)");
  const sm::Model m = sm::readOsimString(xml, "tiny.osim");
  EXPECT_TRUE(hasWarning(m, "<frobnication>"));
  EXPECT_TRUE(hasWarning(m, "ContactSphere"));
  EXPECT_TRUE(hasWarning(m, "JointInternalPowerProbe"));
}

TEST(OsimReader, JsonSummaryHasCountsAndNumbers) {
  const sm::Model m = sm::readOsim(std::string(SINEW_DATA_DIR) + "/arm26/arm26.osim");
  const nlohmann::json j = sm::toJson(m);
  EXPECT_EQ(j["format_version"], 40000);
  ASSERT_EQ(j["bodies"].size(), 3u);
  ASSERT_EQ(j["joints"].size(), 3u);
  ASSERT_EQ(j["coordinates"].size(), 2u);
  ASSERT_EQ(j["muscles"].size(), 6u);
  ASSERT_EQ(j["wrap_objects"].size(), 4u);
  EXPECT_EQ(j["markers"].size(), 3u);
  EXPECT_TRUE(j["actuators"].empty());
  EXPECT_TRUE(j["warnings"].empty());
  for (const char* list : {"bodies", "joints", "coordinates", "muscles", "wrap_objects", "markers"}) {
    for (const auto& o : j[list]) EXPECT_TRUE(o.contains("name") && o["name"].is_string()) << list;
  }
  EXPECT_EQ(j["coordinates"][1]["name"], "r_elbow_flex");
  EXPECT_DOUBLE_EQ(j["coordinates"][1]["range"][1].get<double>(), 2.26892803);
  EXPECT_EQ(j["joints"][1]["type"], "Pin");
  EXPECT_EQ(j["joints"][1]["parent_body"], "base");
  EXPECT_DOUBLE_EQ(j["muscles"][0]["params"]["max_isometric_force"].get<double>(), 798.52);
  EXPECT_EQ(j["muscles"][3]["path"].size(), 9u);
  EXPECT_EQ(j["muscles"][3]["wraps"][0]["range"][0], 2);
  EXPECT_EQ(j["wrap_objects"][0]["type"], "WrapCylinder");
  EXPECT_EQ(j["wrap_objects"][0]["body"], "base");
  EXPECT_DOUBLE_EQ(j["wrap_objects"][0]["radius"].get<double>(), 0.003);
  EXPECT_EQ(j["wrap_objects"][1]["dimensions"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["gravity"][1].get<double>(), -9.8066);
}
