// The convex-obstacle release rule of solvePath (path_solve.cpp, check_shortest
// block; not in Scholz2015): an unhinted contact on a convex obstacle whose
// neighbouring straight segment clears the obstacle wraps the wrong way round and
// is released. On a cylinder (K = 0) such a wrap has no conjugate point, so before
// this rule a warm start could keep it indefinitely (seen on arm26 BRA during calibration).
#include <sinew/wrapping/path.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>
#include <string>

namespace sinew::wrapping {
namespace {

// O and I on either side of a cylinder of radius 1 (axis z) at height y above its
// axis; the straight line clears the cylinder by y - 1 when y > 1.
PathProblem lineAbove(std::shared_ptr<const Surface> s, double y) {
  PathProblem pb;
  pb.origin_G = Eigen::Vector3d(-3, y, -0.5);
  pb.insertion_G = Eigen::Vector3d(3, y, 0.7);
  Obstacle o;
  o.surface = std::move(s);
  o.name = "bra_cylinder";
  pb.obstacles = {o};
  return pb;
}

double straight(const PathProblem& pb) { return (pb.insertion_G - pb.origin_G).norm(); }

using Maker = std::function<std::shared_ptr<const Surface>()>;

void wrongWayIsReleased(const Maker& make) {
  // 1. A genuine hinted wrap under the cylinder (the line passes at y = 0.2 > 0,
  //    so without the hint the path would go over +y).
  PathProblem pb = lineAbove(make(), 0.2);
  pb.obstacles[0].hint_G = Eigen::Vector3d(0, -2, 0);
  WarmStart warm;
  PathSolution s = solvePath(pb, warm, {});
  ASSERT_EQ(s.status, SolveStatus::Converged) << s.message;
  ASSERT_TRUE(s.obstacles[0].in_contact);
  ASSERT_LT(s.obstacles[0].P_G.y(), 0);
  // 2. Move O and I up to y = 4 (the line clears the cylinder by 3 R) with the hint
  //    kept: the hint is the user's wrap side, so the rule must not release it
  //    (the kn, forwards and Jacobi checks all pass on this wrap).
  for (int k = 1; k <= 38; ++k) {
    const double y = 0.2 + 0.1 * k;
    pb.origin_G.y() = pb.insertion_G.y() = y;
    s = solvePath(pb, warm, {});
    ASSERT_EQ(s.status, SolveStatus::Converged) << "y=" << y << ": " << s.message;
    ASSERT_TRUE(s.obstacles[0].in_contact) << "hinted wrap released at y=" << y << ": " << s.message;
    EXPECT_NE(s.obstacles[0].event, ContactEvent::Released) << "y=" << y;
    EXPECT_GT(s.length, straight(pb) + 0.2) << "y=" << y;  // it really goes round under
  }
  ASSERT_NEAR(pb.origin_G.y(), 4.0, 1e-12);
  // 3. The same warm start without the hint: the wrap is wrong, released to the line.
  pb.obstacles[0].hint_G.reset();
  s = solvePath(pb, warm, {});
  ASSERT_EQ(s.status, SolveStatus::Converged) << s.message;
  EXPECT_FALSE(s.obstacles[0].in_contact) << "length " << s.length << " vs line " << straight(pb);
  EXPECT_EQ(s.obstacles[0].event, ContactEvent::Released);
  EXPECT_NEAR(s.length, straight(pb), 1e-12 * straight(pb));
  EXPECT_EQ(s.points_G.size(), 2u);
  EXPECT_NE(s.message.find("bra_cylinder"), std::string::npos) << s.message;
  // 4. Solving again from that warm start keeps the straight line (no touch-down).
  s = solvePath(pb, warm, {});
  ASSERT_EQ(s.status, SolveStatus::Converged) << s.message;
  EXPECT_FALSE(s.obstacles[0].in_contact);
  EXPECT_EQ(s.obstacles[0].event, ContactEvent::None) << s.message;
}

TEST(NgvConvexRelease, CylinderWrongWayWarmStartIsReleasedToStraightLine) {
  wrongWayIsReleased([] { return std::make_shared<CylinderSurface>(1.0); });
}

TEST(NgvConvexRelease, ParametricCylinderWrongWayWarmStartIsReleasedToStraightLine) {
  wrongWayIsReleased([] { return std::make_shared<ParametricCylinderSurface>(1.0); });
}

TEST(NgvConvexRelease, SequentialSweepOffTheCylinderLiftsOffOnceTheLineClearsIt) {
  // The engine's situation (arm26 BRA): a warm-started sequence of configurations,
  // no hint, starting from a wrap on the far side (made with a hint, then dropped).
  // While the line penetrates the wrap is kept; once the line clears the cylinder
  // the path must be the straight line in every later configuration.
  PathProblem pb = lineAbove(std::make_shared<CylinderSurface>(1.0), 0.2);
  pb.obstacles[0].hint_G = Eigen::Vector3d(0, -2, 0);
  WarmStart warm;
  ASSERT_EQ(solvePath(pb, warm, {}).status, SolveStatus::Converged);
  pb.obstacles[0].hint_G.reset();
  // Default options, as the engine uses: the check_shortest block (this rule, kn,
  // Jacobi) runs after converged rounds only, so a warm-iteration cap that stops
  // Newton above the tolerance postpones it.
  const SolverOptions opt;
  int released = 0, clear_steps = 0;
  for (int k = 0; k <= 76; ++k) {
    const double y = 0.2 + 0.05 * k;
    pb.origin_G.y() = pb.insertion_G.y() = y;
    const PathSolution s = solvePath(pb, warm, opt);
    ASSERT_NE(s.status, SolveStatus::Failed) << "y=" << y << ": " << s.message;
    ASSERT_TRUE(std::isfinite(s.length));
    released += s.obstacles[0].event == ContactEvent::Released;
    if (y > 1.0 + 1e-6) {
      ++clear_steps;
      EXPECT_FALSE(s.obstacles[0].in_contact) << "y=" << y << " L=" << s.length << " " << toString(s.status) << " err " << s.path_error << " it " << s.iterations << " " << s.message;
      EXPECT_NEAR(s.length, straight(pb), 1e-12 * straight(pb)) << "y=" << y;
    } else {
      EXPECT_TRUE(s.obstacles[0].in_contact) << "y=" << y << ": " << s.message;
      EXPECT_GT(s.length, straight(pb)) << "y=" << y;
    }
  }
  EXPECT_GT(clear_steps, 50);
  EXPECT_EQ(released, 1);
}

void genuineWrapIsKept(const std::shared_ptr<const Surface>& surf, const std::string& what) {
  // The line penetrates (passes 0.2 from the centre): a genuine wrap, cold, then
  // warm-started through small motions; the rule must never fire.
  PathProblem pb = lineAbove(surf, 0.2);
  WarmStart warm;
  for (int k = 0; k <= 10; ++k) {
    pb.origin_G.y() = pb.insertion_G.y() = 0.2 + 0.02 * k;
    pb.insertion_G.z() = 0.7 - 0.05 * k;
    const PathSolution s = solvePath(pb, warm, {});
    ASSERT_EQ(s.status, SolveStatus::Converged) << what << " step " << k << ": " << s.message;
    EXPECT_TRUE(s.obstacles[0].in_contact) << what << " step " << k << ": " << s.message;
    EXPECT_NE(s.obstacles[0].event, ContactEvent::Released) << what << " step " << k << ": " << s.message;
    EXPECT_GT(s.obstacles[0].geodesic_length, 0.1) << what << " step " << k;
    EXPECT_GT(s.length, straight(pb) + 1e-3) << what << " step " << k;
    EXPECT_GT(s.obstacles[0].P_G.y(), 0) << what << " wraps the side the line passes";
  }
}

TEST(NgvConvexRelease, GenuineWrapsOnCylinderSphereEllipsoidAreKept) {
  ASSERT_TRUE(CylinderSurface(1.0).isConvex());
  ASSERT_TRUE(SphereSurface(1.0).isConvex());
  ASSERT_TRUE(EllipsoidSurface(Eigen::Vector3d(1.0, 0.7, 0.9)).isConvex());
  genuineWrapIsKept(std::make_shared<CylinderSurface>(1.0), "cylinder");
  genuineWrapIsKept(std::make_shared<SphereSurface>(1.0), "sphere");
  genuineWrapIsKept(std::make_shared<EllipsoidSurface>(Eigen::Vector3d(1.0, 0.7, 0.9)), "ellipsoid");
}

PathProblem twoPegs(double y_ends) {
  PathProblem pb;
  pb.origin_G = Eigen::Vector3d(-10, y_ends, -0.3);
  pb.insertion_G = Eigen::Vector3d(10, y_ends, 0.4);
  for (double x : {-1.0, 1.0}) {
    Obstacle o;
    o.surface = std::make_shared<CylinderSurface>(0.5);
    o.X_GS.translation() = Eigen::Vector3d(x, 0, 0);
    o.name = x < 0 ? "peg1" : "peg2";
    pb.obstacles.push_back(o);
  }
  return pb;
}

TEST(NgvConvexRelease, TwoCylindersPushingTheSameWayKeepBothContacts) {
  // The line y = 0.1 penetrates both pegs (tops at 0.5): a genuine path over both.
  PathProblem pb = twoPegs(0.1);
  WarmStart warm;
  PathSolution s = solvePath(pb, warm, {});
  ASSERT_EQ(s.status, SolveStatus::Converged) << s.message;
  ASSERT_TRUE(s.obstacles[0].in_contact && s.obstacles[1].in_contact) << s.message;
  const double L = s.length;
  EXPECT_GT(L, (pb.insertion_G - pb.origin_G).norm() + 1e-3);
  for (int k = 0; k < 3; ++k) {
    s = solvePath(pb, warm, {});
    ASSERT_EQ(s.status, SolveStatus::Converged) << s.message;
    EXPECT_TRUE(s.obstacles[0].in_contact && s.obstacles[1].in_contact) << s.message;
    EXPECT_TRUE(s.message.empty()) << s.message;
    EXPECT_NEAR(s.length, L, 1e-9);
  }
}

TEST(NgvConvexRelease, PathDrapedOverTwoCylindersWithTheLineBelowIsReleased) {
  // A path draped over two pegs whose ends then move far below them (the line at
  // y = -20 misses both): a wrong winding; the warm start must end on the line.
  // (The segments between the neighbours, peg1's Q -> I and O -> peg2's P, clear
  // the other peg but cut into their own neighbour; OpenSim would not wrap.)
  PathProblem pb = twoPegs(0.1);
  pb.obstacles[0].hint_G = Eigen::Vector3d(-1, 2, 0);  // hinted while the ends move down
  pb.obstacles[1].hint_G = Eigen::Vector3d(1, 2, 0);
  WarmStart warm;
  PathSolution s = solvePath(pb, warm, {});
  ASSERT_EQ(s.status, SolveStatus::Converged) << s.message;
  for (int k = 1; k <= 40; ++k) {
    pb.origin_G.y() = pb.insertion_G.y() = 0.1 - 0.5025 * k;
    s = solvePath(pb, warm, {});
    ASSERT_EQ(s.status, SolveStatus::Converged) << k << ": " << s.message;
    ASSERT_TRUE(s.obstacles[0].in_contact && s.obstacles[1].in_contact) << k << ": " << s.message;
  }
  ASSERT_NEAR(pb.origin_G.y(), -20, 1e-9);
  for (auto& o : pb.obstacles) o.hint_G.reset();
  s = solvePath(pb, warm, {});
  ASSERT_EQ(s.status, SolveStatus::Converged) << s.message;
  EXPECT_FALSE(s.obstacles[0].in_contact || s.obstacles[1].in_contact) << s.message;
  EXPECT_NEAR(s.length, (pb.insertion_G - pb.origin_G).norm(), 1e-12 * s.length) << s.message;
  EXPECT_NE(s.message.find("peg1"), std::string::npos) << s.message;
  EXPECT_NE(s.message.find("peg2"), std::string::npos) << s.message;
}

TEST(NgvConvexRelease, MultiTurnHelixSetUpByTheWarmStartIsKept) {
  // Scholz2015 Sec. 6.2 (Fig. 8): a path wound twice round a cylinder, started from
  // its own helix, O and I on the tangent extensions. The line O-I clears the
  // cylinder once the ends move sideways, but a full turn or more is a deliberate
  // winding, not a wrong-way wrap: it is kept. With 0.9 turns the same
  // construction is a wrong-way wrap and is released.
  for (double turns : {2.0, 0.9}) {
    const double R = 0.05, alpha = 0.25;
    const double L0 = turns * 2 * M_PI * R / std::cos(alpha);
    const Eigen::Vector3d P(R, 0, 0), tP(0, std::cos(alpha), std::sin(alpha));
    GeodesicEnds e;
    CylinderSurface(R).shoot(GeodesicParams{P, tP, L0}, e);
    PathProblem pb;
    Obstacle o;
    o.surface = std::make_shared<CylinderSurface>(R);
    pb.obstacles = {o};
    // Ends 0.3 along the tangents, then pushed 2 R outwards (away from the axis).
    pb.origin_G = P - 0.3 * tP + Eigen::Vector3d(2 * R, 0, 0);
    pb.insertion_G = e.Q.x + 0.3 * e.Q.t + 2 * R * Eigen::Vector3d(e.Q.x.x(), e.Q.x.y(), 0).normalized();
    WarmStart warm;
    warm.valid = true;
    warm.geodesics = {GeodesicParams{P, tP, L0}};
    warm.in_contact = {true};
    double lambda = 0;
    ASSERT_GT(CylinderSurface(R).minDistanceOnSegment(pb.origin_G, pb.insertion_G, lambda), 0.1 * R)
        << "test geometry: the line clears the cylinder";
    const PathSolution s = solvePath(pb, warm, {});
    ASSERT_EQ(s.status, SolveStatus::Converged) << turns << ": " << s.message;
    if (turns > 1) {
      EXPECT_TRUE(s.obstacles[0].in_contact) << s.message;
      EXPECT_GT(s.length, straight(pb)) << s.message;
      const GeodesicParams& g = warm.geodesics[0];  // still two turns of azimuth
      const double azimuth = g.length * g.t_S.dot(Eigen::Vector3d(-g.p_S[1], g.p_S[0], 0).normalized()) / R;
      EXPECT_NEAR(azimuth / (2 * M_PI), 2.0, 0.5) << s.message;
    } else {
      EXPECT_FALSE(s.obstacles[0].in_contact) << s.message;
      EXPECT_NEAR(s.length, straight(pb), 1e-12 * straight(pb));
    }
  }
}

TEST(NgvConvexRelease, WarmStartThatDoesNotConvergeRestartsFromTheLine) {
  // Random far-off warm starts on a cylinder the line clears (as after a large
  // configuration jump in the engine, arm26 BRA): with the full iteration budget
  // Newton may run off along the axis; the solve must then restart from the
  // straight line, not return MaxIterations (which then poisons every later warm
  // start). Every result converges, and is the straight line unless it winds a
  // full turn or more (kept on purpose, see MultiTurnHelixSetUpByTheWarmStartIsKept).
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> nd(0, 1);
  int straight_results = 0, restarts = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double y = 1.2 + 1.5 * u(rng);
    PathProblem pb;
    pb.origin_G = Eigen::Vector3d(-3, y, 0);
    pb.insertion_G = Eigen::Vector3d(3, y, u(rng) - 0.5);
    Obstacle o;
    o.surface = std::make_shared<CylinderSurface>(1.0);
    pb.obstacles = {o};
    const double ph = 2 * M_PI * u(rng);
    const Eigen::Vector3d N(std::cos(ph), std::sin(ph), 0), d(nd(rng), nd(rng), nd(rng));
    WarmStart warm;
    warm.valid = true;
    warm.geodesics = {GeodesicParams{Eigen::Vector3d(N.x(), N.y(), nd(rng)), (d - d.dot(N) * N).normalized(), 6 * u(rng)}};
    warm.in_contact = {true};
    const PathSolution s = solvePath(pb, warm, {});
    ASSERT_EQ(s.status, SolveStatus::Converged) << "trial " << trial << ": " << s.message;
    restarts += s.message.find("restarted from the straight line") != std::string::npos;
    if (std::abs(s.length - straight(pb)) <= 1e-12 * straight(pb)) {
      ++straight_results;
      continue;
    }
    ASSERT_TRUE(s.obstacles[0].in_contact) << "trial " << trial;
    const GeodesicParams& g = warm.geodesics[0];
    const double azimuth = g.length * std::abs(g.t_S.dot(Eigen::Vector3d(-g.p_S[1], g.p_S[0], 0).normalized()));
    EXPECT_GE(azimuth, 2 * M_PI * 0.99) << "trial " << trial << ": a wrap of less than a turn is kept";
  }
  std::printf("bad warm starts: %d/300 straight, %d restarted from the line\n", straight_results, restarts);
  EXPECT_GT(straight_results, 270);
  EXPECT_GT(restarts, 10);  // the case this test is about does occur
}

TEST(NgvConvexRelease, ConvexityFlags) {
  EXPECT_TRUE(ParametricCylinderSurface(1.0).isConvex());
  EXPECT_TRUE(makeImplicitEllipsoid(Eigen::Vector3d(1, 2, 3)).isConvex());
  EXPECT_TRUE(SuperellipsoidSurface(Eigen::Vector3d(1, 2, 3), 4.0).isConvex());
  EXPECT_FALSE(TorusSurface(2.0, 0.5).isConvex());
  EXPECT_FALSE(EllipticTorusSurface(2.0, Eigen::Vector2d(0.5, 0.3)).isConvex());
  Eigen::VectorXd c = Eigen::VectorXd::Zero(PolynomialPatchSurface::coefficientCount(2));
  c[3] = 0.1;
  EXPECT_FALSE(PolynomialPatchSurface(PatchDomain{}, 2, c).isConvex());
}

}  // namespace
}  // namespace sinew::wrapping
