// Differential geometry of the numeric surfaces (Scholz2015 Eqs. 1, 4-9, 20, 21, 27),
// closest points and the polynomial patch fit.
#include "surface_fixtures.hpp"

#include <sinew/wrapping/surfaces_shapes.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sinew::wrapping {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

std::vector<std::shared_ptr<const ParametricSurface>> parametricShapes() {
  Eigen::VectorXd coeff(PolynomialPatchSurface::coefficientCount(2));
  coeff << 0.1, 0.2, -0.1, -0.4, 0.1, -0.3;
  return {std::make_shared<EllipsoidSurface>(Vector3d(0.5, 0.35, 0.25)),
          std::make_shared<TorusSurface>(1.0, 0.3),
          std::make_shared<EllipticTorusSurface>(1.0, Vector2d(0.3, 0.15)),
          std::make_shared<PolynomialPatchSurface>(PatchDomain{-1, 1, -2, 2}, 2, coeff),
          std::make_shared<ParametricCylinderSurface>(0.2)};
}

TEST(SurfaceGeometry, ChartDerivativesMatchFiniteDifferences) {
  const double h = 1e-6;
  for (const auto& s : parametricShapes()) {
    for (int chart = 0; chart < s->chartCount(); ++chart) {
      const double u = 0.7 + 0.3 * chart, v = -0.4;
      SurfacePointDerivs d, up, um, vp, vm;
      s->evaluate(chart, u, v, d);
      s->evaluate(chart, u + h, v, up);
      s->evaluate(chart, u - h, v, um);
      s->evaluate(chart, u, v + h, vp);
      s->evaluate(chart, u, v - h, vm);
      const std::string w = s->typeName() + " chart " + std::to_string(chart);
      EXPECT_LT((d.xu - (up.x - um.x) / (2 * h)).norm(), 1e-8) << w;
      EXPECT_LT((d.xv - (vp.x - vm.x) / (2 * h)).norm(), 1e-8) << w;
      EXPECT_LT((d.xuu - (up.xu - um.xu) / (2 * h)).norm(), 1e-8) << w;
      EXPECT_LT((d.xuv - (vp.xu - vm.xu) / (2 * h)).norm(), 1e-8) << w;
      EXPECT_LT((d.xvv - (vp.xv - vm.xv) / (2 * h)).norm(), 1e-8) << w;
      // Eq. (1): outward normal. Outward = signed distance grows along N.
      const Vector3d N = calcFundamentalForms(d).normal;
      EXPECT_GT(s->signedDistance(d.x + 1e-4 * N), 0.5e-4) << w;
      EXPECT_LT(std::abs(s->signedDistance(d.x)), 1e-12) << w;
      // Chart inverse.
      const Vector2d uv = s->chartCoordinates(chart, d.x);
      SurfacePointDerivs back;
      s->evaluate(chart, uv[0], uv[1], back);
      EXPECT_LT((back.x - d.x).norm(), 1e-13) << w;
    }
  }
}

TEST(SurfaceGeometry, ChristoffelSymbolsSolveTheTangentialAcceleration) {
  // Geodesic equations (Eqs. 2-3) <=> x'' normal to the surface for any (u', v').
  for (const auto& s : parametricShapes()) {
    SurfacePointDerivs d;
    s->evaluate(0, 0.9, 0.3, d);
    const ChristoffelSymbols c = calcChristoffelSymbols(d);
    const double up = 0.7, vp = -1.3;
    const double upp = -(c.g111 * up * up + 2 * c.g112 * up * vp + c.g122 * vp * vp);
    const double vpp = -(c.g211 * up * up + 2 * c.g212 * up * vp + c.g222 * vp * vp);
    const Vector3d acc = d.xuu * up * up + 2 * d.xuv * up * vp + d.xvv * vp * vp + d.xu * upp + d.xv * vpp;
    EXPECT_NEAR(acc.dot(d.xu), 0, 1e-12) << s->typeName();
    EXPECT_NEAR(acc.dot(d.xv), 0, 1e-12) << s->typeName();
  }
}

