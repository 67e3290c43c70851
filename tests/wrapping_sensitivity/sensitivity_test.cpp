// NGV path sensitivities (wrapping/include/sinew/wrapping/sensitivity.hpp): every
// analytic derivative against central differences of fully re-solved paths, closed
// forms on a planar cylinder, behaviour near lift-off, bad input.
#include "sensitivity_fixture.hpp"

#include <sinew/wrapping/ngv.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include <gtest/gtest.h>

#include <cstdio>

namespace sinew::wrapping::testing {
namespace {

constexpr double kFdStep = 1e-5;   // [m] / [rad]; truncation ~h^2, round-off ~1e-16/h
constexpr double kFdTol = 1e-6;    // entry tolerance * (1 + |column|_inf)
constexpr double kRelTarget = 1e-6;

SurfaceFactory cylinderFactory(double R) {
  return [R](int, double d) { return std::make_shared<const CylinderSurface>(R + d); };
}
SurfaceFactory sphereFactory(double R) {
  return [R](int, double d) { return std::make_shared<const SphereSurface>(R + d); };
}
NumericShootOptions tightShooting() {
  NumericShootOptions no;
  no.rel_tol = 1e-13;
  no.abs_tol = 1e-15;
  return no;
}
SurfaceFactory ellipsoidFactory(const Eigen::Vector3d& radii) {
  return [radii](int k, double d) {
    return std::make_shared<const EllipsoidSurface>(radii + d * Eigen::Vector3d::Unit(k), tightShooting());
  };
}
SurfaceFactory torusFactory(double R, double r) {
  return [R, r](int k, double d) {
    return std::make_shared<const TorusSurface>(R + (k == 0 ? d : 0.0), r + (k == 1 ? d : 0.0), tightShooting());
  };
}

Obstacle makeObstacle(std::shared_ptr<const Surface> s, const Eigen::Vector3d& c, const Eigen::Matrix3d& R,
                      const Eigen::Vector3d& hint, const char* name) {
  Obstacle o;
  o.surface = std::move(s);
  o.X_GS.linear() = R;
  o.X_GS.translation() = c;
  o.hint_G = hint;
  o.name = name;
  return o;
}

SensScene cylinderScene(std::mt19937& rng) {
  SensScene sc;
  sc.make = {cylinderFactory(0.5)};
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  sc.base.origin_G = Eigen::Vector3d(-2.0, 0.2, -0.3);
  sc.base.insertion_G = Eigen::Vector3d(1.8, 0.1, 0.5);
  sc.base.obstacles.push_back(makeObstacle(sc.make[0](0, 0.0), Eigen::Vector3d(0.05, -0.1, 0.1), R,
                                           Eigen::Vector3d(0, 1, 0), "cyl"));
  sc.coords = randomCoordinates(rng, 2, 1);
  sc.params = allParameters(1, true);
  return sc;
}

SensScene sphereScene(std::mt19937& rng) {
  SensScene sc;
  sc.make = {sphereFactory(0.4)};
  sc.base.origin_G = Eigen::Vector3d(-1.5, 0.1, 0.0);
  sc.base.insertion_G = Eigen::Vector3d(1.2, 0.2, 0.9);
  sc.base.obstacles.push_back(makeObstacle(sc.make[0](0, 0.0), Eigen::Vector3d(0.1, -0.05, 0.2),
                                           Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 1, 0.3), "sph"));
  sc.coords = randomCoordinates(rng, 2, 1);
  sc.params = allParameters(1, true);
  return sc;
}

SensScene chainScene(std::mt19937& rng) {
  SensScene sc;
  sc.make = {cylinderFactory(0.4), sphereFactory(0.35)};
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 0.3, 0).normalized()).toRotationMatrix();
  sc.base.origin_G = Eigen::Vector3d(-2.2, 0.0, 0.1);
  sc.base.insertion_G = Eigen::Vector3d(2.3, 0.1, 0.4);
  sc.base.obstacles.push_back(
      makeObstacle(sc.make[0](0, 0.0), Eigen::Vector3d(-0.8, -0.15, 0.0), R, Eigen::Vector3d(-0.8, 1, 0), "cyl"));
  sc.base.obstacles.push_back(makeObstacle(sc.make[1](0, 0.0), Eigen::Vector3d(0.8, 0.15, 0.2),
                                           Eigen::Matrix3d::Identity(), Eigen::Vector3d(0.8, -1, 0), "sph"));
  sc.coords = randomCoordinates(rng, 2, 2);
  sc.params = allParameters(2, true);
  return sc;
}

