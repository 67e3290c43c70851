// solvePath against closed forms, Eq. (81) against a finite difference, Newton's
// quadratic convergence, lift-off / touch-down continuity, multi-obstacle paths,
// shortest-path recovery and failure handling.
#include "test_scenes.hpp"

#include <sinew/wrapping/path.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

namespace sinew::wrapping {
namespace {

constexpr double kLengthTol = 1e-10;  // closed-form lengths to 1e-10

// Single cylinder: closed form via the planar belt (unrolled helix).
double cylinderExact(const Eigen::Vector3d& O_S, const Eigen::Vector3d& I_S, double R, int sigma) {
  const double Lxy = testing::beltLength(O_S.head<2>(), I_S.head<2>(), {{Eigen::Vector2d::Zero(), R, sigma}});
  return std::hypot(Lxy, I_S.z() - O_S.z());
}

TEST(NgvSolve, SingleCylinderClosedFormBothSides) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int solved = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const double R = 0.2 + u(rng);
    const double a = 2 * M_PI * u(rng);
    const double b = a + M_PI + 0.6 * (u(rng) - 0.5);  // I roughly opposite O: line penetrates
    const double rO = R * (1.3 + 2 * u(rng)), rI = R * (1.3 + 2 * u(rng));
    const Eigen::Vector3d O_S(rO * std::cos(a), rO * std::sin(a), 2 * (u(rng) - 0.5));
    const Eigen::Vector3d I_S(rI * std::cos(b), rI * std::sin(b), 2 * (u(rng) - 0.5));
    double lambda = 0;
    CylinderSurface cyl(R);
    if (cyl.minDistanceOnSegment(O_S, I_S, lambda) > -1e-3 * R) continue;  // need penetration
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = testing::randomRotation(rng);
    X.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    for (int sigma : {+1, -1}) {
      // Hints on either side of the chord O-I (in S), at the chord's midpoint.
      const Eigen::Vector2d chord = (I_S - O_S).head<2>().normalized();
      const Eigen::Vector2d mid = 0.5 * (I_S + O_S).head<2>();
      PathProblem pb;
      pb.origin_G = X * O_S;
      pb.insertion_G = X * I_S;
      Obstacle o;
      o.surface = std::make_shared<CylinderSurface>(R);
      o.X_GS = X;
      const Eigen::Vector2d side(-chord.y(), chord.x());
      const Eigen::Vector3d h1((mid + 2 * R * side).x(), (mid + 2 * R * side).y(), 0);
      const Eigen::Vector3d h2((mid - 2 * R * side).x(), (mid - 2 * R * side).y(), 0);
      const double exact = cylinderExact(O_S, I_S, R, sigma);
      // A hint on the chord's left puts the path left of the axis: the axis is on
      // the path's right, it wraps clockwise (sigma = -1).
      o.hint_G = X * (sigma < 0 ? h1 : h2);
      pb.obstacles = {o};
      WarmStart ws;
      const PathSolution s = solvePath(pb, ws, {});
      ASSERT_EQ(s.status, SolveStatus::Converged) << s.message;
      ASSERT_TRUE(s.obstacles[0].in_contact);
      EXPECT_LT(s.path_error, 1e-10);
      EXPECT_GT(s.obstacles[0].geodesic_length, 0);
      EXPECT_NEAR(s.length, exact, kLengthTol) << "trial " << trial << " sigma " << sigma;
      ++solved;
    }
  }
  EXPECT_GT(solved, 20);
}

