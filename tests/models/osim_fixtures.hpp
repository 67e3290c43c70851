// Tiny inline .osim fixtures for the reader tests: one body on a pin joint,
// one Thelen muscle wrapping one cylinder. Tests edit a copy with replaced().
#pragma once

#include <gtest/gtest.h>

#include <regex>
#include <string>
#include <vector>

#include "sinew/models/errors.hpp"
#include "sinew/models/model.hpp"

namespace fixtures {

// OpenSim 4 layout.
inline const std::string kTiny4 = R"(<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="40000">
  <Model name="tiny">
    <Ground name="ground"/>
    <gravity>0 -9.81 0</gravity>
    <BodySet><objects>
      <Body name="link">
        <mass>2.5</mass>
        <mass_center>0 -0.1 0</mass_center>
        <inertia>0.01 0.02 0.03 0 0 0</inertia>
        <WrapObjectSet><objects>
          <WrapCylinder name="cyl">
            <xyz_body_rotation>0 0 0</xyz_body_rotation>
            <translation>0 -0.05 0</translation>
            <quadrant>+y</quadrant>
            <radius>0.02</radius>
            <length>0.1</length>
          </WrapCylinder>
        </objects></WrapObjectSet>
      </Body>
    </objects></BodySet>
    <JointSet><objects>
      <PinJoint name="pin">
        <socket_parent_frame>ground_offset</socket_parent_frame>
        <socket_child_frame>link_offset</socket_child_frame>
        <coordinates>
          <Coordinate name="q"><default_value>0.1</default_value><range>-1 1</range><clamped>true</clamped></Coordinate>
        </coordinates>
        <frames>
          <PhysicalOffsetFrame name="ground_offset">
            <socket_parent>/ground</socket_parent>
            <translation>0 1 0</translation>
            <orientation>0 0 0</orientation>
          </PhysicalOffsetFrame>
          <PhysicalOffsetFrame name="link_offset">
            <socket_parent>/bodyset/link</socket_parent>
            <translation>0 0 0</translation>
            <orientation>0 0 0</orientation>
          </PhysicalOffsetFrame>
        </frames>
      </PinJoint>
    </objects></JointSet>
    <ForceSet><objects>
      <Thelen2003Muscle name="m1">
        <GeometryPath name="geometrypath">
          <PathPointSet><objects>
            <PathPoint name="m1-P1">
              <socket_parent_frame>/ground</socket_parent_frame>
              <location>0.05 0.9 0</location>
            </PathPoint>
            <PathPoint name="m1-P2">
              <socket_parent_frame>/bodyset/link</socket_parent_frame>
              <location>0.05 -0.2 0</location>
            </PathPoint>
          </objects></PathPointSet>
          <PathWrapSet><objects>
            <PathWrap name="w"><wrap_object>cyl</wrap_object><method>hybrid</method><range>-1 -1</range></PathWrap>
          </objects></PathWrapSet>
        </GeometryPath>
        <max_isometric_force>100</max_isometric_force>
        <optimal_fiber_length>0.1</optimal_fiber_length>
        <tendon_slack_length>0.2</tendon_slack_length>
      </Thelen2003Muscle>
    </objects></ForceSet>
    <MarkerSet><objects>
      <Marker name="tip"><socket_parent_frame>/bodyset/link</socket_parent_frame><location>0 -0.3 0</location></Marker>
    </objects></MarkerSet>
  </Model>
</OpenSimDocument>
)";

// Pre-4.0 layout (Version 20302): ground body, nested CustomJoint with the
// driven axis in the rotation3 slot, MusclePoint-free GeometryPath.
inline const std::string kTinyOld = R"(<?xml version="1.0" encoding="UTF-8"?>
<OpenSimDocument Version="20302">
  <Model name="tiny_old">
    <gravity>0 -9.81 0</gravity>
    <BodySet><objects>
      <Body name="ground"><mass>0</mass><Joint/></Body>
      <Body name="link">
        <mass>2.5</mass>
        <mass_center>0 -0.1 0</mass_center>
        <inertia_xx>0.01</inertia_xx><inertia_yy>0.02</inertia_yy><inertia_zz>0.03</inertia_zz>
        <inertia_xy>0</inertia_xy><inertia_xz>0</inertia_xz><inertia_yz>0</inertia_yz>
        <Joint>
          <CustomJoint name="hinge">
            <parent_body>ground</parent_body>
            <location_in_parent>0 1 0</location_in_parent>
            <orientation_in_parent>0 0 0</orientation_in_parent>
            <location>0 0 0</location>
            <orientation>0 0 0</orientation>
            <CoordinateSet><objects>
              <Coordinate name="q"><motion_type>rotational</motion_type><range>-1 1</range></Coordinate>
            </objects></CoordinateSet>
            <SpatialTransform>
              <TransformAxis name="rotation1"><function><Constant><value>0</value></Constant></function><coordinates></coordinates><axis>1 0 0</axis></TransformAxis>
              <TransformAxis name="rotation2"><function><Constant><value>0</value></Constant></function><coordinates></coordinates><axis>0 1 0</axis></TransformAxis>
              <TransformAxis name="rotation3"><function><LinearFunction><coefficients>1 0</coefficients></LinearFunction></function><coordinates>q</coordinates><axis>0.6 0 0.8</axis></TransformAxis>
              <TransformAxis name="translation1"><function><Constant><value>0</value></Constant></function><coordinates></coordinates><axis>1 0 0</axis></TransformAxis>
            </SpatialTransform>
          </CustomJoint>
        </Joint>
      </Body>
    </objects></BodySet>
    <ForceSet><objects>
      <Thelen2003Muscle name="m1">
        <isDisabled>false</isDisabled>
        <GeometryPath><PathPointSet><objects>
          <PathPoint name="p1"><location>0.05 0.9 0</location><body>ground</body></PathPoint>
          <PathPoint name="p2"><location>0.05 -0.2 0</location><body>link</body></PathPoint>
        </objects></PathPointSet></GeometryPath>
        <max_isometric_force>100</max_isometric_force>
        <optimal_fiber_length>0.1</optimal_fiber_length>
        <tendon_slack_length>0.2</tendon_slack_length>
        <pennation_angle>0.1</pennation_angle>
        <Vmax>8</Vmax>
      </Thelen2003Muscle>
    </objects></ForceSet>
  </Model>
</OpenSimDocument>
)";

// Copy of `text` with the first occurrence of `from` replaced; fails the
// test if `from` is absent (so a fixture edit cannot silently do nothing).
inline std::string replaced(const std::string& text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture has no '" << from << "'";
  if (at == std::string::npos) return text;
  std::string out = text;
  out.replace(at, from.size(), to);
  return out;
}

// Reads `xml` as "tiny.osim" and expects a ParseError whose message has the
// file name, a line number, an XML element path, and every fragment.
inline void expectOsimError(const std::string& xml, const std::vector<std::string>& fragments) {
  try {
    sinew::models::readOsimString(xml, "tiny.osim");
    ADD_FAILURE() << "expected ParseError";
  } catch (const sinew::models::ParseError& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(std::regex_search(msg, std::regex(R"(^tiny\.osim:[0-9]+: /OpenSimDocument)")))
        << "message lacks 'tiny.osim:<line>: /OpenSimDocument...': " << msg;
    for (const auto& f : fragments) EXPECT_NE(msg.find(f), std::string::npos) << "'" << f << "' not in: " << msg;
  }
}

}  // namespace fixtures
