// Hinted sides (issue 20): two consecutive obstacles hinted on opposite sides, a
// sphere then a cylinder (an S-shaped path: over the sphere's +y side, under the
// cylinder's -y side). Before the fix the cold start reported "no convergence from
// the hinted start: restarted without hints" and returned the unhinted, shorter
// path on the other side, although the hinted S path is a valid locally shortest
// one. Scene (also data/scenes/s_path_sphere_cylinder.json): O = (-0.12, 0.02,
// 0.03), I = (0.12, 0, 0), sphere R = 0.02 at (sx, -0.01, 0), sx = -0.01 (swept),
// cylinder R = 0.02 along z through (0.04, 0, 0); hints 2 R beyond each centre.
//
// Checks:
// - converged, ||eps||_inf <= 1e-10 (the NGV optimality conditions, Scholz2015
//   Eq. 16: every segment tangent to its geodesics at P and Q);
// - both contacts on their hinted sides with positive geodesic length;
// - longer than the unhinted solve's shortest path;
// - a local length minimum, checked independently of the solver: the length of the
//   competitor curve O -> P1 -> (great circle) -> Q1 -> P2 -> (helix) -> Q2 -> I as
//   a function of the contact points moved on their surfaces. Its gradient vanishes
//   at the solution; moves along the geodesic tangents are flat to second order
//   (the tangency), so the test is the Hessian over the binormal moves of P1, Q1,
//   P2, Q2 (central differences, h = 1e-4 m): all eigenvalues > 0 (a sphere wrap
//   held on its far side has a negative one: the path slides off over the pole).
//   Plus random feasible perturbations (segments outside both obstacles) of 1e-4 m:
//   none shorter.
// - continuity over a sweep of the sphere's x where the S path exists:
//   |L(x1) - L(x2)| <= 2 |x1 - x2| (the length is 2-Lipschitz in an obstacle's
//   position: unit tension on two segments) + 1e-9, warm-started along the sweep
//   and cold at each point, both agreeing to 1e-9 m.
// - where the hinted side has no locally shortest path, the fallback is printed.
#include <sinew/wrapping/path.hpp>
#include <sinew/wrapping/surface.hpp>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <memory>
#include <random>
#include <string>

