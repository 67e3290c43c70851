// The cold-start side rule as the result reports it (PathSolution::cold_start_rule,
// ObstacleSolution::cold_start_rule; docs/wrapping_surfaces.md, "Cold starts with
// no preferred side"; the rule is noPreferredSide in wrapping/src/ngv/path_solve_steps.cpp).
//
// Scenes: a straight line through a cylinder's axis (the scene of the `sinew wrap`
// example without its hint), a sphere's and an ellipsoid's centre, a torus's core
// circle, each offset by f R along a mirror direction of the scene, f in
// [-1e-3, 1e-3] (exactly 0 included) and, nearer 0, f = +-1e-9 ... +-1e-5.
// Tolerances:
// - kSymTol = 1e-9 m: L(-f) = L(f) exactly by the mirror symmetry; each solve is
//   converged to ||eps|| <= 1e-10, i.e. a length error O(1e-10 |I - O|) ~ 2e-11 m
//   on these 0.2 m paths (50x margin).
// - continuity: on one side the shortest length is 1-Lipschitz in each end point,
//   both move by |df| R, so |L(f1) - L(f2)| <= 2 |f1 - f2| R (+ kSymTol).
// - kPointTol = 1e-6 m for contact points: the contact point moves by O(|df| R)
//   per offset step (2e-7 m from f = 1e-5 to 0 here, times a geometric factor).
#include <sinew/wrapping/path.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sinew::wrapping {
namespace {

constexpr double kSymTol = 1e-9;    // [m], see the header
constexpr double kPointTol = 1e-6;  // [m], see the header

struct Scene {
  std::string name;
  std::shared_ptr<const Surface> surface;
  double R;                  // the radius the offset is scaled by
  Eigen::Vector3d O, I, w;   // end points at offset 0 and the (mirror) offset direction
};

std::vector<Scene> scenes() {
  return {
      {"cylinder", std::make_shared<CylinderSurface>(0.02), 0.02, {-0.1, 0, 0}, {0.1, 0, 0.02}, {0, 1, 0}},
      {"sphere", std::make_shared<SphereSurface>(0.02), 0.02, {-0.1, 0, -0.01}, {0.1, 0, 0.01}, {0, 1, 0}},
      {"ellipsoid", std::make_shared<EllipsoidSurface>(Eigen::Vector3d(0.03, 0.02, 0.025)), 0.02,
       {-0.1, 0, -0.01}, {0.1, 0, 0.01}, {0, 1, 0}},
      {"torus", std::make_shared<TorusSurface>(0.05, 0.02), 0.02, {0, 0, 0}, {0.15, 0, 0}, {0, 0, 1}},
  };
}

// The scene offset by f R along w (or along `dir`), with the whole scene (ends and
// obstacle) moved by the rigid motion X (identity by default).
PathProblem problem(const Scene& sc, double f, const Eigen::Isometry3d& X = Eigen::Isometry3d::Identity(),
                    const Eigen::Vector3d* dir = nullptr) {
  const Eigen::Vector3d w = dir ? *dir : sc.w;
  PathProblem pb;
  pb.origin_G = X * (sc.O + f * sc.R * w);
  pb.insertion_G = X * (sc.I + f * sc.R * w);
  Obstacle o;
  o.surface = sc.surface;
  o.X_GS = X;
  o.name = sc.name;
  pb.obstacles = {o};
  return pb;
}

std::string describe(const PathSolution& s) {
  char buf[200];
  std::snprintf(buf, sizeof buf, "status %s, %d iterations, length %.15g, eps %.3g, rule %s: ", toString(s.status),
                s.iterations, s.length, s.path_error, toString(s.cold_start_rule));
  return buf + s.message;
}

PathSolution coldSolve(const PathProblem& pb) {
  WarmStart warm;
  return solvePath(pb, warm);
}

// The side of the contact: the sign of its P point along the offset direction.
double side(const Scene& sc, const PathSolution& s) { return s.obstacles[0].P_G.dot(sc.w); }

TEST(WrapColdStartRule, Names) {
  EXPECT_STREQ(toString(ColdStartRule::None), "none");
  EXPECT_STREQ(toString(ColdStartRule::StraightLine), "straight_line");
  EXPECT_STREQ(toString(ColdStartRule::Hint), "hint");
  EXPECT_STREQ(toString(ColdStartRule::Forced), "forced");
  EXPECT_STREQ(toString(ColdStartRule::NearestPerpendicular), "nearest_perpendicular");
}

// The sweep f = k 1e-4, k = -10..10: converged, finite, symmetric, continuous;
// the rule is reported exactly where the line has no preferred side (f = 0).
TEST(WrapColdStartRule, OffsetSweepReportsTheRule) {
  for (const Scene& sc : scenes()) {
    std::vector<double> L;
    for (int k = -10; k <= 10; ++k) {
      const double f = 1e-4 * k;  // exactly 0 at k = 0
      const PathProblem pb = problem(sc, f);
      const PathSolution s = coldSolve(pb);
      SCOPED_TRACE(sc.name + " f = " + std::to_string(f));
      EXPECT_EQ(s.status, SolveStatus::Converged) << describe(s);
      ASSERT_TRUE(std::isfinite(s.length) && std::isfinite(s.length_dot) && std::isfinite(s.path_error))
          << describe(s);
      ASSERT_TRUE(s.obstacles[0].in_contact) << describe(s);
      EXPECT_GT(s.length, (pb.insertion_G - pb.origin_G).norm());
      const ColdStartRule want = k == 0 ? ColdStartRule::NearestPerpendicular : ColdStartRule::StraightLine;
      EXPECT_EQ(s.cold_start_rule, want) << describe(s);
      EXPECT_EQ(s.obstacles[0].cold_start_rule, want) << describe(s);
      // Off 0 the path wraps the side the line passes.
      if (k != 0) {
        EXPECT_GT(side(sc, s) * f, 0) << describe(s);
      }
      L.push_back(s.length);
    }
    for (std::size_t k = 1; k <= 10; ++k)
      EXPECT_NEAR(L[10 + k], L[10 - k], kSymTol) << sc.name << ": L(-f) != L(f) at f = " << 1e-4 * double(k);
    for (std::size_t k = 0; k + 1 < L.size(); ++k)
      EXPECT_LE(std::abs(L[k] - L[k + 1]), 2 * 1e-4 * sc.R + kSymTol) << sc.name << ": jump at step " << k;
  }
}

// Nearer 0 (f = +-1e-9 ... +-1e-5, below the probe of the rule for the smallest):
// the path at f = 0 is the limit of the paths on the side the rule chose, and the
// paths at +-f are mirror images. The sphere has every side about the line (it
// passes through the centre, so O, the centre and I are collinear): its offset
// direction is the side the rule chose, the perpendicular from the line to P, and
// the half-turn about the line maps +f onto -f.
TEST(WrapColdStartRule, ZeroOffsetIsTheLimitOfTheChosenSide) {
  for (const Scene& sc : scenes()) {
    const PathSolution s0 = coldSolve(problem(sc, 0.0));
    ASSERT_EQ(s0.status, SolveStatus::Converged) << sc.name << ": " << describe(s0);
    Eigen::Vector3d w = sc.w;
    if (sc.name == "sphere") {
      const Eigen::Vector3d u = (sc.I - sc.O).normalized(), P = s0.obstacles[0].P_G;
      w = (P - P.dot(u) * u).normalized();
    }
    const double chosen = s0.obstacles[0].P_G.dot(w) > 0 ? 1.0 : -1.0;
    EXPECT_GT(std::abs(s0.obstacles[0].P_G.dot(w)), 0.1 * sc.R) << sc.name << ": contact on no side: " << describe(s0);
    const Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    auto sideOf = [&](const PathSolution& s) { return s.obstacles[0].P_G.dot(w); };
    for (double f : {1e-5, 1e-6, 1e-7, 1e-9}) {
      const PathSolution sp = coldSolve(problem(sc, chosen * f, X, &w));
      const PathSolution sm = coldSolve(problem(sc, -chosen * f, X, &w));
      SCOPED_TRACE(sc.name + " |f| = " + std::to_string(f));
      ASSERT_EQ(sp.status, SolveStatus::Converged) << describe(sp);
      ASSERT_EQ(sm.status, SolveStatus::Converged) << describe(sm);
      EXPECT_GT(sideOf(sp) * chosen, 0) << describe(sp);
      EXPECT_LT(sideOf(sm) * chosen, 0) << describe(sm);
      EXPECT_NEAR(sp.length, sm.length, kSymTol);
      EXPECT_NEAR(sp.length, s0.length, 2 * f * sc.R + kSymTol);
      EXPECT_LT((sp.obstacles[0].P_G - s0.obstacles[0].P_G).norm(), kPointTol) << describe(sp);
      EXPECT_LT((sp.obstacles[0].Q_G - s0.obstacles[0].Q_G).norm(), kPointTol) << describe(sp);
    }
  }
}

// The rule reads the obstacle's own frame: the same scene moved rigidly gives the
// same path (moved), the same rule; and a repeated solve gives the same bits.
TEST(WrapColdStartRule, DeterministicAndFrameInvariant) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0.3, -0.2, 0.5);
  for (const Scene& sc : scenes()) {
    const PathSolution a = coldSolve(problem(sc, 0.0));
    const PathSolution b = coldSolve(problem(sc, 0.0));
    const PathSolution m = coldSolve(problem(sc, 0.0, X));
    SCOPED_TRACE(sc.name);
    ASSERT_EQ(m.status, SolveStatus::Converged) << describe(m);
    EXPECT_EQ(a.length, b.length);
    EXPECT_EQ(a.obstacles[0].P_G, b.obstacles[0].P_G);
    EXPECT_EQ(m.cold_start_rule, ColdStartRule::NearestPerpendicular) << describe(m);
    EXPECT_NEAR(m.length, a.length, kSymTol);
    // Over the sphere every great circle through O and I is a solution (a family:
    // Newton may end anywhere on it); the other shapes have isolated solutions.
    if (sc.name != "sphere") {
      EXPECT_LT((m.obstacles[0].P_G - X * a.obstacles[0].P_G).norm(), kPointTol) << describe(m);
    }
  }
}