TEST(WrappingSensitivity, CylinderMatchesFiniteDifferences) {
  std::mt19937 rng(11);
  const SensScene sc = cylinderScene(rng);
  PathSensitivity s;
  const double worst = checkAgainstFd(sc, kFdStep, kFdTol, "cylinder", &s);
  EXPECT_EQ(s.active_contacts, 1);
  std::printf("cylinder: worst relative error %.2e over %zu parameters\n", worst, sc.params.size());
  EXPECT_LT(worst, kRelTarget);
}

TEST(WrappingSensitivity, SphereMatchesFiniteDifferences) {
  std::mt19937 rng(12);
  const SensScene sc = sphereScene(rng);
  PathSensitivity s;
  const double worst = checkAgainstFd(sc, kFdStep, kFdTol, "sphere", &s);
  EXPECT_EQ(s.active_contacts, 1);
  std::printf("sphere: worst relative error %.2e over %zu parameters\n", worst, sc.params.size());
  EXPECT_LT(worst, kRelTarget);
}

TEST(WrappingSensitivity, TwoObstacleChainMatchesFiniteDifferences) {
  std::mt19937 rng(13);
  const SensScene sc = chainScene(rng);
  PathSensitivity s;
  const double worst = checkAgainstFd(sc, kFdStep, kFdTol, "chain", &s);
  EXPECT_EQ(s.active_contacts, 2);
  std::printf("cylinder+sphere chain: worst relative error %.2e over %zu parameters\n", worst, sc.params.size());
  EXPECT_LT(worst, kRelTarget);
}

// d xi/d theta (forward solve, want_dxi): the contact points' total derivative
// dP/dtheta = dP/dxi dxi/dtheta + explicit move must match FD of re-solved P_G, Q_G.
TEST(WrappingSensitivity, NaturalVariationRatesMoveContactPoints) {
  std::mt19937 rng(18);
  const SensScene sc = chainScene(rng);
  WarmStart warm;
  ASSERT_EQ(solvePath(sc.base, warm, tightOptions()).status, SolveStatus::Converged);
  SensitivityOptions so;
  so.want_dxi = true;
  const PathSensitivity s = calcPathSensitivity(sc.base, warm, sc.coords, sc.params, so);
  ASSERT_EQ(s.dxi.rows(), 8);
  ASSERT_EQ(s.dxi.cols(), Eigen::Index(sc.params.size()));
  // Contact-point derivatives: dP/dxi from the NGV building blocks; the explicit
  // moves are re-derived here from the parameter definitions (pose/end points only).
  const auto Pgrad = [&](int p) {
    Eigen::VectorXd d(12);
    for (int k = 0; k < 2; ++k) {
      ngv::GeodesicState g;
      ngv::evalGeodesic(sc.base.obstacles[std::size_t(k)], warm.geodesics[std::size_t(k)], g);
      Eigen::Vector3d dP = g.dP.x * s.dxi.block<4, 1>(4 * k, p);
      Eigen::Vector3d dQ = g.dQ.x * s.dxi.block<4, 1>(4 * k, p);
      const PathParameter& par = sc.params[std::size_t(p)];
      if (par.obstacle == k && par.kind == ParameterKind::ObstacleTranslation) {
        dP += par.direction_G;
        dQ += par.direction_G;
      }
      const Eigen::Vector3d o = sc.base.obstacles[std::size_t(k)].X_GS.translation();
      if (par.obstacle == k && par.kind == ParameterKind::ObstacleRotation) {
        dP += par.direction_G.cross(g.P.x - o);
        dQ += par.direction_G.cross(g.Q.x - o);
      }
      d.segment<3>(6 * k) = dP;
      d.segment<3>(6 * k + 3) = dQ;
    }
    return d;
  };
  Eigen::MatrixXd A;
  std::vector<int> cols;
  for (int p = 0; p < int(sc.params.size()); ++p)
    if (sc.params[std::size_t(p)].kind != ParameterKind::Radius) cols.push_back(p);
  A.resize(12, Eigen::Index(cols.size()));
  for (std::size_t c = 0; c < cols.size(); ++c) A.col(Eigen::Index(c)) = Pgrad(cols[c]);
  const Residual f = [&](int c, double d) {
    WarmStart w = warm;
    const PathSolution r = solvePath(perturbed(sc, cols[std::size_t(c)], d), w, tightOptions());
    Eigen::VectorXd y(12);
    y << r.obstacles[0].P_G, r.obstacles[0].Q_G, r.obstacles[1].P_G, r.obstacles[1].Q_G;
    return y;
  };
  expectMatchesFiniteDifference(A, f, kFdStep, kFdTol, "contact points");
}

