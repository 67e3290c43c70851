// Numeric geodesic shooting: closed forms on sphere and cylinder, parametric vs
// implicit ellipsoid, natural-variation derivatives (Scholz2015 Eqs. 23-52) by finite
// differences on every numeric shape, thread safety.
#include "../common/finite_difference.hpp"
#include "surface_fixtures.hpp"

#include <sinew/wrapping/ngv.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <thread>

namespace sinew::wrapping {
namespace {

using Eigen::Vector3d;
using testing::tightOptions;

constexpr double kClosedFormTol = 1e-9;  // numeric vs closed form

void expectVecNear(const Vector3d& a, const Vector3d& b, double tol, const std::string& what) {
  EXPECT_LT((a - b).norm(), tol) << what << ": " << a.transpose() << " vs " << b.transpose();
}

void expectEndsNear(const GeodesicEnds& a, const GeodesicEnds& b, double tol, const std::string& w) {
  expectVecNear(a.P.x, b.P.x, tol, w + " P.x");
  expectVecNear(a.P.t, b.P.t, tol, w + " P.t");
  expectVecNear(a.P.N, b.P.N, tol, w + " P.N");
  expectVecNear(a.P.B, b.P.B, tol, w + " P.B");
  expectVecNear(a.Q.x, b.Q.x, tol, w + " Q.x");
  expectVecNear(a.Q.t, b.Q.t, tol, w + " Q.t");
  expectVecNear(a.Q.N, b.Q.N, tol, w + " Q.N");
  expectVecNear(a.Q.B, b.Q.B, tol, w + " Q.B");
  EXPECT_NEAR(a.a, b.a, tol) << w;
  EXPECT_NEAR(a.da, b.da, tol) << w;
  EXPECT_NEAR(a.r, b.r, tol) << w;
  EXPECT_NEAR(a.dr, b.dr, tol) << w;
  EXPECT_NEAR(a.kn_P, b.kn_P, tol) << w;
  EXPECT_NEAR(a.kn_Q, b.kn_Q, tol) << w;
  EXPECT_NEAR(a.tau_P, b.tau_P, tol) << w;
  EXPECT_NEAR(a.tau_Q, b.tau_Q, tol) << w;
  EXPECT_NEAR(a.kn_perp_P, b.kn_perp_P, tol) << w;
  EXPECT_NEAR(a.kn_perp_Q, b.kn_perp_Q, tol) << w;
}

// --- Closed forms ------------------------------------------------------------------

TEST(NumericShooting, SphereMatchesGreatCircleIncludingPoleCrossing) {
  const double R = 0.04;
  const SphereSurface analytic(R);
  const EllipsoidSurface parametric(Vector3d(R, R, R), tightOptions());
  const SuperellipsoidSurface implicit(Vector3d(R, R, R), 2.0, tightOptions());
  struct Case { Vector3d p, d; double len; };
  const Case cases[] = {
      {{1, 0.2, 0.1}, {0.1, 0.3, 1}, 1.3 * M_PI * R},   // over the +z pole: chart switch
      {{0.3, -1, 0.4}, {1, 0.2, 0.1}, 0.7 * R},
      {{0.1, 0.2, 1}, {1, -0.5, 0}, 2.2 * M_PI * R},     // starts near a pole, > one turn
      {{0.5, 0.5, 0.5}, {-1, 1, 0.3}, -0.8 * R}};         // negative length: backwards
  for (const Case& c : cases) {
    GeodesicParams g = testing::makeGeodesic(analytic, c.p * R, c.d, c.len);
    GeodesicEnds ref, num, imp;
    analytic.shoot(g, ref);
    parametric.shoot(g, num);
    implicit.shoot(g, imp);
    expectEndsNear(num, ref, kClosedFormTol, "parametric sphere");
    expectEndsNear(imp, ref, kClosedFormTol, "implicit sphere");
  }
}

TEST(NumericShooting, CylinderMatchesHelix) {
  const double R = 0.03;
  const CylinderSurface analytic(R);
  const ParametricCylinderSurface parametric(R, tightOptions());
  for (double len : {0.01, 0.2, 6 * M_PI * R * 1.2, -0.05}) {  // incl. three full turns
    GeodesicParams g = testing::makeGeodesic(analytic, Vector3d(0.02, -0.025, 0.01), Vector3d(0.3, 0.4, 0.2), len);
    GeodesicEnds ref, num;
    analytic.shoot(g, ref);
    parametric.shoot(g, num);
    expectEndsNear(num, ref, kClosedFormTol, "parametric cylinder, length " + std::to_string(len));
    EXPECT_NEAR(num.a, 1.0, 1e-12);
    EXPECT_NEAR(num.r, len, 1e-9);
  }
}

TEST(NumericShooting, ParametricAndImplicitEllipsoidAgree) {
  // Two independent integrations (surface coordinates with chart switches vs 3D with
  // Baumgarte stabilisation) of the same geodesics.
  const Vector3d radii(0.035, 0.02, 0.025);
  const EllipsoidSurface par(radii, tightOptions());
  const SuperellipsoidSurface imp(radii, 2.0, tightOptions());
  for (int k = 0; k < 6; ++k) {
    const Vector3d near(std::cos(0.9 * k), std::sin(1.7 * k), 0.3 * k - 0.7);
    const Vector3d dir(std::sin(2.1 * k), 0.4, std::cos(1.3 * k));
    GeodesicParams g = testing::makeGeodesic(par, near.cwiseProduct(radii), dir, 0.05 + 0.02 * k);
    GeodesicEnds a, b;
    par.shoot(g, a);
    imp.shoot(g, b);
    expectEndsNear(a, b, 5e-9, "ellipsoid case " + std::to_string(k));
    EXPECT_LT(std::abs(par.signedDistance(a.Q.x)), 1e-12);
  }
}

TEST(NumericShooting, AllIntegratorsAgree) {
  // RungeKutta78 (default), ARKODE ERKStep and CVODE Adams, incl. a pole crossing
  // (root-found chart switch for the SUNDIALS backends, step-end switch for RK78).
  for (ShootIntegrator integ : {ShootIntegrator::ArkodeErk, ShootIntegrator::CvodeAdams}) {
    NumericShootOptions o = tightOptions();
    o.integrator = integ;
    const auto ref_cases = testing::allShapeCases();
    const auto cases = testing::allShapeCases(o);
    for (std::size_t i = 0; i < cases.size(); ++i) {
      GeodesicEnds a, b;
      ref_cases[i].surface->shoot(ref_cases[i].geodesic, a);
      cases[i].surface->shoot(cases[i].geodesic, b);
      expectEndsNear(b, a, 2e-9, cases[i].name + (integ == ShootIntegrator::CvodeAdams ? " cvode" : " arkode"));
    }
  }
}

TEST(NumericShooting, SamplesLieOnTheSurfaceAndIncludeBothEnds) {
  for (const auto& c : testing::allShapeCases()) {
    std::vector<Vector3d> samples;
    GeodesicEnds e;
    c.surface->shoot(c.geodesic, e, &samples);
    ASSERT_GE(samples.size(), 2u) << c.name;
    expectVecNear(samples.front(), e.P.x, 1e-12, c.name + " first sample");
    expectVecNear(samples.back(), e.Q.x, 1e-8, c.name + " last sample");
    double polyline = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      EXPECT_LT(std::abs(c.surface->signedDistance(samples[i])), 1e-8) << c.name << " sample " << i;
      if (i > 0) polyline += (samples[i] - samples[i - 1]).norm();
    }
    // Chord polyline is a little shorter than the geodesic.
    EXPECT_LT(polyline, c.geodesic.length + 1e-12) << c.name;
    EXPECT_GT(polyline, 0.99 * c.geodesic.length) << c.name;
  }
}

// --- Natural variations (Scholz2015 Eqs. 23, 24, 40, 41, 51, 52) ----------------------

// Apply the natural variation j of size h to g (first-order exact, symmetric in h).
GeodesicParams vary(const Surface& s, const GeodesicParams& g, int j, double h) {
  GeodesicEnds e;
  s.shoot(GeodesicParams{g.p_S, g.t_S, 0.0}, e);
  GeodesicParams out = g;
  switch (j) {
    case 0: {  // ds_P: slide the start along the geodesic
      GeodesicEnds m;
      s.shoot(GeodesicParams{g.p_S, g.t_S, h}, m);
      out.p_S = m.Q.x;
      out.t_S = m.Q.t;
      break;
    }
    case 1: {  // dbeta_P: binormal shift, tangent parallel (projected)
      out.p_S = s.projectToSurface(e.P.x + h * e.P.B);
      out.t_S = testing::tangentAt(s, out.p_S, e.P.t);
      break;
    }
    case 2:  // dtheta: clockwise rotation about N (dt/dtheta = B, Eq. 41)
      out.t_S = std::cos(h) * e.P.t + std::sin(h) * e.P.B;
      break;
    default:  // dl
      out.length += h;
  }
  return out;
}

Eigen::VectorXd stackFrames(const GeodesicEnds& e) {
  Eigen::VectorXd v(18);
  v << e.P.x, e.P.N, e.P.B, e.Q.x, e.Q.N, e.Q.B;
  return v;
}

TEST(NumericShooting, NaturalVariationDerivativesMatchFiniteDifferences) {
  for (const auto& c : testing::allShapeCases()) {
    GeodesicEnds e;
    c.surface->shoot(c.geodesic, e);
    ngv::BoundaryDerivatives dP, dQ;
    ngv::calcBoundaryDerivatives(e, dP, dQ);
    Eigen::MatrixXd analytic(18, 4);
    analytic << dP.x, dP.N, dP.B, dQ.x, dQ.N, dQ.B;
    testing::expectMatchesFiniteDifference(
        analytic,
        [&](int j, double h) {
          GeodesicEnds m;
          c.surface->shoot(vary(*c.surface, c.geodesic, j, h), m);
          return stackFrames(m);
        },
        1e-5, 2e-6, c.name);
  }
}

TEST(NumericShooting, CurvatureQueriesMatchShotEnds) {
  for (const auto& c : testing::allShapeCases()) {
    GeodesicEnds e;
    c.surface->shoot(c.geodesic, e);
    double kn = 0, tau = 0;
    c.surface->curvatures(e.Q.x, e.Q.t, kn, tau);
    EXPECT_NEAR(kn, e.kn_Q, 1e-9) << c.name;
    EXPECT_NEAR(tau, e.tau_Q, 1e-9) << c.name;
    c.surface->curvatures(e.P.x, e.P.B, kn, tau);
    EXPECT_NEAR(kn, e.kn_perp_P, 1e-9) << c.name;
    EXPECT_NEAR(tau, -e.tau_P, 1e-9) << c.name;  // Eq. (25): tau_perp = -tau
    expectVecNear(c.surface->normal(e.Q.x), e.Q.N, 1e-9, c.name + " normal");
    // Shooting back from Q along -t_Q returns to P.
    GeodesicEnds back;
    c.surface->shoot(GeodesicParams{e.Q.x, -e.Q.t, c.geodesic.length}, back);
    expectVecNear(back.Q.x, e.P.x, 1e-8, c.name + " round trip");
  }
}

TEST(NumericShooting, ThreadsShareOneSurface) {
  const auto cases = testing::allShapeCases();
  std::vector<GeodesicEnds> ref(cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) cases[i].surface->shoot(cases[i].geodesic, ref[i]);
  std::vector<double> worst(2, 0.0);
  auto work = [&](int id) {
    for (int rep = 0; rep < 20; ++rep)
      for (std::size_t i = 0; i < cases.size(); ++i) {
        GeodesicEnds e;
        cases[i].surface->shoot(cases[i].geodesic, e);
        worst[id] = std::max(worst[id], (e.Q.x - ref[i].Q.x).norm() + std::abs(e.r - ref[i].r));
      }
  };
  std::thread t0(work, 0), t1(work, 1);
  t0.join();
  t1.join();
  EXPECT_EQ(worst[0], 0.0);
  EXPECT_EQ(worst[1], 0.0);
}

TEST(NumericShooting, DegenerateInputThrowsNamingTheSurface) {
  const EllipsoidSurface s(Vector3d(1, 2, 3));
  GeodesicEnds e;
  try {
    s.shoot(GeodesicParams{Vector3d(1, 0, 0), Vector3d(1, 0, 0), 1.0}, e);  // t = normal
    FAIL() << "expected GeodesicShootingError";
  } catch (const GeodesicShootingError& ex) {
    EXPECT_NE(std::string(ex.what()).find("ellipsoid"), std::string::npos);
  }
  EXPECT_THROW(EllipsoidSurface(Vector3d(1, -2, 3)), wrapping::WrappingError);
  EXPECT_THROW(TorusSurface(0.2, 0.3), wrapping::WrappingError);
  EXPECT_THROW(SuperellipsoidSurface(Vector3d(1, 1, 1), 1.5), wrapping::WrappingError);
}

}  // namespace
}  // namespace sinew::wrapping