// A hint decides before the rule; a warm solve reports no cold start.
TEST(WrapColdStartRule, HintAndWarmStart) {
  for (const Scene& sc : scenes()) {
    for (double hs : {1.0, -1.0}) {
      PathProblem pb = problem(sc, 0.0);
      pb.obstacles[0].hint_G = 0.5 * (sc.O + sc.I) + hs * 2 * sc.R * sc.w;
      WarmStart warm;
      const PathSolution s = solvePath(pb, warm);
      SCOPED_TRACE(sc.name + (hs > 0 ? " hint +" : " hint -"));
      ASSERT_EQ(s.status, SolveStatus::Converged) << describe(s);
      EXPECT_EQ(s.cold_start_rule, ColdStartRule::Hint) << describe(s);
      EXPECT_GT(side(sc, s) * hs, 0) << describe(s);
      const PathSolution w = solvePath(pb, warm);
      EXPECT_EQ(w.status, SolveStatus::Converged) << describe(w);
      EXPECT_EQ(w.cold_start_rule, ColdStartRule::None) << describe(w);
      EXPECT_NEAR(w.length, s.length, kSymTol);
    }
  }
}

// A straight line that misses (or only touches) the obstacle: no contact, no rule.
TEST(WrapColdStartRule, NoContactNoRule) {
  const Scene sc = scenes()[0];
  PathProblem pb = problem(sc, 0.0);
  pb.origin_G.y() = pb.insertion_G.y() = 1.5 * sc.R;
  const PathSolution s = coldSolve(pb);
  ASSERT_EQ(s.status, SolveStatus::Converged) << describe(s);
  EXPECT_FALSE(s.obstacles[0].in_contact);
  EXPECT_EQ(s.cold_start_rule, ColdStartRule::None) << describe(s);
}