namespace sinew::wrapping {
namespace {

constexpr double kTol = 1e-10;

struct Scene {
  Eigen::Vector3d O{-0.12, 0.02, 0.03}, I{0.12, 0, 0};
  Eigen::Vector3d cs{-0.01, -0.01, 0}, cc{0.04, 0, 0};
  double rs = 0.02, rc = 0.02;  // [m] sphere and cylinder radii
};

PathProblem problem(const Scene& sc, bool hints) {
  PathProblem pb;
  pb.origin_G = sc.O;
  pb.insertion_G = sc.I;
  Obstacle s, c;
  s.surface = std::make_shared<SphereSurface>(sc.rs);
  s.X_GS.translation() = sc.cs;
  s.name = "sphere";
  c.surface = std::make_shared<CylinderSurface>(sc.rc);
  c.X_GS.translation() = sc.cc;
  c.name = "cylinder";
  if (hints) {
    s.hint_G = sc.cs + Eigen::Vector3d(0, 2 * sc.rs, 0);
    c.hint_G = sc.cc + Eigen::Vector3d(0, -2 * sc.rc, 0);
  }
  pb.obstacles = {s, c};
  return pb;
}

std::string describe(const PathSolution& s) {
  return std::string("status ") + toString(s.status) + ", length " + std::to_string(s.length) + ", eps " +
         std::to_string(s.path_error) + ": " + s.message;
}

// Both contacts on their hinted sides: sphere above its centre, cylinder below its axis.
bool onHintedSides(const PathSolution& s, const Scene& sc) {
  if (s.obstacles.size() != 2 || !s.obstacles[0].in_contact || !s.obstacles[1].in_contact) return false;
  return s.obstacles[0].P_G.y() > sc.cs.y() && s.obstacles[0].Q_G.y() > sc.cs.y() &&
         s.obstacles[1].P_G.y() < sc.cc.y() && s.obstacles[1].Q_G.y() < sc.cc.y();
}

// The competitor curve's length with contact points Y (P1, Q1 on the sphere, P2, Q2
// on the cylinder): straight segments plus the shortest great-circle arc and the
// helix (same turning direction as a short arc) between each pair.
double curveLength(const Scene& sc, const Eigen::Vector3d* Y) {
  const Eigen::Vector3d a = (Y[0] - sc.cs).normalized(), b = (Y[1] - sc.cs).normalized();
  const double sphere = sc.rs * std::atan2(a.cross(b).norm(), a.dot(b));
  const double fp = std::atan2(Y[2].y() - sc.cc.y(), Y[2].x() - sc.cc.x());
  const double fq = std::atan2(Y[3].y() - sc.cc.y(), Y[3].x() - sc.cc.x());
  const double cyl = std::hypot(sc.rc * std::remainder(fq - fp, 2 * M_PI), Y[3].z() - Y[2].z());
  return (Y[0] - sc.O).norm() + sphere + (Y[2] - Y[1]).norm() + cyl + (sc.I - Y[3]).norm();
}

Eigen::Vector3d ontoSurface(const Scene& sc, int k, const Eigen::Vector3d& p) {
  if (k < 2) return sc.cs + sc.rs * (p - sc.cs).normalized();
  Eigen::Vector3d d = p - sc.cc;
  const double z = d.z();
  d.z() = 0;
  return sc.cc + sc.rc * d.normalized() + Eigen::Vector3d(0, 0, z);
}

// Smallest eigenvalue of the Hessian of curveLength over binormal moves [1/m].
double binormalHessianMin(const Scene& sc, const PathSolution& s) {
  const Eigen::Vector3d X[4] = {s.obstacles[0].P_G, s.obstacles[0].Q_G, s.obstacles[1].P_G, s.obstacles[1].Q_G};
  Eigen::Vector3d T[4];
  for (int j = 0; j < 4; ++j) {
    Eigen::Vector3d n = X[j] - (j < 2 ? sc.cs : sc.cc);
    if (j >= 2) n.z() = 0;
    n.normalize();
    const ObstacleSolution& o = s.obstacles[std::size_t(j / 2)];
    Eigen::Vector3d t = j % 2 ? o.t_Q_G : o.t_P_G;
    t = (t - t.dot(n) * n).normalized();
    T[j] = n.cross(t);
  }
  auto f = [&](const Eigen::Vector4d& v) {
    Eigen::Vector3d Y[4];
    for (int k = 0; k < 4; ++k) Y[k] = ontoSurface(sc, k, X[k] + v[k] * T[k]);
    return curveLength(sc, Y);
  };
  const double h = 1e-4;
  Eigen::Matrix4d H;
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      Eigen::Vector4d ea = Eigen::Vector4d::Zero(), eb = Eigen::Vector4d::Zero();
      ea[a] = h;
      eb[b] = h;
      H(a, b) = (f(ea + eb) - f(ea - eb) - f(-ea + eb) + f(-ea - eb)) / (4 * h * h);
    }
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(0.5 * (H + H.transpose())).eigenvalues()[0];
}

// The checks of the header on one scene.
void checkKeepsHintedSides(const Scene& sc, double min_eig) {
  WarmStart warm, warm_unhinted;
  const PathProblem pb = problem(sc, true);
  const PathSolution s = solvePath(pb, warm);
  const PathSolution u = solvePath(problem(sc, false), warm_unhinted);
  ASSERT_EQ(s.status, SolveStatus::Converged) << describe(s);
  EXPECT_LE(s.path_error, kTol) << describe(s);
  ASSERT_TRUE(onHintedSides(s, sc)) << "S scene: expected the sphere contact above y = " << sc.cs.y()
                                    << " and the cylinder contact below y = " << sc.cc.y() << "; " << describe(s);
  EXPECT_EQ(s.message.find("without hints"), std::string::npos) << describe(s);
  EXPECT_GT(s.obstacles[0].geodesic_length, 1e-4) << "sphere geodesic: " << describe(s);
  EXPECT_GT(s.obstacles[1].geodesic_length, 1e-4) << "cylinder geodesic: " << describe(s);
  ASSERT_EQ(u.status, SolveStatus::Converged) << "unhinted: " << describe(u);
  EXPECT_GT(s.length, u.length + 1e-3) << "hinted " << describe(s) << " | unhinted " << describe(u);

  // Local minimum: the binormal Hessian is positive definite ...
  const double eig = binormalHessianMin(sc, s);
  EXPECT_GT(eig, min_eig) << "binormal Hessian of the S path's length, smallest eigenvalue [1/m]";
  // ... and no feasible perturbation of the contact points is shorter.
  const Eigen::Vector3d X[4] = {s.obstacles[0].P_G, s.obstacles[0].Q_G, s.obstacles[1].P_G, s.obstacles[1].Q_G};
  const double L0 = curveLength(sc, X);
  EXPECT_NEAR(L0, s.length, 1e-9) << "the competitor curve at the solution is the solved path";
  std::mt19937 rng(20);
  std::normal_distribution<double> nd;
  int feasible = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    Eigen::Vector3d Y[4];
    for (int k = 0; k < 4; ++k) Y[k] = ontoSurface(sc, k, X[k] + 1e-4 * Eigen::Vector3d(nd(rng), nd(rng), nd(rng)));
    const Eigen::Vector3d pts[6] = {sc.O, Y[0], Y[1], Y[2], Y[3], sc.I};
    bool ok = true;
    for (int seg = 0; seg < 3 && ok; ++seg)
      for (const Obstacle& o : pb.obstacles) {
        double lambda = 0;
        const Eigen::Isometry3d X_SG = o.X_GS.inverse();
        if (o.surface->minDistanceOnSegment(X_SG * pts[2 * seg], X_SG * pts[2 * seg + 1], lambda) < -1e-13) ok = false;
      }
    if (!ok) continue;
    ++feasible;
    EXPECT_GE(curveLength(sc, Y), L0 - 1e-12) << "perturbation " << trial << " shortens the S path";
  }
  EXPECT_GT(feasible, 50) << "too few feasible perturbations to test";
}

