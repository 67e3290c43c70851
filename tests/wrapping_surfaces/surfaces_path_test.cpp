// NGV paths over numeric surfaces: path-error Jacobian by finite differences,
// shortest lengths against an independent polyline minimisation, Eq. (81) against
// finite differences on moving ellipsoids and tori, and a three-turn cylinder wrap
// that stays continuous while the scene moves (Scholz2015 Fig. 8).
#include "../common/finite_difference.hpp"
#include "polyline_reference.hpp"
#include "surface_fixtures.hpp"

#include <sinew/wrapping/ngv.hpp>
#include <sinew/wrapping/path.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

namespace sinew::wrapping {
namespace {

using Eigen::Vector3d;
using testing::tightOptions;

// --- Path-error Jacobian (Scholz2015 Eqs. 53-62) -------------------------------------

Eigen::VectorXd pathError(const PathProblem& pb, const std::vector<GeodesicParams>& geo,
                          ngv::BandMatrix* J) {
  const int m = int(geo.size());
  std::vector<ngv::GeodesicState> st(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) ngv::evalGeodesic(pb.obstacles[std::size_t(k)], geo[std::size_t(k)], st[std::size_t(k)]);
  Eigen::VectorXd eps(4 * m);
  if (J) J->resize(4 * m, ngv::kLowerBand, ngv::kUpperBand);
  ngv::evalPathError(pb.origin_G, pb.insertion_G, st, m, eps, J);
  return eps;
}

void checkJacobian(const PathProblem& pb, const std::vector<GeodesicParams>& geo, const std::string& what) {
  ngv::BandMatrix J;
  pathError(pb, geo, &J);
  const testing::Residual f = [&](int col, double d) {
    std::vector<GeodesicParams> g = geo;
    Eigen::Vector4d dxi = Eigen::Vector4d::Zero();
    dxi[col % 4] = d;
    pb.obstacles[std::size_t(col / 4)].surface->applyCorrection(g[std::size_t(col / 4)], dxi);
    return pathError(pb, g, nullptr);
  };
  testing::expectMatchesFiniteDifference(J.toDense(), f, 1e-6, 2e-6, what);
}

TEST(NumericPaths, PathErrorJacobianMatchesFiniteDifferenceOnEveryShape) {
  for (const auto& c : testing::allShapeCases()) {
    // One obstacle, rotated and shifted; O and I off the tangent lines so eps != 0.
    PathProblem pb;
    Obstacle o;
    o.surface = c.surface;
    o.X_GS.linear() = Eigen::AngleAxisd(0.3, Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    o.X_GS.translation() = Vector3d(0.1, -0.2, 0.3);
    GeodesicEnds e;
    c.surface->shoot(c.geodesic, e);
    pb.origin_G = o.X_GS * (e.P.x - 0.8 * e.P.t + 0.1 * e.P.N + 0.05 * e.P.B);
    pb.insertion_G = o.X_GS * (e.Q.x + 0.7 * e.Q.t + 0.15 * e.Q.N - 0.05 * e.Q.B);
    pb.obstacles = {o};
    checkJacobian(pb, {c.geodesic}, c.name);
  }
  // A chain ellipsoid -> torus -> patch (couplings between neighbours).
  const auto cases = testing::allShapeCases();
  PathProblem pb;
  std::vector<GeodesicParams> geo;
  for (int idx : {0, 2, 4}) {
    Obstacle o;
    o.surface = cases[std::size_t(idx)].surface;
    o.X_GS.translation() = Vector3d(3.0 * double(geo.size()), 0.1 * idx, 0);
    pb.obstacles.push_back(o);
    geo.push_back(cases[std::size_t(idx)].geodesic);
  }
  pb.origin_G = Vector3d(-3, 0.5, 1);
  pb.insertion_G = Vector3d(9, -0.5, 1);
  checkJacobian(pb, geo, "ellipsoid-torus-patch chain");
}

// --- Shortest lengths against the polyline reference ------------------------------

struct ReferenceCase {
  std::string name;
  PathProblem pb;
  testing::Constraint constraint;  // in S (the obstacle is at the identity pose)
};

double ngvLengthAndPolylineReference(const ReferenceCase& rc, double& reference) {
  WarmStart ws;
  SolverOptions opt;
  opt.tolerance = 1e-12;
  const PathSolution s = solvePath(rc.pb, ws, opt);
  EXPECT_EQ(s.status, SolveStatus::Converged) << rc.name << ": " << s.message;
  EXPECT_TRUE(s.obstacles.at(0).in_contact) << rc.name;
  const Surface& surf = *rc.pb.obstacles[0].surface;
  const GeodesicParams g = ws.geodesics.at(0);
  // The geodesic part between the NGV contact points P and Q by discretised curves
  // with m = 24, 48, 96 chords, started off the geodesic (perturbed samples).
  std::vector<double> L;
  GeodesicEnds ends;
  surf.shoot(g, ends);
  for (int m : {24, 48, 96}) {
    std::vector<Vector3d> v;
    for (int k = 0; k <= m; ++k) {
      GeodesicEnds e;
      surf.shoot(GeodesicParams{g.p_S, g.t_S, g.length * k / m}, e);
      const double bump = std::sin(M_PI * k / m);  // zero at the fixed ends
      v.push_back(e.Q.x + 2e-3 * g.length * bump * e.Q.B);
    }
    L.push_back(testing::minimiseDiscreteLength(rc.constraint, v));
  }
  const double r1a = (4 * L[1] - L[0]) / 3, r1b = (4 * L[2] - L[1]) / 3;
  const double ref_geodesic = (16 * r1b - r1a) / 15;
  const Vector3d P_G = rc.pb.obstacles[0].X_GS * ends.P.x, Q_G = rc.pb.obstacles[0].X_GS * ends.Q.x;
  reference = (P_G - rc.pb.origin_G).norm() + ref_geodesic + (rc.pb.insertion_G - Q_G).norm();
  std::printf("%s: NGV geodesic %.12f  discrete m=24 %.12f m=48 %.12f m=96 %.12f  Richardson %.12f  "
              "rel %.2e; path %.12f vs %.12f\n",
              rc.name.c_str(), g.length, L[0], L[1], L[2], ref_geodesic,
              std::abs(g.length - ref_geodesic) / g.length, s.length, reference);
  // Inscribed polylines: shorter than the geodesic and converging to it like m^-2.
  EXPECT_LT(L[0], L[1]) << rc.name;
  EXPECT_LT(L[1], L[2]) << rc.name;
  EXPECT_LT(L[2], g.length) << rc.name;
  EXPECT_NEAR((L[1] - L[0]) / (L[2] - L[1]), 4.0, 0.2) << rc.name;
  EXPECT_NEAR(g.length, ref_geodesic, 1e-6 * g.length) << rc.name;
  return s.length;
}

testing::Constraint ellipsoidConstraint(const Vector3d& r) {
  const Vector3d w = r.cwiseProduct(r).cwiseInverse();
  return {[w](const Vector3d& x) { return x.cwiseProduct(x).dot(w) - 1; },
          [w](const Vector3d& x) { return Vector3d(2 * x.cwiseProduct(w)); },
          [w](const Vector3d&) { return Eigen::Matrix3d(2 * w.asDiagonal()); }};
}

testing::Constraint torusConstraint(double R, double r) {
  // c = (rho - R)^2 + z^2 - r^2, rho = sqrt(x^2 + y^2).
  return {[R, r](const Vector3d& x) {
            const double rho = std::hypot(x[0], x[1]);
            return (rho - R) * (rho - R) + x[2] * x[2] - r * r;
          },
          [R](const Vector3d& x) {
            const double rho = std::hypot(x[0], x[1]), f = 2 * (rho - R) / rho;
            return Vector3d(f * x[0], f * x[1], 2 * x[2]);
          },
          [R](const Vector3d& x) {
            const double rho = std::hypot(x[0], x[1]);
            const Eigen::Vector2d q(x[0], x[1]);
            Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
            // d/dq [2 (1 - R/rho) q] = 2 (1 - R/rho) I + 2 R q q^T / rho^3
            H.topLeftCorner<2, 2>() = 2 * (1 - R / rho) * Eigen::Matrix2d::Identity() +
                                      2 * R * q * q.transpose() / (rho * rho * rho);
            H(2, 2) = 2;
            return H;
          }};
}

TEST(NumericPaths, ShortestLengthsMatchPolylineReference) {
  std::vector<ReferenceCase> cases;
  {
    ReferenceCase c{"ellipsoid", {}, ellipsoidConstraint(Vector3d(0.5, 0.35, 0.25))};
    Obstacle o;
    o.surface = std::make_shared<EllipsoidSurface>(Vector3d(0.5, 0.35, 0.25), tightOptions());
    o.hint_G = Vector3d(0, 0.2, 1);
    c.pb.obstacles = {o};
    c.pb.origin_G = Vector3d(-1.0, 0.1, 0.1);
    c.pb.insertion_G = Vector3d(0.9, -0.2, 0.05);
    cases.push_back(c);
  }
  {
    ReferenceCase c{"torus_outer", {}, torusConstraint(1.0, 0.3)};
    Obstacle o;
    o.surface = std::make_shared<TorusSurface>(1.0, 0.3, tightOptions());
    o.hint_G = Vector3d(2, 0.1, 0);
    c.pb.obstacles = {o};
    c.pb.origin_G = Vector3d(0.95, 0.3, -1.0);
    c.pb.insertion_G = Vector3d(1.05, -0.2, 1.0);
    cases.push_back(c);
  }
  {
    ReferenceCase c{"torus_inner_saddle", {}, torusConstraint(1.0, 0.3)};
    Obstacle o;
    o.surface = std::make_shared<TorusSurface>(1.0, 0.3, tightOptions());
    o.hint_G = Vector3d(0.5, 0.0, 0);
    c.pb.obstacles = {o};
    c.pb.origin_G = Vector3d(1.0, 0.15, -0.8);
    c.pb.insertion_G = Vector3d(1.0, -0.1, 0.8);
    cases.push_back(c);
  }
  for (const auto& rc : cases) {
    double reference = 0;
    const double L = ngvLengthAndPolylineReference(rc, reference);
    EXPECT_NEAR(L, reference, 1e-6 * L) << rc.name;
  }
}

// --- Eq. (81) on moving numeric surfaces --------------------------------------------

PathProblem at(const PathProblem& base, double t) {
  PathProblem p = base;
  p.origin_G += t * base.v_origin_G;
  p.insertion_G += t * base.v_insertion_G;
  for (auto& o : p.obstacles) {
    const double w = o.w_GS.norm();
    const Eigen::Matrix3d Rt =
        w > 0 ? Eigen::AngleAxisd(w * t, o.w_GS / w).toRotationMatrix() : Eigen::Matrix3d::Identity();
    o.X_GS.linear() = Rt * o.X_GS.linear();
    o.X_GS.translation() += t * o.v_GS;
  }
  return p;
}

TEST(NumericPaths, RateOfLengthChangeMatchesFiniteDifferenceOnMovingEllipsoidAndTorus) {
  PathProblem pb;
  pb.origin_G = Vector3d(-1.2, 0.1, 0.2);
  pb.insertion_G = Vector3d(3.0, -0.1, 0.1);
  pb.v_origin_G = Vector3d(0.3, -0.2, 0.5);
  pb.v_insertion_G = Vector3d(-0.4, 0.7, 0.1);
  Obstacle e;
  e.surface = std::make_shared<EllipsoidSurface>(Vector3d(0.5, 0.35, 0.25), tightOptions());
  e.X_GS.linear() = Eigen::AngleAxisd(0.4, Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  e.v_GS = Vector3d(0.1, 0.3, -0.2);
  e.w_GS = Vector3d(0.5, -0.3, 0.8);
  e.hint_G = Vector3d(0, 0, 1);
  Obstacle t;
  t.surface = std::make_shared<TorusSurface>(0.4, 0.15, tightOptions());
  // Axis along x: the path crosses the ring's bottom tube transversally (along the
  // tube it would be stationary but not shortest, which the solver rejects).
  t.X_GS.linear() = Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()).toRotationMatrix();
  t.X_GS.translation() = Vector3d(1.4, 0, 0.55);
  t.v_GS = Vector3d(-0.2, 0.1, 0.4);
  t.w_GS = Vector3d(1.0, 0.2, -0.5);
  t.hint_G = Vector3d(1.4, 0, -1);
  pb.obstacles = {e, t};
  SolverOptions opt;
  opt.tolerance = 1e-12;
  WarmStart w0;
  const PathSolution s0 = solvePath(pb, w0, opt);
  ASSERT_EQ(s0.status, SolveStatus::Converged) << s0.message;
  ASSERT_TRUE(s0.obstacles[0].in_contact && s0.obstacles[1].in_contact);
  const double h = 1e-4;
  WarmStart wp = w0, wm = w0;
  const PathSolution sp = solvePath(at(pb, h), wp, opt), sm = solvePath(at(pb, -h), wm, opt);
  ASSERT_EQ(sp.status, SolveStatus::Converged);
  ASSERT_EQ(sm.status, SolveStatus::Converged);
  const double fd = (sp.length - sm.length) / (2 * h);
  std::printf("Ldot: Eq. 81 %.12f, central difference %.12f\n", s0.length_dot, fd);
  EXPECT_GT(std::abs(s0.length_dot), 0.1);
  EXPECT_NEAR(s0.length_dot, fd, 1e-6 * std::abs(fd));
}

// --- Three turns around a cylinder (Scholz2015 Sec. 6.2, Fig. 8) ---------------------

TEST(NumericPaths, ThreeTurnsAroundACylinderStayContinuousAsTheSceneMoves) {
  const double R = 0.05, alpha = 0.25;  // helix angle
  const double turns = 3, L0 = turns * 2 * M_PI * R / std::cos(alpha);
  auto build = [&](std::shared_ptr<const Surface> s, WarmStart& ws) {
    PathProblem pb;
    Obstacle o;
    o.surface = s;
    o.name = s->typeName();
    pb.obstacles = {o};
    const Vector3d P(R, 0, 0), tP = Vector3d(0, std::cos(alpha), std::sin(alpha));
    GeodesicEnds e;
    CylinderSurface(R).shoot(GeodesicParams{P, tP, L0}, e);
    pb.origin_G = P - 0.3 * tP;
    pb.insertion_G = e.Q.x + 0.3 * e.Q.t;
    pb.v_insertion_G = Vector3d(0.2, -0.1, 0.15);
    pb.v_origin_G = Vector3d(0.05, 0.1, -0.1);
    ws.valid = true;
    ws.geodesics = {GeodesicParams{P, tP, L0}};
    ws.in_contact = {true};
    return pb;
  };
  WarmStart wn, wa;
  const PathProblem pn = build(std::make_shared<ParametricCylinderSurface>(R), wn);
  const PathProblem pa = build(std::make_shared<CylinderSurface>(R), wa);
  SolverOptions opt;
  opt.tolerance = 1e-10;
  double prev_len = -1, max_jump = 0, max_diff = 0;
  const double dt = 0.02;
  for (int step = 0; step <= 100; ++step) {
    const double t = step * dt * std::sin(0.05 * step);  // back and forth
    const PathSolution sn = solvePath(at(pn, t), wn, opt), sa = solvePath(at(pa, t), wa, opt);
    ASSERT_EQ(sn.status, SolveStatus::Converged) << "step " << step << ": " << sn.message;
    ASSERT_EQ(sa.status, SolveStatus::Converged) << "step " << step << ": " << sa.message;
    ASSERT_TRUE(sn.obstacles[0].in_contact);
    // Still three turns: the geodesic's azimuthal travel is ~ 3 * 2 pi.
    const GeodesicParams& g = wn.geodesics[0];
    const double azimuth = g.length * g.t_S.dot(Vector3d(-g.p_S[1], g.p_S[0], 0).normalized()) / R;
    EXPECT_NEAR(azimuth / (2 * M_PI), turns, 0.5) << "step " << step;
    max_diff = std::max(max_diff, std::abs(sn.length - sa.length));
    if (prev_len >= 0) max_jump = std::max(max_jump, std::abs(sn.length - prev_len));
    prev_len = sn.length;
  }
  std::printf("three turns: max |L_numeric - L_analytic| %.2e, max |dL| per step %.2e\n", max_diff, max_jump);
  EXPECT_LT(max_diff, 1e-9);
  EXPECT_LT(max_jump, 0.02);  // |v| dt scale: no jump to a different number of turns
}

}  // namespace
}  // namespace sinew::wrapping