// End points on a surface (path_solve_steps.cpp, "End points on a surface"): the
// contact starts (ends) at the end point, P = O (Q = I). Checks: converged, the
// pinned point, the rate of Eq. (81) against central differences of the length
// (both ends moving; the one on the surface along it, h = 1e-6 s, error O(h^2)
// ~ 1e-10 plus the solver's 1e-10: kRateTol = 1e-6 m/s on rates ~ 0.3 m/s), and
// continuity as the end lifts off the surface by 1e-9, 1e-7, 1e-5 m: the path
// leaves the end tangentially, so the length grows only as O(lift^1.5 / sqrt(r)),
// r the surface's radius of curvature (>= b^2/a = 0.013 m on this ellipsoid);
// liftTol = 20 lift^1.5 + 1e-10 m bounds that (6.3e-7 m at 1e-5 m; measured:
// 2.1e-7 m on the sphere, 2.4e-7 m on the ellipsoid).
struct EndCase {
  std::string name;
  std::shared_ptr<const Surface> s;
  Eigen::Vector3d on, other;
};

std::vector<EndCase> endCases() {
  const double a = 0.3;  // polar angle of the on-surface end point
  return {
      {"cylinder", std::make_shared<CylinderSurface>(0.02), {0.02 * std::cos(a), -0.02 * std::sin(a), 0}, {-0.1, 0.01, 0.02}},
      {"sphere", std::make_shared<SphereSurface>(0.02), {0.02 * std::cos(a), -0.02 * std::sin(a), 0}, {-0.1, 0.01, 0.01}},
      {"ellipsoid", std::make_shared<EllipsoidSurface>(Eigen::Vector3d(0.03, 0.02, 0.025)),
       {0.03 * std::cos(a), -0.02 * std::sin(a), 0}, {-0.1, 0.01, 0.01}},
      {"torus", std::make_shared<TorusSurface>(0.05, 0.02), {0.05 + 0.02 * std::sin(a), 0, 0.02 * std::cos(a)}, {0.05, 0.1, 0.005}},
  };
}