TEST(NgvSolve, SingleCylinderHintSelectsSideAndNoHintFollowsLine) {
  // O and I symmetric about the x axis on the -x/+x sides, line passing at y = +0.2:
  // with no hint the path goes over +y (the side the line passes), with a hint at
  // -y it goes under.
  const double R = 1.0;
  const Eigen::Vector3d O(-3, 0.2, -0.5), I(3, 0.2, 0.7);
  PathProblem pb;
  pb.origin_G = O;
  pb.insertion_G = I;
  Obstacle o;
  o.surface = std::make_shared<CylinderSurface>(R);
  pb.obstacles = {o};
  WarmStart w1;
  const PathSolution s1 = solvePath(pb, w1, {});
  ASSERT_EQ(s1.status, SolveStatus::Converged);
  EXPECT_GT(s1.obstacles[0].P_G.y(), 0);
  EXPECT_NEAR(s1.length, cylinderExact(O, I, R, -1), kLengthTol);  // over +y: clockwise
  pb.obstacles[0].hint_G = Eigen::Vector3d(0, -2, 0);
  WarmStart w2;
  const PathSolution s2 = solvePath(pb, w2, {});
  ASSERT_EQ(s2.status, SolveStatus::Converged);
  EXPECT_LT(s2.obstacles[0].P_G.y(), 0);
  EXPECT_NEAR(s2.length, cylinderExact(O, I, R, +1), kLengthTol);
  EXPECT_GT(s2.length, s1.length);
}

TEST(NgvSolve, SingleSphereClosedForm) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> u(0, 1);
  int solved = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const double R = 0.2 + u(rng);
    const Eigen::Vector3d dO = testing::randomUnit(rng);
    Eigen::Vector3d dI = (-dO + 0.5 * testing::randomUnit(rng)).normalized();
    const double rO = R * (1.2 + 2 * u(rng)), rI = R * (1.2 + 2 * u(rng));
    const Eigen::Vector3d O_S = rO * dO, I_S = rI * dI;
    double lambda = 0;
    SphereSurface sph(R);
    if (sph.minDistanceOnSegment(O_S, I_S, lambda) > -1e-3 * R) continue;
    // Planar problem in the plane of O, I and the centre (Scholz2015 Sec. 6.1 style).
    const double phi = std::acos(std::clamp(dO.dot(dI), -1.0, 1.0));
    const double exact = std::sqrt(rO * rO - R * R) + std::sqrt(rI * rI - R * R) +
                         R * (phi - std::acos(R / rO) - std::acos(R / rI));
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = testing::randomRotation(rng);
    X.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    PathProblem pb;
    pb.origin_G = X * O_S;
    pb.insertion_G = X * I_S;
    Obstacle o;
    o.surface = std::make_shared<SphereSurface>(R);
    o.X_GS = X;
    pb.obstacles = {o};
    WarmStart ws;
    const PathSolution s = solvePath(pb, ws, {});
    ASSERT_EQ(s.status, SolveStatus::Converged) << s.message;
    EXPECT_NEAR(s.length, exact, kLengthTol) << "trial " << trial;
    // Contact points lie in the plane of O, I and the centre.
    const Eigen::Vector3d n = (X.linear() * O_S.cross(I_S)).normalized();
    EXPECT_NEAR(n.dot(s.obstacles[0].P_G - X.translation()), 0, 1e-9);
    ++solved;
  }
  EXPECT_GT(solved, 20);
}

TEST(NgvSolve, SphereLongWayRoundIsRejectedAsNotShortest) {
  // Hint on the far side: the long great-circle path is stationary (eps = 0) but
  // not shortest; the check finds the conjugate point and recovers the short side.
  const double R = 1.0;
  PathProblem pb;
  pb.origin_G = Eigen::Vector3d(-3, 0.3, 0);
  pb.insertion_G = Eigen::Vector3d(3, 0.3, 0);
  Obstacle o;
  o.surface = std::make_shared<SphereSurface>(R);
  o.hint_G = Eigen::Vector3d(0, -2, 0);
  pb.obstacles = {o};
  const double rO = pb.origin_G.norm();
  const double phi = std::acos(pb.origin_G.dot(pb.insertion_G) / (rO * rO));
  const double t = std::sqrt(rO * rO - R * R), beta = std::acos(R / rO);
  const double shortL = 2 * t + R * (phi - 2 * beta), longL = 2 * t + R * (2 * M_PI - phi - 2 * beta);

  SolverOptions no_check;
  no_check.check_shortest = false;
  WarmStart w0;
  const PathSolution s0 = solvePath(pb, w0, no_check);
  ASSERT_EQ(s0.status, SolveStatus::Converged);
  EXPECT_NEAR(s0.length, longL, kLengthTol);  // the stationary long way

  WarmStart w1;
  const PathSolution s1 = solvePath(pb, w1, {});
  ASSERT_EQ(s1.status, SolveStatus::Converged);
  EXPECT_NEAR(s1.length, shortL, kLengthTol);
  EXPECT_NE(s1.message.find("conjugate"), std::string::npos) << s1.message;
}

