// Finite-difference checks of every analytic derivative of the NGV method
// (Scholz2015 Secs. 3-4) and of the banded Newton solve.
#include "../common/finite_difference.hpp"
#include "test_scenes.hpp"

#include <sinew/wrapping/ngv.hpp>

#include <Eigen/LU>

#include <gtest/gtest.h>

namespace sinew::wrapping {
namespace {

using testing::expectMatchesFiniteDifference;

constexpr double kStep = 1e-6;   // central-difference step [m, rad]
constexpr double kFdTol = 1e-6;  // O(h^2) truncation plus round-off / h

// Trihedra at P and Q stacked [x_P N_P B_P x_Q N_Q B_Q] (18 entries).
Eigen::VectorXd stackEnds(const GeodesicEnds& e) {
  Eigen::VectorXd v(18);
  v << e.P.x, e.P.N, e.P.B, e.Q.x, e.Q.N, e.Q.B;
  return v;
}

// use_default: perturb through the chart-free Surface::applyCorrection (what the
// numeric surfaces inherit) instead of the shape's exact override.
void checkTrihedronDerivatives(const Surface& s, const GeodesicParams& g, const std::string& what,
                               bool use_default = false) {
  GeodesicEnds e;
  s.shoot(g, e);
  ngv::BoundaryDerivatives dP, dQ;
  ngv::calcBoundaryDerivatives(e, dP, dQ);
  Eigen::MatrixXd analytic(18, 4);
  analytic << dP.x, dP.N, dP.B, dQ.x, dQ.N, dQ.B;
  const testing::Residual f = [&](int j, double d) {
    GeodesicParams gp = g;
    Eigen::Vector4d dxi = Eigen::Vector4d::Zero();
    dxi[j] = d;
    if (use_default)
      s.Surface::applyCorrection(gp, dxi);
    else
      s.applyCorrection(gp, dxi);
    GeodesicEnds ep;
    s.shoot(gp, ep);
    return Eigen::VectorXd(stackEnds(ep));
  };
  expectMatchesFiniteDifference(analytic, f, kStep, kFdTol, what);
}

TEST(NgvJacobian, TrihedronDerivativesSphere) {
  std::mt19937 rng(1);
  for (int trial = 0; trial < 20; ++trial) {
    const double R = 0.3 + 1.5 * std::uniform_real_distribution<double>(0, 1)(rng);
    SphereSurface s(R);
    const double l = R * std::uniform_real_distribution<double>(0.05, 3.0)(rng);
    const GeodesicParams g = testing::randomGeodesic(s, rng, l);
    checkTrihedronDerivatives(s, g, "sphere trial " + std::to_string(trial));
    checkTrihedronDerivatives(s, g, "sphere (default update) trial " + std::to_string(trial), true);
  }
}

TEST(NgvJacobian, TrihedronDerivativesCylinder) {
  std::mt19937 rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    const double R = 0.3 + 1.5 * std::uniform_real_distribution<double>(0, 1)(rng);
    CylinderSurface s(R);
    const double l = std::uniform_real_distribution<double>(0.05, 4.0)(rng);
    const GeodesicParams g = testing::randomGeodesic(s, rng, l);
    checkTrihedronDerivatives(s, g, "cylinder trial " + std::to_string(trial));
    checkTrihedronDerivatives(s, g, "cylinder (default update) trial " + std::to_string(trial), true);
  }
}

TEST(NgvJacobian, CurvaturesMatchShotGeodesic) {
  // curvatures() must agree with the values the shooter reports at P (both shapes).
  std::mt19937 rng(3);
  SphereSurface sp(0.7);
  CylinderSurface cy(0.4);
  for (const Surface* s : {static_cast<const Surface*>(&sp), static_cast<const Surface*>(&cy)}) {
    for (int trial = 0; trial < 10; ++trial) {
      const GeodesicParams g = testing::randomGeodesic(*s, rng, 0.5);
      GeodesicEnds e;
      s->shoot(g, e);
      double kn = 0, tau = 0, knp = 0, taup = 0;
      s->curvatures(e.P.x, e.P.t, kn, tau);
      s->curvatures(e.P.x, e.P.B, knp, taup);
      EXPECT_NEAR(kn, e.kn_P, 1e-12);
      EXPECT_NEAR(tau, e.tau_P, 1e-12);
      EXPECT_NEAR(knp, e.kn_perp_P, 1e-12);
      EXPECT_NEAR(taup, -e.tau_P, 1e-12);  // Scholz2015 Eq. (25): tau_perp = -tau
      s->curvatures(e.Q.x, e.Q.t, kn, tau);
      EXPECT_NEAR(kn, e.kn_Q, 1e-12);
      EXPECT_NEAR(tau, e.tau_Q, 1e-12);
    }
  }
}

// A random chain of m obstacles (spheres and cylinders, random poses) with random
// geodesics, laid out roughly along x so that segments are well defined.
struct RandomChain {
  PathProblem pb;
  std::vector<GeodesicParams> geo;
};

RandomChain randomChain(int m, std::mt19937& rng) {
  RandomChain c;
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  c.pb.origin_G = Eigen::Vector3d(-3, u(rng), u(rng));
  c.pb.insertion_G = Eigen::Vector3d(3.0 * m, u(rng), u(rng));
  for (int i = 0; i < m; ++i) {
    Obstacle o;
    const double R = 0.5 + 0.5 * (u(rng) + 0.5);
    if (i % 2 == 0)
      o.surface = std::make_shared<SphereSurface>(R);
    else
      o.surface = std::make_shared<CylinderSurface>(R);
    o.X_GS.linear() = testing::randomRotation(rng);
    o.X_GS.translation() = Eigen::Vector3d(3.0 * i, u(rng), u(rng));
    c.pb.obstacles.push_back(o);
    c.geo.push_back(testing::randomGeodesic(*o.surface, rng, 0.2 + (u(rng) + 0.5)));
  }
  return c;
}

Eigen::VectorXd pathError(const RandomChain& c, const std::vector<GeodesicParams>& geo, ngv::BandMatrix* J) {
  const int m = int(geo.size());
  std::vector<ngv::GeodesicState> st(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) ngv::evalGeodesic(c.pb.obstacles[std::size_t(k)], geo[std::size_t(k)], st[std::size_t(k)]);
  Eigen::VectorXd eps(4 * m);
  if (J) J->resize(4 * m, ngv::kLowerBand, ngv::kUpperBand);
  ngv::evalPathError(c.pb.origin_G, c.pb.insertion_G, st, m, eps, J);
  return eps;
}

TEST(NgvJacobian, PathErrorJacobianMatchesFiniteDifference) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 10; ++trial) {
    const int m = 1 + trial % 4;
    const RandomChain c = randomChain(m, rng);
    ngv::BandMatrix J;
    pathError(c, c.geo, &J);
    const Eigen::MatrixXd Jd = J.toDense();
    const testing::Residual f = [&](int col, double d) {
      std::vector<GeodesicParams> g = c.geo;
      Eigen::Vector4d dxi = Eigen::Vector4d::Zero();
      dxi[col % 4] = d;
      c.pb.obstacles[std::size_t(col / 4)].surface->applyCorrection(g[std::size_t(col / 4)], dxi);
      return pathError(c, g, nullptr);
    };
    // The full dense FD matrix is compared, so entries outside the band (5 lower,
    // 3 upper, Scholz2015 Sec. 4.1) are checked to be zero as well.
    expectMatchesFiniteDifference(Jd, f, kStep, kFdTol, "chain trial " + std::to_string(trial));
  }
}