// Planar wrap over a cylinder (axis z, O and I in z = 0): L(R) = sqrt(a^2 - R^2) +
// sqrt(b^2 - R^2) + R (gamma - acos(R/a) - acos(R/b)), so dL/dR = the wrap angle;
// rotating the insertion about the axis gives moment arm |r| = R and dr/dR = sign(r).
TEST(WrappingSensitivity, PlanarCylinderClosedForms) {
  const double R = 0.5;
  PathProblem pb;
  pb.origin_G = Eigen::Vector3d(-2.0, 0.3, 0.0);
  pb.insertion_G = Eigen::Vector3d(1.5, 0.6, 0.0);
  pb.obstacles.push_back(makeObstacle(std::make_shared<const CylinderSurface>(R), Eigen::Vector3d::Zero(),
                                      Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 1, 0), "cyl"));
  WarmStart warm;
  const PathSolution sol = solvePath(pb, warm, tightOptions());
  ASSERT_EQ(sol.status, SolveStatus::Converged);
  CoordinateRates c;
  c.name = "about_axis";
  c.insertion.w = Eigen::Vector3d::UnitZ();
  c.obstacles.resize(1);
  const PathSensitivity s = calcPathSensitivity(pb, warm, {c}, {PathParameter::radius(0)});
  ASSERT_TRUE(s.ok);
  const double a = pb.origin_G.norm(), b = pb.insertion_G.norm();
  const double gamma = std::acos(pb.origin_G.normalized().dot(pb.insertion_G.normalized()));
  // The path goes over +y, between O's polar angle (171 deg) and I's (22 deg).
  const double wrap = gamma - std::acos(R / a) - std::acos(R / b);
  const double L = std::sqrt(a * a - R * R) + std::sqrt(b * b - R * R) + R * wrap;
  EXPECT_NEAR(s.length, L, 1e-12);
  EXPECT_NEAR(s.dlength[0], wrap, 1e-10);
  EXPECT_NEAR(std::abs(s.moment_arm[0]), R, 1e-12);
  EXPECT_NEAR(s.dmoment_arm(0, 0), s.moment_arm[0] > 0 ? 1.0 : -1.0, 1e-9);
}

// Numeric surfaces: pose and end-point parameters are rigid moves (exact for any
// shape); size parameters use the shoot-level central difference.
TEST(WrappingSensitivity, EllipsoidPoseAndAxesMatchFiniteDifferences) {
  std::mt19937 rng(14);
  SensScene sc;
  const Eigen::Vector3d radii(0.6, 0.4, 0.5);
  sc.make = {ellipsoidFactory(radii)};
  sc.base.origin_G = Eigen::Vector3d(-1.6, 0.1, 0.1);
  sc.base.insertion_G = Eigen::Vector3d(1.5, 0.15, 0.6);
  sc.base.obstacles.push_back(makeObstacle(sc.make[0](0, 0.0), Eigen::Vector3d(0, -0.05, 0.1),
                                           Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                                           Eigen::Vector3d(0, 1, 0), "ell"));
  sc.coords = randomCoordinates(rng, 2, 1);
  sc.params = allParameters(1, false);
  for (int k = 0; k < 3; ++k) sc.params.push_back(PathParameter::dimension(0, k));
  const double worst = checkAgainstFd(sc, 1e-4, 1e-5, "ellipsoid");
  std::printf("ellipsoid (numeric geodesics), pose + end points + semi-axes: worst relative error %.2e\n", worst);
  EXPECT_LT(worst, 1e-5);
}