PathProblem endProblem(const EndCase& c, bool insertion_on, double lift) {
  const Eigen::Vector3d n = c.s->normal(c.s->projectToSurface(c.on));
  const Eigen::Vector3d on = c.s->projectToSurface(c.on) + lift * n;
  Eigen::Vector3d v_on(0.1, 0.2, -0.3);
  v_on -= v_on.dot(n) * n;  // along the surface
  const Eigen::Vector3d v_other(0.05, -0.1, 0.2);
  PathProblem pb;
  pb.origin_G = insertion_on ? c.other : on;
  pb.insertion_G = insertion_on ? on : c.other;
  pb.v_origin_G = insertion_on ? v_other : v_on;
  pb.v_insertion_G = insertion_on ? v_on : v_other;
  Obstacle o;
  o.surface = c.s;
  o.name = c.name;
  pb.obstacles = {o};
  return pb;
}

constexpr double kRateTol = 1e-6;  // [m/s], see above
double liftTol(double lift) { return 20 * std::pow(lift, 1.5) + 1e-10; }  // [m], see above

TEST(WrapEndPointOnSurface, ContactStartsAtTheEndPoint) {
  for (const EndCase& c : endCases()) {
    for (bool ins : {false, true}) {
      SCOPED_TRACE(c.name + (ins ? " (insertion on the surface)" : " (origin on the surface)"));
      const PathProblem pb = endProblem(c, ins, 0.0);
      PathSolution s;
      ASSERT_NO_THROW(s = coldSolve(pb));
      ASSERT_EQ(s.status, SolveStatus::Converged) << describe(s);
      ASSERT_TRUE(std::isfinite(s.length) && std::isfinite(s.length_dot)) << describe(s);
      ASSERT_TRUE(s.obstacles[0].in_contact) << describe(s);
      EXPECT_GT(s.length, (pb.insertion_G - pb.origin_G).norm());
      const Eigen::Vector3d& pinned = ins ? s.obstacles[0].Q_G : s.obstacles[0].P_G;
      EXPECT_LT((pinned - (ins ? pb.insertion_G : pb.origin_G)).norm(), 1e-10) << describe(s);
      // Eq. (81) against central differences.
      const double h = 1e-6;
      PathProblem p = pb, m = pb;
      p.origin_G += h * pb.v_origin_G;
      p.insertion_G += h * pb.v_insertion_G;
      m.origin_G -= h * pb.v_origin_G;
      m.insertion_G -= h * pb.v_insertion_G;
      const PathSolution sp = coldSolve(p), sm = coldSolve(m);
      ASSERT_EQ(sp.status, SolveStatus::Converged) << describe(sp);
      ASSERT_EQ(sm.status, SolveStatus::Converged) << describe(sm);
      EXPECT_GT(std::abs(sp.length - sm.length), 1e-8) << "the motion did not change the length";
      EXPECT_NEAR(s.length_dot, (sp.length - sm.length) / (2 * h), kRateTol) << describe(s);
      // Continuity as the end lifts off (near, not on, the surface: settleNearEnds).
      // At 1e-9 m the tangent segment to the end is ~5e-6 m long, so a position
      // error of 1e-15 m in a numeric geodesic is a direction error of 2e-10:
      // Newton may stop just above the 1e-10 tolerance (ellipsoid: 1.2e-10, status
      // Failed with the best path); the length is still the limit.
      for (double lift : {1e-9, 1e-7, 1e-5}) {
        const PathSolution l = coldSolve(endProblem(c, ins, lift));
        if (lift > 1e-9) {
          EXPECT_EQ(l.status, SolveStatus::Converged) << describe(l);
        } else {
          EXPECT_LT(l.path_error, 1e-9) << describe(l);
        }
        EXPECT_GE(l.length, s.length - 1e-10) << "lift " << lift << ": " << describe(l);
        EXPECT_NEAR(l.length, s.length, liftTol(lift)) << "lift " << lift << ": " << describe(l);
        EXPECT_EQ(l.message.find("reverses"), std::string::npos) << "lift " << lift << ": " << describe(l);
      }
    }
  }
}