TEST(SurfaceGeometry, CurvatureIdentities) {
  for (const auto& s : parametricShapes()) {
    SurfacePointDerivs d;
    s->evaluate(0, 1.1, 0.5, d);
    const FundamentalForms f = calcFundamentalForms(d);
    for (double ang : {0.0, 0.4, 1.3, 2.5}) {
      const double du = std::cos(ang), dv = std::sin(ang);
      const Vector3d t = (d.xu * du + d.xv * dv).normalized(), B = t.cross(f.normal);
      double kn = 0, tau = 0, kn_perp = 0, tau_perp = 0;
      s->curvatures(d.x, t, kn, tau);
      s->curvatures(d.x, B, kn_perp, tau_perp);
      EXPECT_NEAR(kn, calcNormalCurvature(f, du, dv), 1e-12) << s->typeName();       // Eq. (21)
      EXPECT_NEAR(tau, calcGeodesicTorsion(f, du, dv), 1e-12) << s->typeName();      // Eq. (20)
      EXPECT_NEAR(tau_perp, -tau, 1e-12) << s->typeName();                            // Eq. (25)
      // Gauss: K = det of the shape operator in the orthonormal frame (t, B), Eq. (27).
      EXPECT_NEAR(kn * kn_perp - tau * tau, calcGaussianCurvature(f), 1e-10) << s->typeName();
    }
  }
  // Known values: sphere K = 1/R^2, torus outer equator K = 1/(r (R + r)).
  EXPECT_NEAR(EllipsoidSurface(Vector3d(2, 2, 2)).gaussianCurvature(Vector3d(0, 2, 0)), 0.25, 1e-14);
  EXPECT_NEAR(TorusSurface(1.0, 0.3).gaussianCurvature(Vector3d(1.3, 0, 0)), 1 / (0.3 * 1.3), 1e-12);
  EXPECT_NEAR(TorusSurface(1.0, 0.3).gaussianCurvature(Vector3d(-0.7, 0, 0)), -1 / (0.3 * 0.7), 1e-12);
  EXPECT_NEAR(SuperellipsoidSurface(Vector3d(2, 2, 2), 2).gaussianCurvature(Vector3d(0, 0, 2)), 0.25, 1e-14);
  // Ellipsoid at the end of the a-axis: K = a^2 / (b^2 c^2).
  EXPECT_NEAR(EllipsoidSurface(Vector3d(3, 2, 1)).gaussianCurvature(Vector3d(3, 0, 0)), 9.0 / 4.0, 1e-12);
}

TEST(SurfaceGeometry, ClosestPointsAreOrthogonalProjections) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.5, 1.5);
  const EllipsoidSurface ell(Vector3d(0.9, 0.5, 0.3));
  const EllipticTorusSurface et(1.0, Vector2d(0.3, 0.6));
  const TorusSurface tor(1.0, 0.4);
  for (int k = 0; k < 200; ++k) {
    const Vector3d p(U(rng), U(rng), U(rng));
    for (const ParametricSurface* s : {static_cast<const ParametricSurface*>(&ell),
                                       static_cast<const ParametricSurface*>(&et),
                                       static_cast<const ParametricSurface*>(&tor)}) {
      const Vector3d y = s->projectToSurface(p);
      const Vector3d N = s->normal(y);
      EXPECT_LT(std::abs(s->signedDistance(y)), 1e-10) << s->typeName();
      // p - y is along the normal, and its signed length is the signed distance.
      EXPECT_LT(((p - y) - (p - y).dot(N) * N).norm(), 1e-9) << s->typeName() << " p=" << p.transpose();
      EXPECT_NEAR((p - y).dot(N), s->signedDistance(p), 1e-9) << s->typeName();
    }
  }
  // Ellipsoid: a point on the shortest-axis plane inside (degenerate branch).
  const Vector3d y = ell.projectToSurface(Vector3d(0.1, 0.05, 0.0));
  EXPECT_NEAR(y.cwiseQuotient(ell.radii()).squaredNorm(), 1.0, 1e-12);
  EXPECT_NEAR(ell.signedDistance(Vector3d(0.1, 0.05, 0.0)), -(y - Vector3d(0.1, 0.05, 0)).norm(), 1e-12);
}

TEST(SurfaceGeometry, PatchFitRecoversAPolynomialAndReportsResidual) {
  const PatchDomain dom{-0.1, 0.2, 0.0, 0.3};
  Eigen::VectorXd c(PolynomialPatchSurface::coefficientCount(3));
  c << 0.02, 0.01, -0.005, -0.03, 0.004, -0.02, 0.003, 0.001, -0.002, 0.0015;
  const PolynomialPatchSurface truth(dom, 3, c);
  Eigen::MatrixX3d pts(150, 3);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(dom.x_min, dom.x_max), uy(dom.y_min, dom.y_max);
  for (int i = 0; i < 150; ++i) {
    double h[6];
    pts(i, 0) = ux(rng);
    pts(i, 1) = uy(rng);
    truth.height(pts(i, 0), pts(i, 1), h);
    pts(i, 2) = h[0];
  }
  double rms = 1;
  const PolynomialPatchSurface fit = PolynomialPatchSurface::fit(dom, 3, pts, &rms);
  EXPECT_LT((fit.coefficients() - c).norm(), 1e-12);
  EXPECT_LT(rms, 1e-14);
  // A lower degree cannot represent it: residual is reported, not hidden.
  double rms2 = 0;
  PolynomialPatchSurface::fit(dom, 1, pts, &rms2);
  EXPECT_GT(rms2, 1e-5);
  EXPECT_THROW(PolynomialPatchSurface::fit(dom, 6, pts.topRows(10)), wrapping::WrappingError);
  EXPECT_THROW(PolynomialPatchSurface(dom, 2, c), wrapping::WrappingError);  // wrong count
}

}  // namespace
}  // namespace sinew::wrapping
