// Wrapping pendulums: energy conservation, dissipation with damping,
// continuity of the cable force through lift-off / touch-down, and the warm
// start surviving trial (rejected) evaluations.
#include <gtest/gtest.h>

#include "sim_fixtures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using namespace sinew;

const char* kCylinder = R"("shape": "cylinder", "radius": 0.1)";
const char* kSphere = R"("shape": "sphere", "radius": 0.1)";

struct Trace {
  std::vector<double> t, E, T;
  std::vector<int> contact;
  forward::SimRunStats stats;
};

Trace run(const std::string& text) {
  forward::SceneSystem sys(test::sceneFrom(text));
  Trace tr;
  tr.stats = forward::runScene(sys, sys.initialState(), [&](const SimTK::State& s) {
    const forward::CableReading r = sys.readCable(0, s);
    tr.t.push_back(s.getTime());
    tr.E.push_back(sys.totalEnergy(s));
    tr.T.push_back(r.tension);
    tr.contact.push_back(r.in_contact.at(0) ? 1 : 0);
  });
  return tr;
}

double relativeDrift(const Trace& tr) {
  double d = 0;
  for (double e : tr.E) d = std::max(d, std::abs(e - tr.E.front()));
  return d / std::abs(tr.E.front());
}

// Conservative: kinetic + gravity + (1/2) k (L - L0)^2 stays constant to the
// integrator's accuracy over 10 s. Measured at accuracy 1e-8: see docs/simulate.md.
void expectConserved(const char* shape, const char* label) {
  const Trace tr = run(test::pendulumScene(shape, 0.0, 10.0, 1e-8));
  ASSERT_EQ(tr.t.size(), 1001u);
  EXPECT_NEAR(tr.t.back(), 10.0, 1e-12);
  const double drift = relativeDrift(tr);
  std::printf("[%s] E0 = %.6f J, relative drift over 10 s = %.3e, steps %d (attempted %d, error-test failures %d)\n",
              label, tr.E.front(), drift, tr.stats.steps_taken, tr.stats.steps_attempted,
              tr.stats.error_test_failures);
  EXPECT_LT(drift, 1e-6);
  // The cable really worked: tension stayed positive and varied.
  const auto [tmin, tmax] = std::minmax_element(tr.T.begin(), tr.T.end());
  EXPECT_GE(*tmin, 0.0);
  EXPECT_GT(*tmax, 5.0);
  EXPECT_GT(*tmax - *tmin, 0.5);
  EXPECT_EQ(tr.stats.wrap.failures, 0);
}

TEST(SimulatePendulum, CylinderConservesEnergy) { expectConserved(kCylinder, "cylinder"); }
TEST(SimulatePendulum, SphereConservesEnergy) { expectConserved(kSphere, "sphere"); }

// A looser accuracy must show a larger drift (the check is not vacuous).
TEST(SimulatePendulum, DriftFollowsAccuracy) {
  const double loose = relativeDrift(run(test::pendulumScene(kSphere, 0.0, 10.0, 1e-3)));
  const double tight = relativeDrift(run(test::pendulumScene(kSphere, 0.0, 10.0, 1e-8)));
  std::printf("drift 10 s (sphere): accuracy 1e-3 -> %.3e, 1e-8 -> %.3e\n", loose, tight);
  EXPECT_GT(loose, 3 * tight);
}

void expectDissipates(const char* shape) {
  const Trace tr = run(test::pendulumScene(shape, 2.0, 5.0, 1e-8));
  int increases = 0;
  for (std::size_t i = 1; i < tr.E.size(); ++i)
    if (tr.E[i] > tr.E[i - 1] + 1e-9 * std::abs(tr.E[0])) ++increases;
  EXPECT_EQ(increases, 0);
  EXPECT_LT(tr.E.back(), tr.E.front() - 1e-3);  // it dissipated something real (2.7 mJ measured, cylinder)
}

TEST(SimulatePendulum, CylinderDampedEnergyDecreases) { expectDissipates(kCylinder); }
TEST(SimulatePendulum, SphereDampedEnergyDecreases) { expectDissipates(kSphere); }