TEST(NgvSolve, WeavingCylindersConvergeToUnrolledLength) {
  for (int N : {1, 2, 5, 10, 30, 100, 300}) {
    const PathProblem pb = testing::weavingCylinders(N);
    WarmStart ws;
    const PathSolution s = solvePath(pb, ws, {});
    ASSERT_EQ(s.status, SolveStatus::Converged) << "N=" << N << " " << s.message;
    for (const auto& o : s.obstacles) EXPECT_TRUE(o.in_contact);
    EXPECT_NEAR(s.length, testing::weavingExactLength(pb), 1e-9 * N) << "N=" << N;
    std::printf("weaving N=%d: cold iterations %d, |eps| %.2e\n", N, s.iterations, s.path_error);
  }
}

TEST(NgvSolve, MixedChainOfTenObstaclesConverges) {
  // Alternating spheres and tilted cylinders along a zig-zag.
  PathProblem pb;
  pb.origin_G = Eigen::Vector3d(-2, 0, 0);
  pb.insertion_G = Eigen::Vector3d(20, 0.5, 0.3);
  for (int i = 0; i < 10; ++i) {
    Obstacle o;
    if (i % 2 == 0) {
      o.surface = std::make_shared<SphereSurface>(0.6);
    } else {
      o.surface = std::make_shared<CylinderSurface>(0.5);
      o.X_GS.linear() = Eigen::AngleAxisd(0.3 * i, Eigen::Vector3d::UnitX()).toRotationMatrix();
    }
    o.X_GS.translation() = Eigen::Vector3d(2.0 * i, i % 2 == 0 ? -0.3 : 0.3, 0.1 * i);
    o.hint_G = o.X_GS.translation() + Eigen::Vector3d(0, i % 2 == 0 ? 1.0 : -1.0, 0);
    pb.obstacles.push_back(o);
  }
  WarmStart ws;
  const PathSolution s = solvePath(pb, ws, {});
  ASSERT_EQ(s.status, SolveStatus::Converged) << s.message;
  EXPECT_LT(s.path_error, 1e-10);
  int active = 0;
  for (const auto& o : s.obstacles) active += o.in_contact;
  EXPECT_GE(active, 5);
  // Length = segments + geodesics, and every contact pair is consistent.
  double L = 0;
  for (double l : s.segment_lengths) L += l;
  for (const auto& o : s.obstacles) L += o.geodesic_length;
  EXPECT_NEAR(L, s.length, 1e-12);
  EXPECT_EQ(s.points_G.size(), 2 * std::size_t(active) + 2);
  // No inactive obstacle is penetrated by the final path.
  for (std::size_t k = 0; k + 1 < s.points_G.size(); k += 2)
    for (const auto& o : pb.obstacles) {
      double lam = 0;
      const Eigen::Isometry3d X_SG = o.X_GS.inverse();
      EXPECT_GT(o.surface->minDistanceOnSegment(X_SG * s.points_G[k], X_SG * s.points_G[k + 1], lam), -1e-9);
    }
}