// The scene file's S path (sphere contact near its top, slightly on the +y side;
// smallest binormal eigenvalue 13.8 /m).
TEST(WrapHintedSides, SPathSphereThenCylinderKeepsBothHintedSides) { checkKeepsHintedSides(Scene{}, 1.0); }

// A pronounced S: the contacts' mid-points 0.71 R on the sphere's +y side and 0.94 R
// on the thin cylinder's -y side (eigenvalue 2.6 /m); before the fix also "no
// convergence from the hinted start: restarted without hints".
TEST(WrapHintedSides, PronouncedSPathKeepsBothHintedSides) {
  Scene sc;
  sc.O = {-0.12, 0.04, -0.03};
  sc.I = {0.12, -0.02, 0.03};
  sc.cs = {-0.01, 0, 0};
  sc.rc = 0.005;
  checkKeepsHintedSides(sc, 1.0);
}

TEST(WrapHintedSides, SweepOfTheSpherePositionIsContinuous) {
  // Sphere x from -0.030 to -0.006 m, 0.25 mm steps, warm-started as in a motion:
  // the S path exists throughout (smallest binormal eigenvalue 10.6 ... 14.9 /m).
  // Cold solves are compared on x in [-0.012, -0.006], where the straight-line
  // hinted start does not converge and the restart from the hinted contact set
  // does (the cold start still misses the S path at x = -0.014 and -0.013 m, see
  // docs/wrapping_surfaces.md "Hinted sides").
  Scene sc;
  WarmStart warm;
  double prev_L = 0, prev_x = 0;
  for (int k = 0; k <= 96; ++k) {
    sc.cs.x() = -0.030 + 0.00025 * k;
    const PathProblem pb = problem(sc, true);
    const PathSolution s = solvePath(pb, warm);
    const std::string at = "sphere at x = " + std::to_string(sc.cs.x()) + ": ";
    ASSERT_EQ(s.status, SolveStatus::Converged) << at << describe(s);
    ASSERT_TRUE(onHintedSides(s, sc)) << at << "warm sweep left the hinted sides; " << describe(s);
    EXPECT_LE(s.path_error, kTol) << at << describe(s);
    EXPECT_GT(binormalHessianMin(sc, s), 1.0) << at << "not a local minimum";
    if (k > 0) {
      EXPECT_LE(std::abs(s.length - prev_L), 2 * std::abs(sc.cs.x() - prev_x) + 1e-9) << at << describe(s);
    }
    if (k >= 72 && k % 2 == 0) {  // the cold hinted solve gives the same path
      WarmStart cold;
      const PathSolution c = solvePath(pb, cold);
      ASSERT_EQ(c.status, SolveStatus::Converged) << at << "cold: " << describe(c);
      EXPECT_TRUE(onHintedSides(c, sc)) << at << "cold: " << describe(c);
      EXPECT_NEAR(c.length, s.length, 1e-9) << at << "cold " << describe(c) << " | warm " << describe(s);
    }
    prev_L = s.length;
    prev_x = sc.cs.x();
  }
}

TEST(WrapHintedSides, HintedSideWithoutALocalMinimumFallsBackAndSaysSo) {
  // A sphere and a cylinder of the same size 8 cm apart, the path nearly straight
  // between them: the S path over the sphere's +y side and under the cylinder
  // slides off the sphere (no locally shortest path on that side).
  Scene sc;
  sc.O = {-0.12, 0.03, -0.01};
  sc.I = {0.12, -0.005, 0.01};
  sc.cs = {-0.04, 0, 0};
  sc.cc = {0.04, 0, 0};
  WarmStart warm;
  const PathSolution s = solvePath(problem(sc, true), warm);
  ASSERT_NE(s.status, SolveStatus::Failed) << describe(s);
  if (!onHintedSides(s, sc)) {
    EXPECT_NE(s.message.find("hint"), std::string::npos) << "a lost hinted side must be reported: " << describe(s);
  } else {
    EXPECT_GT(binormalHessianMin(sc, s), 0.0) << "a hinted path returned must be a local minimum: " << describe(s);
  }
}

}  // namespace
}  // namespace sinew::wrapping