// With the default shooting tolerance (rel_tol 1e-10, what the engine uses) the
// semi-analytic size columns (shoot-level central difference, step 1e-5 x size)
// are compared with the tight-tolerance result validated above: the shooting
// error is smooth in the size, so little is lost.
TEST(WrappingSensitivity, EllipsoidAxesAtDefaultShootingTolerance) {
  std::mt19937 rng(14);
  const Eigen::Vector3d radii(0.6, 0.4, 0.5);
  auto build = [&](const NumericShootOptions& no) {
    PathProblem pb;
    pb.origin_G = Eigen::Vector3d(-1.6, 0.1, 0.1);
    pb.insertion_G = Eigen::Vector3d(1.5, 0.15, 0.6);
    pb.obstacles.push_back(makeObstacle(std::make_shared<const EllipsoidSurface>(radii, no), Eigen::Vector3d(0, -0.05, 0.1),
                                        Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                                        Eigen::Vector3d(0, 1, 0), "ell"));
    return pb;
  };
  const std::vector<CoordinateRates> coords = randomCoordinates(rng, 2, 1);
  std::vector<PathParameter> params;
  for (int k = 0; k < 3; ++k) params.push_back(PathParameter::dimension(0, k));
  Eigen::MatrixXd D[2];
  for (int t = 0; t < 2; ++t) {
    const PathProblem pb = build(t == 0 ? tightShooting() : NumericShootOptions{});
    WarmStart w;
    ASSERT_EQ(solvePath(pb, w, tightOptions()).status, SolveStatus::Converged);
    const PathSensitivity s = calcPathSensitivity(pb, w, coords, params);
    D[t].resize(3, 3);
    D[t] << s.dlength, s.dmoment_arm;
  }
  const double rel = (D[1] - D[0]).lpNorm<Eigen::Infinity>() / D[0].lpNorm<Eigen::Infinity>();
  std::printf("ellipsoid semi-axis columns at default shooting tolerance: relative error %.2e\n", rel);
  EXPECT_LT(rel, 1e-6);  // measured 2.1e-8 when written
}

TEST(WrappingSensitivity, TorusPoseAndRadiiMatchFiniteDifferences) {
  std::mt19937 rng(17);
  SensScene sc;
  sc.make = {torusFactory(0.6, 0.2)};
  // The path crosses the tube of a torus lying in the x-z plane (axis y).
  sc.base.origin_G = Eigen::Vector3d(0.6, -1.2, -0.1);
  sc.base.insertion_G = Eigen::Vector3d(0.55, 1.1, 0.3);
  sc.base.obstacles.push_back(makeObstacle(sc.make[0](0, 0.0), Eigen::Vector3d(0, 0, 0.15),
                                           Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix(),
                                           Eigen::Vector3d(0.9, 0, 0.1), "torus"));
  sc.coords = randomCoordinates(rng, 2, 1);
  sc.params = allParameters(1, false);
  for (int k = 0; k < 2; ++k) sc.params.push_back(PathParameter::dimension(0, k));
  PathSensitivity s;
  const double worst = checkAgainstFd(sc, 1e-4, 1e-5, "torus", &s);
  EXPECT_EQ(s.active_contacts, 1);
  std::printf("torus (numeric geodesics), pose + end points + radii: worst relative error %.2e\n", worst);
  EXPECT_LT(worst, 1e-5);
}