// Scene moving with constant velocities; pose at time t.
struct MovingScene {
  PathProblem base;
  PathProblem at(double t) const {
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
};

MovingScene movingTwoObstacleScene() {
  MovingScene m;
  PathProblem& pb = m.base;
  pb.origin_G = Eigen::Vector3d(-2, 0.1, 0.2);
  pb.insertion_G = Eigen::Vector3d(4, -0.1, 0.5);
  pb.v_origin_G = Eigen::Vector3d(0.3, -0.2, 0.5);
  pb.v_insertion_G = Eigen::Vector3d(-0.4, 0.7, 0.1);
  Obstacle c;
  c.surface = std::make_shared<CylinderSurface>(0.5);
  c.X_GS.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  c.v_GS = Eigen::Vector3d(0.1, 0.3, -0.2);
  c.w_GS = Eigen::Vector3d(0.5, -0.3, 0.8);
  c.hint_G = Eigen::Vector3d(0, 1, 0);
  Obstacle s;
  s.surface = std::make_shared<SphereSurface>(0.6);
  s.X_GS.translation() = Eigen::Vector3d(2, 0, 0);
  s.v_GS = Eigen::Vector3d(-0.2, 0.1, 0.4);
  s.w_GS = Eigen::Vector3d(1.0, 0.2, -0.5);
  s.hint_G = Eigen::Vector3d(2, -1, 0);
  pb.obstacles = {c, s};
  return m;
}

TEST(NgvSolve, RateOfLengthChangeMatchesFiniteDifference) {
  const MovingScene scene = movingTwoObstacleScene();
  SolverOptions opt;
  opt.tolerance = 1e-13;
  WarmStart w0;
  const PathSolution s0 = solvePath(scene.at(0), w0, opt);
  ASSERT_EQ(s0.status, SolveStatus::Converged) << s0.message;
  ASSERT_TRUE(s0.obstacles[0].in_contact && s0.obstacles[1].in_contact);
  const double h = 1e-5;
  WarmStart wp = w0, wm = w0;
  const PathSolution sp = solvePath(scene.at(h), wp, opt), sm = solvePath(scene.at(-h), wm, opt);
  ASSERT_EQ(sp.status, SolveStatus::Converged);
  ASSERT_EQ(sm.status, SolveStatus::Converged);
  const double fd = (sp.length - sm.length) / (2 * h);
  std::printf("Ldot: Eq. 81 %.12f, central difference %.12f\n", s0.length_dot, fd);
  EXPECT_GT(std::abs(s0.length_dot), 0.1);
  EXPECT_NEAR(s0.length_dot, fd, 1e-7 * std::abs(fd));
}

TEST(NgvSolve, BothEndsOnOneRigidBodyGiveZeroRate) {
  // Physical invariant: moving O, I and all obstacles as one rigid body leaves L unchanged.
  MovingScene scene = movingTwoObstacleScene();
  const Eigen::Vector3d v0(0.3, -0.5, 0.2), w(0.4, 0.9, -0.6);  // rigid motion about G's origin
  PathProblem& pb = scene.base;
  pb.v_origin_G = v0 + w.cross(pb.origin_G);
  pb.v_insertion_G = v0 + w.cross(pb.insertion_G);
  for (auto& o : pb.obstacles) {
    o.v_GS = v0 + w.cross(o.X_GS.translation());
    o.w_GS = w;
  }
  WarmStart ws;
  const PathSolution s = solvePath(pb, ws, {});
  ASSERT_EQ(s.status, SolveStatus::Converged);
  EXPECT_NEAR(s.length_dot, 0.0, 1e-12);
}

TEST(NgvSolve, NewtonConvergesQuadratically) {
  const PathProblem pb = testing::weavingCylinders(6);
  WarmStart ws;
  ASSERT_EQ(solvePath(pb, ws, {}).status, SolveStatus::Converged);
  // Perturb the converged geodesics and iterate one Newton step per call.
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1);
  for (std::size_t i = 0; i < pb.obstacles.size(); ++i)
    pb.obstacles[i].surface->applyCorrection(ws.geodesics[i],
                                             Eigen::Vector4d(n(rng), n(rng), n(rng), n(rng)) * 2e-2);
  SolverOptions opt;
  opt.max_warm_iterations = 1;
  opt.tolerance = 0;
  opt.contact_changes = false;
  opt.check_shortest = false;
  std::vector<double> e;
  for (int k = 0; k < 6; ++k) e.push_back(solvePath(pb, ws, opt).path_error);
  std::printf("Newton |eps| sequence:");
  for (double x : e) std::printf(" %.3e", x);
  std::printf("\n");
  ASSERT_GT(e[0], 1e-6);
  int checked = 0;
  for (std::size_t k = 0; k + 1 < e.size(); ++k) {
    if (e[k] < 1e-7 || e[k] > 1e-2) continue;  // quadratic regime above round-off
    EXPECT_LT(e[k + 1], 50 * e[k] * e[k]) << "step " << k;
    EXPECT_GT(std::log(e[k + 1]) / std::log(e[k]), 1.7) << "step " << k;
    ++checked;
  }
  EXPECT_GE(checked, 1);
  EXPECT_LT(e.back(), 1e-12);
}

