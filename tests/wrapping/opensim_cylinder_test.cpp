// OpenSim's one-sided WrapCylinder rule and its choice of side
// (wrapping/include/sinew/wrapping/opensim_cylinder.hpp), on hand-built cases.
#include <gtest/gtest.h>

#include "sinew/wrapping/opensim_cylinder.hpp"
#include "sinew/wrapping/path.hpp"
#include "sinew/wrapping/surface.hpp"

#include <cmath>
#include <memory>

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

// The forced side's helix (CylinderWrapSide::helix) checked independently: shot on
// the cylinder it must end where the straight line to B leaves tangentially, the
// straight line from A must arrive tangentially at its start, and NGV started from
// it must stay there (it is the exact solution of a one-cylinder segment). The
// cases include the wrap around the side the straight line does not pass (more
// than half a turn), where a start from the mid-arc hint alone is poor.
TEST(OpenSimCylinder, ForcedSideHelixIsTheNgvSolution) {
  const double r = 0.0014;  // 1.4 mm, as a calibrated TRIlongglen
  struct Case {
    Eigen::Vector3d A, B;
    int axis;
    double sign;
  };
  const Case cases[] = {
      {{0.002, -0.10, 0.01}, {0.001, 0.12, -0.03}, 0, 1.0},   // line passes +x: the short way
      {{0.002, -0.10, 0.01}, {0.001, 0.12, -0.03}, 0, -1.0},  // forced round -x: the long way
      {{-0.05, -0.06, 0.0}, {0.07, 0.02, 0.05}, 1, 1.0},
      {{-0.05, -0.06, 0.0}, {0.07, 0.02, 0.05}, 1, -1.0},
  };
  auto surface = std::make_shared<se::CylinderSurface>(r);
  // Each pair wraps the two sides.
  for (int k = 0; k < 4; k += 2)
    EXPECT_EQ(se::openSimCylinderWrapSide(cases[k].A, cases[k].B, r, cases[k].axis, cases[k].sign).sense,
              -se::openSimCylinderWrapSide(cases[k + 1].A, cases[k + 1].B, r, cases[k + 1].axis, cases[k + 1].sign).sense);
  for (const Case& c : cases) {
    const se::CylinderWrapSide side = se::openSimCylinderWrapSide(c.A, c.B, r, c.axis, c.sign);
    ASSERT_TRUE(side.decided);
    const se::GeodesicParams& g = side.helix;
    EXPECT_NEAR(std::hypot(g.p_S.x(), g.p_S.y()), r, 1e-15);
    EXPECT_NEAR(g.t_S.norm(), 1.0, 1e-14);
    EXPECT_EQ(se::windingSense(g.p_S, g.t_S), side.sense);
    se::GeodesicEnds ends;
    surface->shoot(g, ends);
    // Tangent at both ends: (P - A) along t_P, (B - Q) along t_Q.
    EXPECT_LT(((g.p_S - c.A).normalized() - g.t_S).norm(), 1e-9);
    EXPECT_LT(((c.B - ends.Q.x).normalized() - ends.Q.t).norm(), 1e-9);
    // NGV from the helix: converged at once, same length.
    se::PathProblem prob;
    prob.origin_G = c.A;
    prob.insertion_G = c.B;
    se::Obstacle o;
    o.surface = surface;
    o.forced = true;
    o.hint_G = side.mid;
    prob.obstacles.push_back(o);
    se::WarmStart warm;
    warm.valid = true;
    warm.geodesics = {g};
    warm.in_contact = {true};
    const se::PathSolution sol = se::solvePath(prob, warm);
    ASSERT_EQ(sol.status, se::SolveStatus::Converged) << sol.message;
    EXPECT_LE(sol.iterations, 2);
    const double L = (g.p_S - c.A).norm() + g.length + (c.B - ends.Q.x).norm();
    EXPECT_NEAR(sol.length, L, 1e-12);
    ASSERT_EQ(sol.obstacles.size(), 1u);
    EXPECT_TRUE(sol.obstacles[0].in_contact);
  }
}

}  // namespace