// The swinging mass makes the cable touch down on the cylinder and lift off again. The tension has no jump at the contact changes: the change
// across an event interval is no larger than the changes around it.
TEST(SimulatePendulum, LiftOffKeepsTensionContinuous) {
  const Trace tr = run(test::liftOffScene(0.001));
  int events = 0;
  double worst_ratio = 0;
  for (std::size_t i = 1; i + 1 < tr.T.size(); ++i) {
    if (tr.contact[i] == tr.contact[i - 1]) continue;
    ++events;
    const double jump = std::abs(tr.T[i] - tr.T[i - 1]);
    double around = 0;
    for (std::size_t k = (i >= 6 ? i - 5 : 1); k <= std::min(tr.T.size() - 1, i + 5); ++k)
      if (k != i) around = std::max(around, std::abs(tr.T[k] - tr.T[k - 1]));
    worst_ratio = std::max(worst_ratio, jump / std::max(around, 1e-9));
    EXPECT_LE(jump, 2.0 * around + 1e-6) << "at t = " << tr.t[i];
  }
  std::printf("contact events: %d, worst jump / neighbouring change = %.3f\n", events, worst_ratio);
  EXPECT_GE(events, 2);
}

// Trial states (RK stages, rejected steps) must not change later solves: the
// force at a state is the same whether or not a far-off trial state was
// evaluated in between.
TEST(SimulatePendulum, TrialEvaluationsDoNotCorruptWarmStart) {
  const std::string text = test::pendulumScene(kCylinder, 0.0, 1.0, 1e-8);
  forward::SceneSystem a(test::sceneFrom(text)), b(test::sceneFrom(text));
  SimTK::State sa = a.initialState(), sb = b.initialState();
  auto moveMass = [](forward::SceneSystem& sys, SimTK::State& s, double dx, double dy) {
    SimTK::Vector q = s.getQ();
    q[0] += dx;
    q[1] += dy;
    s.updQ() = q;
    sys.system().realize(s, SimTK::Stage::Velocity);
  };
  // System b sees a wild trial state first (mass swung far over the obstacle).
  SimTK::State trial = sb;
  moveMass(b, trial, 0.5, 0.6);
  const double L_trial = b.readCable(0, trial).length;
  moveMass(a, sa, 0.01, 0.005);
  moveMass(b, sb, 0.01, 0.005);
  const forward::CableReading ra = a.readCable(0, sa), rb = b.readCable(0, sb);
  EXPECT_GT(std::abs(L_trial - ra.length), 0.01);  // the trial was really different
  EXPECT_EQ(ra.length, rb.length);
  EXPECT_EQ(ra.tension, rb.tension);
  a.system().realize(sa, SimTK::Stage::Acceleration);
  b.system().realize(sb, SimTK::Stage::Acceleration);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(sa.getUDot()[i], sb.getUDot()[i]);
}

// Tension = k (L - L0) acts on the mass along the last straight segment: the
// acceleration of the mass matches the cable force and gravity.
TEST(SimulatePendulum, CableForceOnMass) {
  forward::SceneSystem sys(test::sceneFrom(test::pendulumScene(kCylinder, 0.0, 1.0, 1e-8, "[0, 0, 0]")));
  SimTK::State s = sys.initialState();
  sys.system().realize(s, SimTK::Stage::Acceleration);
  const forward::CableReading r = sys.readCable(0, s);
  const nlohmann::json g = sys.cableGeometry(0, s);
  const auto& last = g.at("segments").back();
  Eigen::Vector3d A(last[0][0], last[0][1], last[0][2]), B(last[1][0], last[1][1], last[1][2]);
  const Eigen::Vector3d e = (B - A).normalized();
  const Eigen::Vector3d a_expected = -r.tension * e + Eigen::Vector3d(0, -9.81, 0);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.getUDot()[i], a_expected[i], 1e-9 * (1 + r.tension));
  EXPECT_NEAR(r.tension, 400 * (r.length - 0.95), 1e-12);
  EXPECT_EQ(g.at("geodesics").size(), 1u);
}

}  // namespace