TEST(NgvSolve, WarmStartedOneIterationPerStepTracksMotion) {
  // Scholz2015 Sec. 6: one Newton iteration per step keeps the path error small.
  PathProblem pb = testing::weavingCylinders(10);
  for (std::size_t i = 0; i < pb.obstacles.size(); ++i)
    pb.obstacles[i].X_GS.translation().y() = 0.1 * std::sin(0.7 * double(i));
  WarmStart ws;
  ASSERT_EQ(solvePath(pb, ws, {}).status, SolveStatus::Converged);
  SolverOptions opt;
  opt.max_warm_iterations = 1;
  double max_err = 0, max_len_err = 0;
  for (int step = 1; step <= 200; ++step) {
    const double t = 1e-3 * step;
    for (std::size_t i = 0; i < pb.obstacles.size(); ++i)
      pb.obstacles[i].X_GS.translation().y() = 0.1 * std::sin(2 * M_PI * t + 0.7 * double(i));
    const PathSolution s = solvePath(pb, ws, opt);
    ASSERT_NE(s.status, SolveStatus::Failed) << s.message;
    max_err = std::max(max_err, s.path_error);
    max_len_err = std::max(max_len_err, std::abs(s.length - testing::weavingExactLength(pb)));
  }
  std::printf("weaving N=10, 1 iteration/step: max |eps| %.2e, max length error %.2e\n", max_err, max_len_err);
  EXPECT_LT(max_err, 1e-6);
  EXPECT_LT(max_len_err, 1e-9);
}

TEST(NgvSolve, CylinderSweptThroughPathTouchesDownAndLiftsOffContinuously) {
  // Path O -> I along x; a cylinder (axis z) comes down from y = 1.5 to y = 0.2 and
  // goes back: touch-down and lift-off at y = R.
  const double R = 0.5;
  PathProblem pb;
  pb.origin_G = Eigen::Vector3d(-2, 0, 0);
  pb.insertion_G = Eigen::Vector3d(2, 0, 0.3);
  Obstacle o;
  o.surface = std::make_shared<CylinderSurface>(R);
  pb.obstacles = {o};
  const int steps = 600;
  const double T = 2.0, dt = T / steps;
  auto y = [&](double t) { return 0.85 + 0.65 * std::cos(M_PI * t); };  // 1.5 -> 0.2 -> 1.5
  auto ydot = [&](double t) { return -0.65 * M_PI * std::sin(M_PI * t); };
  WarmStart ws;
  SolverOptions opt;
  opt.max_warm_iterations = 2;
  double prevL = 0, prevLd = 0, maxLd = 0, max_dL = 0, max_dLd = 0, max_err = 0;
  int touch = 0, lift = 0;
  bool prev_contact = false;
  for (int k = 0; k <= steps; ++k) {
    const double t = k * dt;
    pb.obstacles[0].X_GS.translation() = Eigen::Vector3d(0, y(t), 0);
    pb.obstacles[0].v_GS = Eigen::Vector3d(0, ydot(t), 0);
    const PathSolution s = solvePath(pb, ws, opt);
    ASSERT_NE(s.status, SolveStatus::Failed) << s.message;
    ASSERT_TRUE(std::isfinite(s.length) && std::isfinite(s.length_dot));
    max_err = std::max(max_err, s.path_error);
    touch += s.obstacles[0].event == ContactEvent::TouchDown;
    lift += s.obstacles[0].event == ContactEvent::LiftOff;
    if (std::abs(y(t) - R) > 1e-6) {
      EXPECT_EQ(s.obstacles[0].in_contact, y(t) < R) << "t=" << t << " y=" << y(t);
    }
    if (k > 0) {
      max_dL = std::max(max_dL, std::abs(s.length - prevL));
      max_dLd = std::max(max_dLd, std::abs(s.length_dot - prevLd));
    }
    maxLd = std::max(maxLd, std::abs(s.length_dot));
    prevL = s.length;
    prevLd = s.length_dot;
    if (s.obstacles[0].in_contact != prev_contact) {
      std::printf("t=%.4f contact %d -> %d, L=%.9f Ldot=%.6f\n", t, prev_contact, s.obstacles[0].in_contact,
                  s.length, s.length_dot);
      prev_contact = s.obstacles[0].in_contact;
    }
  }
  EXPECT_EQ(touch, 1);
  EXPECT_EQ(lift, 1);
  // Continuity: no step changes L by more than the rate allows, and the rate has no jump.
  EXPECT_LT(max_dL, 1.05 * maxLd * dt + 1e-9);
  EXPECT_LT(max_dLd, 0.1 * maxLd);
  EXPECT_LT(max_err, 1e-8);
  EXPECT_GT(maxLd, 0.1);
}

