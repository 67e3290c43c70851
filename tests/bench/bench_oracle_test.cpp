// The weaving benchmark's oracle: planar tangent-arc-tangent belt lengths and the
// unrolled length of parallel cylinders, against closed forms and tangency.
#include <sinew/bench/bench_wrapping_belt.hpp>
#include <sinew/bench/bench_wrapping_scenes.hpp>

#include <gtest/gtest.h>

#include <sinew/error.hpp>

#include <cmath>
#include <stdexcept>

namespace sb = sinew::bench;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Every straight piece must be tangent to the circles it touches: (T - c) is
// perpendicular to the piece and |T - c| = r.
void expectTangent(const Eigen::Vector2d& from, const Eigen::Vector2d& T, const sb::BeltCircle& c) {
  EXPECT_NEAR((T - c.centre).norm(), c.radius, 1e-12);
  EXPECT_NEAR((T - from).normalized().dot((T - c.centre).normalized()), 0.0, 1e-12);
}

}  // namespace

TEST(PlanarBelt, SingleCircleClosedForm) {
  // Point - circle - point, symmetric: L = 2 sqrt(d^2 - r^2) + r (pi - 2 acos(r/d)).
  const double d = 3, r = 1;
  const sb::BeltSolution s = sb::solvePlanarBelt({-d, 0}, {{{0, 0}, r, -1}}, {d, 0});
  EXPECT_NEAR(s.length, 2 * std::sqrt(d * d - r * r) + r * (kPi - 2 * std::acos(r / d)), 1e-13);
  EXPECT_GT(s.P[0].y(), 0);  // turn = -1 from -x to +x: over +y
  expectTangent({-d, 0}, s.P[0], {{0, 0}, r, -1});
  expectTangent({d, 0}, s.Q[0], {{0, 0}, r, -1});
  // The other side has the same length by symmetry, touching at -y.
  const sb::BeltSolution t = sb::solvePlanarBelt({-d, 0}, {{{0, 0}, r, 1}}, {d, 0});
  EXPECT_NEAR(t.length, s.length, 1e-13);
  EXPECT_LT(t.P[0].y(), 0);
}

TEST(PlanarBelt, TwoCirclesCrossedAndOpenBelt) {
  // Same side (open belt) between equal circles: straight piece = centre distance.
  const sb::BeltSolution open = sb::solvePlanarBelt({-5, 1}, {{{0, 0}, 1, -1}, {{4, 0}, 1, -1}}, {9, 1});
  EXPECT_NEAR((open.P[1] - open.Q[0]).norm(), 4.0, 1e-13);
  // Opposite sides (crossed belt): straight piece = sqrt(D^2 - (2r)^2).
  const sb::BeltSolution crossed = sb::solvePlanarBelt({-3, 0}, {{{0, 0}, 1, -1}, {{3, 0}, 1, 1}}, {6, 0});
  EXPECT_NEAR((crossed.P[1] - crossed.Q[0]).norm(), std::sqrt(9.0 - 4.0), 1e-13);
  expectTangent(crossed.Q[0], crossed.P[1], {{3, 0}, 1, 1});
  // Arc-length bookkeeping adds up.
  EXPECT_NEAR(crossed.s_Q[1] + (Eigen::Vector2d(6, 0) - crossed.Q[1]).norm(), crossed.length, 1e-12);
}

TEST(PlanarBelt, RejectsImpossibleTangent) {
  EXPECT_THROW(sb::solvePlanarBelt({-3, 0}, {{{0, 0}, 1, -1}, {{1.5, 0}, 1, 1}}, {6, 0}), sinew::Error);
  EXPECT_THROW(sb::solvePlanarBelt({-3, 0}, {{{0, 0}, -1, -1}}, {6, 0}), sinew::Error);
}

TEST(UnrolledCylinders, WeavingSceneLengthAndContacts) {
  sb::SceneState s;
  sb::weavingScene(3, 0.37, s);
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> c;
  const double L = sb::exactParallelCylinderLength(s, &c);
  ASSERT_EQ(c.size(), 3u);
  // Contact points lie on the unit cylinders, on the hinted sides.
  double planar = 0;
  Eigen::Vector3d prev = s.origin_G;
  for (std::size_t i = 0; i < 3; ++i) {
    const Eigen::Vector3d P = s.obstacles[i].X_GS * c[i].first, Q = s.obstacles[i].X_GS * c[i].second;
    EXPECT_NEAR(c[i].first.head<2>().norm(), 1.0, 1e-12);
    EXPECT_NEAR(c[i].second.head<2>().norm(), 1.0, 1e-12);
    EXPECT_EQ(c[i].first.y() > 0, i % 2 == 0);
    planar += (P - prev).head<2>().norm();
    // Arc on the unit circle: angle between the radii.
    planar += std::acos(std::clamp(c[i].first.head<2>().dot(c[i].second.head<2>()), -1.0, 1.0));
    prev = Q;
  }
  planar += (s.insertion_G - prev).head<2>().norm();
  const double dz = s.insertion_G.z() - s.origin_G.z();
  EXPECT_NEAR(L, std::sqrt(planar * planar + dz * dz), 1e-12);
  EXPECT_GT(L, (s.insertion_G - s.origin_G).norm());  // the path bends around the cylinders
}

TEST(UnrolledCylinders, RejectsTiltedCylinder) {
  sb::SceneState s;
  sb::speedScene(2, 1.3, s);  // tilted by then
  EXPECT_THROW(sb::exactParallelCylinderLength(s), sinew::Error);
  sb::speedScene(2, 0.0, s);  // nominal placement: parallel
  EXPECT_NO_THROW(sb::exactParallelCylinderLength(s));
}