// Leaving a surface outwards: the straight line does not enter it, no contact.
TEST(WrapEndPointOnSurface, OutwardsNoContact) {
  for (const EndCase& c : endCases()) {
    const Eigen::Vector3d on = c.s->projectToSurface(c.on);
    const Eigen::Vector3d n = c.s->normal(on);
    PathProblem pb;
    pb.origin_G = on;
    pb.insertion_G = on + 0.1 * n + 0.05 * n.unitOrthogonal();
    Obstacle o;
    o.surface = c.s;
    pb.obstacles = {o};
    const PathSolution s = coldSolve(pb);
    SCOPED_TRACE(c.name);
    ASSERT_EQ(s.status, SolveStatus::Converged) << describe(s);
    EXPECT_FALSE(s.obstacles[0].in_contact) << describe(s);
    EXPECT_NEAR(s.length, (pb.insertion_G - pb.origin_G).norm(), 1e-12);
  }
}

// An end point inside by more than the tolerance (1e-10 |I - O|) is still an error.
TEST(WrapEndPointOnSurface, InsideStillRejected) {
  const EndCase c = endCases()[1];
  const PathProblem pb = endProblem(c, false, -1e-8);
  WarmStart warm;
  EXPECT_THROW(solvePath(pb, warm), WrappingError);
}

}  // namespace
}  // namespace sinew::wrapping