TEST(NgvSolve, InvalidInputThrowsAndBadWarmStartNeverGivesNaN) {
  PathProblem pb;
  pb.origin_G = Eigen::Vector3d(0.1, 0, 0);  // inside the sphere
  pb.insertion_G = Eigen::Vector3d(3, 0, 0);
  Obstacle o;
  o.surface = std::make_shared<SphereSurface>(0.5);
  o.name = "humerus_head";
  pb.obstacles = {o};
  WarmStart ws;
  try {
    solvePath(pb, ws, {});
    ADD_FAILURE() << "expected wrapping::WrappingError";
  } catch (const wrapping::WrappingError& e) {
    EXPECT_NE(std::string(e.what()).find("humerus_head"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("origin"), std::string::npos) << e.what();
  }
  pb.origin_G = Eigen::Vector3d(-3, 0.1, 0);
  ws = WarmStart{};
  ws.valid = true;
  ws.in_contact = {true};
  ws.geodesics = {GeodesicParams{Eigen::Vector3d(NAN, 0, 0), Eigen::Vector3d(0, 1, 0), 0.3}};
  const PathSolution s = solvePath(pb, ws, {});
  EXPECT_EQ(s.status, SolveStatus::Failed);
  EXPECT_TRUE(std::isfinite(s.length));
  EXPECT_TRUE(std::isfinite(s.length_dot));
  EXPECT_FALSE(s.message.empty());
  // The next solve starts cold and succeeds.
  const PathSolution s2 = solvePath(pb, ws, {});
  EXPECT_EQ(s2.status, SolveStatus::Converged) << s2.message;
}

TEST(NgvSolve, WarmStartSurvivesResizedObstacles) {
  // Calibration resizes obstacles between solves: the kept start points then lie off
  // the new surfaces and must be put back on them (the sphere and cylinder radii each
  // change by up to 20 %); the warm solve must reach the cold solve's path.
  for (const bool sphere : {false, true}) {
    for (const double factor : {1.2, 0.8, 1.05}) {
      PathProblem pb;
      pb.origin_G = Eigen::Vector3d(-2.0, 0.3, 0.2);
      pb.insertion_G = Eigen::Vector3d(2.0, 0.1, -0.3);
      Obstacle o;
      o.X_GS = Eigen::Isometry3d::Identity();
      const auto make = [&](double R) -> std::shared_ptr<const Surface> {
        if (sphere) return std::make_shared<SphereSurface>(R);
        return std::make_shared<CylinderSurface>(R);
      };
      o.surface = make(0.5);
      o.hint_G = Eigen::Vector3d(0, 1, 0);
      pb.obstacles = {o};
      WarmStart warm;
      ASSERT_EQ(solvePath(pb, warm, {}).status, SolveStatus::Converged);
      pb.obstacles[0].surface = make(0.5 * factor);
      const PathSolution s = solvePath(pb, warm, {});
      WarmStart cold_ws;
      const PathSolution c = solvePath(pb, cold_ws, {});
      ASSERT_EQ(c.status, SolveStatus::Converged) << c.message;
      EXPECT_EQ(s.status, SolveStatus::Converged) << (sphere ? "sphere " : "cylinder ") << factor
                                                  << ": " << s.message;
      EXPECT_TRUE(s.obstacles[0].in_contact);
      EXPECT_NEAR(s.length, c.length, 1e-10) << (sphere ? "sphere " : "cylinder ") << factor;
    }
  }
}

}  // namespace
}  // namespace sinew::wrapping
