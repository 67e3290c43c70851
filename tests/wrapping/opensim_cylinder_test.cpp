// OpenSim's one-sided WrapCylinder rule and its choice of side
// (wrapping/include/sinew/wrapping/opensim_cylinder.hpp), on hand-built cases.
#include <gtest/gtest.h>

#include "sinew/wrapping/opensim_cylinder.hpp"

namespace se = sinew::wrapping;

namespace {

constexpr double R = 1.0;

TEST(OpenSimCylinder, ConstrainedRuleFollowsOpenSimCases) {
  // Quadrant +x (axis 0, sign +1), cylinder axis z, radius 1.
  // Both end points on +x, line misses on the +x side: no wrap.
  EXPECT_FALSE(se::openSimConstrainedCylinderWraps({3, -5, 0}, {3, 5, 0}, R, 0, 1));
  // Both on +x, line through the cylinder: wrap.
  EXPECT_TRUE(se::openSimConstrainedCylinderWraps({0.5, -5, 0}, {0.5, 5, 0}, R, 0, 1));
  // Straddling x = 0, line passing the -x side (closest point x < 0): wrap (around +x).
  EXPECT_TRUE(se::openSimConstrainedCylinderWraps({1, -10, 0}, {-10, 1, 0}, R, 0, 1));
  // Straddling, closest point on the +x side, line misses: no wrap.
  EXPECT_FALSE(se::openSimConstrainedCylinderWraps({10, -1, 0}, {-1, 10, 0}, R, 0, 1));
  // Both end points on the unconstrained side: OpenSim wraps.
  EXPECT_TRUE(se::openSimConstrainedCylinderWraps({-5, -1, 0}, {-5, 1, 0}, R, 0, 1));
  // Mirror: quadrant -x sees the first case as "both unconstrained".
  EXPECT_TRUE(se::openSimConstrainedCylinderWraps({3, -5, 0}, {3, 5, 0}, R, 0, -1));
  // Intersection only counts inside the segment (closest point beyond B).
  EXPECT_FALSE(se::openSimConstrainedCylinderWraps({0.5, -9, 0}, {0.5, -5, 0}, R, 0, 1));
}

TEST(OpenSimCylinder, SideIsThroughTheConstrainedHalf) {
  // A = (0, -5), B = (0, 5), the line through the axis:
  // quadrant +x must wrap through +x (middle of the arc at angle 0), i.e. counter-
  // clockwise from A's side; quadrant -x through -x, clockwise.
  const se::CylinderWrapSide px = se::openSimCylinderWrapSide({0, -5, 0}, {0, 5, 2}, R, 0, 1);
  ASSERT_TRUE(px.decided);
  EXPECT_EQ(px.sense, 1.0);
  EXPECT_NEAR(px.mid.x(), R, 1e-12);
  EXPECT_NEAR(px.mid.y(), 0, 1e-12);
  EXPECT_NEAR(px.mid.z(), 1.0, 1e-12);  // symmetric path: half way up
  const se::CylinderWrapSide mx = se::openSimCylinderWrapSide({0, -5, 0}, {0, 5, 2}, R, 0, -1);
  ASSERT_TRUE(mx.decided);
  EXPECT_EQ(mx.sense, -1.0);
  EXPECT_NEAR(mx.mid.x(), -R, 1e-12);
  // The winding of a geodesic: at (1, 0) moving +y is counter-clockwise.
  EXPECT_EQ(se::windingSense({1, 0, 0}, {0, 1, 0}), 1.0);
  EXPECT_EQ(se::windingSense({1, 0, 0}, {0, -1, 0}), -1.0);
  // An end point within the radius of the axis: undecided.
  EXPECT_FALSE(se::openSimCylinderWrapSide({0.5, 0, 0}, {0, 5, 0}, R, 0, 1).decided);
}

TEST(OpenSimCylinder, FiniteLengthLeavesOutContactsWhollyOffTheCylinder) {
  EXPECT_TRUE(se::offFiniteCylinder({1, 0, 0.6}, {0, 1, 0.7}, 0.5));
  EXPECT_TRUE(se::offFiniteCylinder({1, 0, -0.6}, {0, 1, 0.7}, 0.5));  // both beyond, opposite ends
  EXPECT_FALSE(se::offFiniteCylinder({1, 0, 0.4}, {0, 1, 0.7}, 0.5));
}

}  // namespace