TEST(NgvJacobian, BandedSolveEqualsDenseSolve) {
  std::mt19937 rng(5);
  const RandomChain c = randomChain(12, rng);
  ngv::BandMatrix J;
  const Eigen::VectorXd eps = pathError(c, c.geo, &J);
  const Eigen::MatrixXd Jd = J.toDense();
  EXPECT_EQ(J.lower(), 5);
  EXPECT_EQ(J.upper(), 3);
  const Eigen::VectorXd x_dense = Jd.partialPivLu().solve(-eps);
  ngv::BandMatrix J_lapack = J;
  Eigen::VectorXd x_band = -eps, x_lapack = -eps;
  ASSERT_TRUE(J.solveInPlace(x_band.data()));
  ASSERT_TRUE(J_lapack.solveInPlaceLapack(x_lapack.data()));
  EXPECT_LT((x_band - x_lapack).norm(), 1e-12 * (1 + x_dense.norm()));
  EXPECT_LT((x_band - x_dense).norm(), 1e-9 * (1 + x_dense.norm()));
  EXPECT_LT((Jd * x_band + eps).norm(), 1e-9 * (1 + eps.norm()));
  EXPECT_GT(x_dense.norm(), 1e-6);  // non-trivial system
}

}  // namespace
}  // namespace sinew::wrapping