// Lift-off: move the insertion so that the cylinder contact shrinks to zero and
// releases. With contact, derivatives stay finite and FD-exact down to a tiny wrap;
// past lift-off every obstacle column is exactly zero (the derivative jumps).
TEST(WrappingSensitivity, NearLiftOff) {
  const double R = 0.5;
  auto make = [&](double y_ins) {
    PathProblem pb;
    pb.origin_G = Eigen::Vector3d(-2.0, 0.3, 0.0);
    pb.insertion_G = Eigen::Vector3d(2.0, y_ins, 0.2);
    pb.obstacles.push_back(makeObstacle(std::make_shared<const CylinderSurface>(R), Eigen::Vector3d::Zero(),
                                        Eigen::Matrix3d::Identity(), Eigen::Vector3d(0, 1, 0), "cyl"));
    return pb;
  };
  std::mt19937 rng(15);
  const std::vector<CoordinateRates> coords = randomCoordinates(rng, 2, 1);
  const std::vector<PathParameter> params = allParameters(1, true);
  // Lift-off where the straight line O-I is tangent: find it by bisection on y_ins.
  double lo = 0.0, hi = 1.5;  // lo: wraps, hi: free
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (lo + hi);
    WarmStart w;
    solvePath(make(mid), w, tightOptions());
    (w.in_contact[0] ? lo : hi) = mid;
  }
  const double y_star = 0.5 * (lo + hi);
  double last_dr_dR = 0;
  WarmStart warm;
  for (double off : {-1e-1, -1e-2, -1e-3, -1e-4, 1e-4, 1e-2}) {
    const PathProblem pb = make(y_star + off);
    const PathSolution sol = solvePath(pb, warm, tightOptions());
    ASSERT_NE(sol.status, SolveStatus::Failed);
    const PathSensitivity s = calcPathSensitivity(pb, warm, coords, params);
    EXPECT_TRUE(s.dlength.allFinite() && s.dmoment_arm.allFinite() && s.moment_arm.allFinite());
    const bool contact = warm.in_contact[0];
    EXPECT_EQ(contact, off < 0) << off;
    if (contact) {
      EXPECT_TRUE(s.ok) << s.message;
      last_dr_dR = s.dmoment_arm(0, 12);
      std::printf("lift-off %+.0e: wrap length %.3e, dr0/dR = %+.6f\n", off, sol.obstacles[0].geodesic_length,
                  last_dr_dR);
    } else {
      for (int p = 6; p < 13; ++p) EXPECT_EQ(s.dmoment_arm.col(p).norm(), 0.0) << p;
      std::printf("lift-off %+.0e: free, dr0/dR = 0 (jump from %+.6f)\n", off, last_dr_dR);
    }
  }
  // FD-exact just before lift-off (step well below the distance to the boundary).
  SensScene sc;
  sc.base = make(y_star - 1e-3);
  sc.make = {cylinderFactory(R)};
  sc.coords = coords;
  sc.params = params;
  const double worst = checkAgainstFd(sc, 1e-7, 1e-5, "near lift-off");
  std::printf("near lift-off (1e-3 before): worst relative error %.2e\n", worst);
  EXPECT_LT(worst, 1e-4);
}

TEST(WrappingSensitivity, BadInputThrows) {
  std::mt19937 rng(16);
  const SensScene sc = cylinderScene(rng);
  WarmStart warm;
  EXPECT_THROW(calcPathSensitivity(sc.base, warm, sc.coords, sc.params), wrapping::WrappingError);  // unsolved
  solvePath(sc.base, warm);
  std::vector<CoordinateRates> bad = sc.coords;
  bad[0].obstacles.clear();
  EXPECT_THROW(calcPathSensitivity(sc.base, warm, bad, sc.params), wrapping::WrappingError);
  EXPECT_THROW(calcPathSensitivity(sc.base, warm, sc.coords, {PathParameter::radius(3)}), wrapping::WrappingError);
  PathProblem ell = sc.base;
  ell.obstacles[0].surface = std::make_shared<const EllipsoidSurface>(Eigen::Vector3d(0.5, 0.5, 0.6));
  try {
    calcPathSensitivity(ell, warm, sc.coords, {PathParameter::radius(0, "r_ell")});
    ADD_FAILURE() << "no throw";
  } catch (const wrapping::WrappingError& e) {
    EXPECT_NE(std::string(e.what()).find("r_ell"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ellipsoid"), std::string::npos) << e.what();
  }
  EXPECT_THROW(calcPathSensitivity(ell, warm, sc.coords, {PathParameter::dimension(0, 3)}), wrapping::WrappingError);
  EXPECT_THROW(calcPathSensitivity(sc.base, warm, sc.coords, {PathParameter::dimension(0, 1)}), wrapping::WrappingError);
}

}  // namespace
}  // namespace sinew::wrapping::testing
