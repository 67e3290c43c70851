// Millard 2012 curves (quintic Bézier corners as OpenSim's
// SmoothSegmentedFunctionFactory builds them) and the rigid-tendon forces.
// Values at the points OpenSim documents, C¹ joins, derivatives against finite
// differences, the u(x) solve against dense sampling, the file's curve
// properties reaching the forces, and bad properties named.
#include "sinew/muscles/millard2012.hpp"

#include "sinew/models/errors.hpp"
#include "sinew/models/model.hpp"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "../common/finite_difference.hpp"

namespace m = sinew::muscles;
using sinew::testing::checkDerivative;

namespace {

constexpr double kCurveTol = 1e-12;  // the u solve reaches 1e-14 in x; y inherits it times |dy/dx| <= 30

// Every curve of the default muscle plus a non-default one (the Rajagopal
// model's active curve, a stiffer tendon, asymmetric force-velocity).
struct NamedCurve {
  std::string name;
  m::QuinticBezierCurve curve;
};
std::vector<NamedCurve> allCurves() {
  m::MillardCurveParams d;
  m::ActiveForceLengthCurveParams raj{0.25, 0.77, 1.9, 0.75, 0.0};
  m::ForceVelocityCurveParams fv{0.1, 0.3, 4.0, 0.05, 0.2, 1.6, 0.3, 0.7};
  m::FiberForceLengthCurveParams fpe{-0.05, 0.6, 0.5, 4.0, 0.3};
  m::TendonForceLengthCurveParams tdn{0.04, 40.0, 0.5, 0.8};
  return {{"default active", m::buildActiveForceLengthCurve(d.active_force_length)},
          {"default force-velocity", m::buildForceVelocityCurve(d.force_velocity)},
          {"default fiber", m::buildFiberForceLengthCurve(d.fiber_force_length)},
          {"default tendon", m::buildTendonForceLengthCurve(d.tendon_force_length)},
          {"Rajagopal active", m::buildActiveForceLengthCurve(raj)},
          {"custom force-velocity", m::buildForceVelocityCurve(fv)},
          {"custom fiber", m::buildFiberForceLengthCurve(fpe)},
          {"custom tendon", m::buildTendonForceLengthCurve(tdn)}};
}

// Rajagopal's addbrev_r (pennated, its file's active curve).
m::MillardParams addbrev() {
  m::MillardParams p;
  p.max_isometric_force = 625.82;
  p.optimal_fiber_length = 0.1047;
  p.tendon_slack_length = 0.0360;
  p.pennation_angle_at_optimal = 0.11478;
  p.curves.active_force_length = {0.25, 0.77, 1.9, 0.75, 0.0};
  return p;
}

}  // namespace

// ------------------------------------------------------------- documented values

TEST(Millard2012Curves, ActiveForceLengthAtItsKnots) {
  const m::ActiveForceLengthCurveParams p;  // OpenSim defaults
  const m::QuinticBezierCurve c = m::buildActiveForceLengthCurve(p);
  EXPECT_NEAR(c.value(1.0), 1.0, kCurveTol) << "f_L(1) = 1: the plateau";
  EXPECT_NEAR(c.derivative(1.0), 0.0, kCurveTol);
  EXPECT_NEAR(c.value(p.min_norm_active_fiber_length), p.minimum_value, kCurveTol);
  EXPECT_NEAR(c.value(p.max_norm_active_fiber_length), p.minimum_value, kCurveTol);
  EXPECT_DOUBLE_EQ(c.value(0.2), p.minimum_value) << "constant below the ascending limb";
  EXPECT_DOUBLE_EQ(c.value(2.5), p.minimum_value) << "constant beyond the descending limb";
  EXPECT_EQ(c.derivative(2.5), 0.0);
  for (double l = 0.3; l < 2.0; l += 0.01) {
    EXPECT_LE(c.value(l), 1.0 + kCurveTol) << "l = " << l;
    EXPECT_GE(c.value(l), p.minimum_value - kCurveTol) << "l = " << l;
  }
  // The shallow ascending limb has (near) its slope between transition and 0.95.
  const double mid = 0.5 * (p.transition_norm_fiber_length + 0.95);
  EXPECT_NEAR(c.derivative(mid), p.shallow_ascending_slope, 0.3 * p.shallow_ascending_slope);
  EXPECT_GT(c.value(0.6), c.value(0.5));
}

TEST(Millard2012Curves, ForceVelocityAtItsKnots) {
  const m::ForceVelocityCurveParams p;
  const m::QuinticBezierCurve c = m::buildForceVelocityCurve(p);
  EXPECT_NEAR(c.value(0.0), 1.0, kCurveTol) << "isometric";
  EXPECT_NEAR(c.derivative(0.0), p.isometric_slope, 1e-9);
  EXPECT_NEAR(c.value(-1.0), 0.0, kCurveTol) << "f_V(-1) = 0 at maximum shortening";
  EXPECT_NEAR(c.value(1.0), p.max_eccentric_velocity_force_multiplier, kCurveTol) << "eccentric limit";
  EXPECT_DOUBLE_EQ(c.value(-1.5), 0.0) << "slope 0 beyond v_max (concentric_slope_at_vmax)";
  EXPECT_DOUBLE_EQ(c.value(1.5), p.max_eccentric_velocity_force_multiplier);
  // Non-zero end slopes extrapolate linearly.
  m::ForceVelocityCurveParams q;
  q.concentric_slope_at_vmax = 0.1;
  q.eccentric_slope_at_vmax = 0.05;
  const m::QuinticBezierCurve cq = m::buildForceVelocityCurve(q);
  EXPECT_NEAR(cq.value(-1.2), -0.02, kCurveTol);
  EXPECT_NEAR(cq.value(1.2), q.max_eccentric_velocity_force_multiplier + 0.01, kCurveTol);
  for (double v = -0.99; v < 1; v += 0.01) EXPECT_GT(c.derivative(v), 0.0) << "monotone at v = " << v;
}

TEST(Millard2012Curves, PassiveFiberAndTendonAtTheirStrains) {
  const m::FiberForceLengthCurveParams f;
  const m::QuinticBezierCurve fpe = m::buildFiberForceLengthCurve(f);
  EXPECT_NEAR(fpe.value(1 + f.strain_at_zero_force), 0.0, kCurveTol);
  EXPECT_DOUBLE_EQ(fpe.value(0.8), 0.0);
  EXPECT_NEAR(fpe.value(1 + f.strain_at_one_norm_force), 1.0, kCurveTol);
  EXPECT_NEAR(fpe.derivative(1 + f.strain_at_one_norm_force), f.stiffness_at_one_norm_force, 1e-9);
  EXPECT_NEAR(fpe.value(2.0), 1 + f.stiffness_at_one_norm_force * (1.0 - f.strain_at_one_norm_force), 1e-12)
      << "linear beyond strain_at_one_norm_force";

  const m::TendonForceLengthCurveParams t;
  const m::QuinticBezierCurve fse = m::buildTendonForceLengthCurve(t);
  const double x_toe = 1 + t.strain_at_one_norm_force - (1 - t.norm_force_at_toe_end) / t.stiffness_at_one_norm_force;
  EXPECT_NEAR(fse.value(1.0), 0.0, kCurveTol);
  EXPECT_DOUBLE_EQ(fse.value(0.99), 0.0) << "slack tendon";
  EXPECT_NEAR(fse.value(x_toe), t.norm_force_at_toe_end, kCurveTol) << "norm_force_at_toe_end at the toe end";
  EXPECT_NEAR(fse.derivative(x_toe), t.stiffness_at_one_norm_force, 1e-9);
  EXPECT_NEAR(fse.value(1 + t.strain_at_one_norm_force), 1.0, kCurveTol) << "1 at strain_at_one_norm_force";
  EXPECT_NEAR(fse.derivative(1 + t.strain_at_one_norm_force), t.stiffness_at_one_norm_force, kCurveTol);
  EXPECT_NEAR(fse.xEnd(), x_toe, kCurveTol);
}

TEST(Millard2012Curves, OpenSimDefaultsOfTheOptionalProperties) {
  EXPECT_DOUBLE_EQ(m::FiberForceLengthCurveParams{}.stiffness_at_one_norm_force,
                   m::defaultFiberStiffnessAtOneNormForce(0.0, 0.7));
  EXPECT_DOUBLE_EQ(m::TendonForceLengthCurveParams{}.stiffness_at_one_norm_force,
                   m::defaultTendonStiffnessAtOneNormForce(0.049));
  EXPECT_DOUBLE_EQ(m::scaleCurviness(0.0), 0.1);
  EXPECT_DOUBLE_EQ(m::scaleCurviness(1.0), 0.9);
  EXPECT_EQ(m::checkCurveParams(m::MillardCurveParams{}), "");
}

// -------------------------------------------------------- continuity, derivatives

TEST(Millard2012Curves, ValueAndSlopeContinuousAcrossSegmentJoins) {
  for (const NamedCurve& nc : allCurves()) {
    const auto& segs = nc.curve.segments();
    for (size_t k = 0; k + 1 < segs.size(); ++k) {
      ASSERT_EQ(segs[k].x[5], segs[k + 1].x[0]) << nc.name << " join " << k;
      ASSERT_EQ(segs[k].y[5], segs[k + 1].y[0]) << nc.name << " join " << k;
      // Slopes of the two control polygons at the join (a Bézier's end tangent).
      const double left = (segs[k].y[5] - segs[k].y[4]) / (segs[k].x[5] - segs[k].x[4]);
      const double right = (segs[k + 1].y[1] - segs[k + 1].y[0]) / (segs[k + 1].x[1] - segs[k + 1].x[0]);
      EXPECT_NEAR(left, right, 1e-9 * (1 + std::abs(left))) << nc.name << " join " << k;
      const double x = segs[k].x[5], h = 1e-8;
      EXPECT_NEAR(nc.curve.value(x - h), nc.curve.value(x + h), 1e-6) << nc.name << " join " << k;
      EXPECT_NEAR(nc.curve.derivative(x - h), nc.curve.derivative(x + h), 1e-5 * (1 + std::abs(left)))
          << nc.name << " join " << k;
    }
    // Into the linear extrapolation at both ends.
    const double h = 1e-8;
    EXPECT_NEAR(nc.curve.derivative(nc.curve.xBegin() + h), nc.curve.derivative(nc.curve.xBegin() - h), 1e-5)
        << nc.name << " begin";
    EXPECT_NEAR(nc.curve.derivative(nc.curve.xEnd() - h), nc.curve.derivative(nc.curve.xEnd() + h),
                1e-5 * (1 + std::abs(nc.curve.derivative(nc.curve.xEnd() + h))))
        << nc.name << " end";
  }
}

TEST(Millard2012Curves, DerivativesMatchFiniteDifferences) {
  int checked = 0;
  for (const NamedCurve& nc : allCurves()) {
    const double a = nc.curve.xBegin(), b = nc.curve.xEnd();
    for (int i = 1; i < 40; ++i) {
      const double x = a + (b - a) * (i + 0.37) / 40.0;  // off the knots
      const auto f = [&](double xx) { return nc.curve.value(xx); };
      EXPECT_TRUE(checkDerivative(f, x, nc.curve.derivative(x), 1e-6, 1e-5, 1e-7)) << nc.name;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 8 * 39);
}

TEST(Millard2012Curves, USolveAgreesWithDenseSampling) {
  // Independent of Newton: sample x(u) on a fine grid, then compare the solved
  // u with the bracketing grid interval.
  for (const NamedCurve& nc : allCurves()) {
    for (const m::QuinticBezierSegment& s : nc.curve.segments()) {
      for (int i = 0; i <= 20; ++i) {
        const double x = s.x[0] + (s.x[5] - s.x[0]) * i / 20.0;
        const double u = m::QuinticBezierCurve::solveU(s, x);
        ASSERT_GE(u, 0.0);
        ASSERT_LE(u, 1.0);
        EXPECT_NEAR(m::quinticBezierValue(s.x, u), x, 1e-13 * (1 + std::abs(x))) << nc.name;
        constexpr int n = 20000;
        int j = 0;
        while (j < n && m::quinticBezierValue(s.x, (j + 1.0) / n) < x) ++j;
        EXPECT_GE(u, j / double(n) - 1.0 / n) << nc.name;
        EXPECT_LE(u, (j + 1.0) / n + 1.0 / n) << nc.name;
      }
    }
  }
}

// ------------------------------------------------------------- rigid tendon

TEST(Millard2012RigidTendon, IsometricAtOptimalLengthGivesFisoCosPennation) {
  const m::MillardParams p = addbrev();
  const m::Millard2012Muscle mu(p, "addbrev_r");
  const double h = p.optimal_fiber_length * std::sin(p.pennation_angle_at_optimal);
  const double l_mt = p.tendon_slack_length + std::sqrt(p.optimal_fiber_length * p.optimal_fiber_length - h * h);
  const m::RigidTendonKinematics k = mu.calcRigidTendonKinematics(l_mt, 0.0);
  EXPECT_NEAR(k.norm_fiber_length, 1.0, 1e-14);
  EXPECT_NEAR(k.pennation_angle, p.pennation_angle_at_optimal, 1e-13);
  const m::RigidTendonForces f = mu.calcRigidTendonForces(l_mt, 0.0);
  EXPECT_NEAR(f.active_per_activation, p.max_isometric_force * std::cos(p.pennation_angle_at_optimal), 1e-9);
  EXPECT_NEAR(f.passive, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(mu.calcRigidTendonForces(l_mt, 0.3, false).active_per_activation, p.max_isometric_force);
  // Shortening at v_max (along the fibre) gives no active force.
  const double v_mt = -p.max_contraction_velocity * p.optimal_fiber_length / k.cos_pennation;
  EXPECT_NEAR(mu.calcRigidTendonForces(l_mt, v_mt).active_per_activation, 0.0, 1e-9);
}

TEST(Millard2012RigidTendon, MinimumFiberLengthFromTheActiveCurve) {
  m::MillardParams p = addbrev();
  const m::Millard2012Muscle raj(p, "addbrev_r");
  EXPECT_NEAR(raj.minimumFiberLength(), 0.25 * p.optimal_fiber_length, 1e-15);
  p.curves.active_force_length = {};
  const m::Millard2012Muscle def(p, "addbrev_r");
  EXPECT_NEAR(def.minimumFiberLength(), (0.47 - 0.0259) * p.optimal_fiber_length, 1e-15);
  // Below it: clamped, no active force.
  const double l_mt = p.tendon_slack_length + 0.3 * p.optimal_fiber_length;
  EXPECT_TRUE(def.calcRigidTendonKinematics(l_mt, -0.1).clamped);
  EXPECT_EQ(def.calcRigidTendonForces(l_mt, -0.1).active_per_activation, 0.0);
  EXPECT_FALSE(raj.calcRigidTendonKinematics(l_mt, -0.1).clamped);
  EXPECT_GT(raj.calcRigidTendonForces(l_mt, -0.1).active_per_activation, 0.0);
}

TEST(Millard2012RigidTendon, ForceDerivativesMatchFiniteDifferences) {
  m::MillardParams p = addbrev();
  p.pennation_angle_at_optimal = 0.4;  // strongly pennated: the cos φ terms matter
  const m::Millard2012Muscle mu(p, "m");
  int passive_checked = 0;
  for (double ln = 0.55; ln < 1.75; ln += 0.1) {
    for (double v : {-0.5, -0.05, 0.0, 0.2, 0.6}) {
      const double l_mt = p.tendon_slack_length + ln * p.optimal_fiber_length;
      const m::RigidTendonForces f = mu.calcRigidTendonForces(l_mt, v);
      auto al = [&](double x) { return mu.calcRigidTendonForces(x, v).active_per_activation; };
      auto av = [&](double x) { return mu.calcRigidTendonForces(l_mt, x).active_per_activation; };
      EXPECT_TRUE(checkDerivative(al, l_mt, f.d_active_d_length, 1e-7, 1e-5, 1e-5)) << "l~ " << ln << " v " << v;
      EXPECT_TRUE(checkDerivative(av, v, f.d_active_d_speed, 1e-7, 1e-5, 1e-5)) << "l~ " << ln << " v " << v;
      if (f.passive > 1e-3) {
        auto pl = [&](double x) { return mu.calcRigidTendonForces(x, v).passive; };
        EXPECT_TRUE(checkDerivative(pl, l_mt, f.d_passive_d_length, 1e-7, 1e-5, 1e-5)) << "l~ " << ln;
        ++passive_checked;
      }
    }
  }
  EXPECT_GT(passive_checked, 0) << "the passive branch was exercised";
}

TEST(Millard2012RigidTendon, BadCurvePropertiesNameMuscleCurveAndProperty) {
  m::MillardParams p = addbrev();
  p.curves.tendon_force_length.strain_at_one_norm_force = -0.01;
  try {
    m::Millard2012Muscle mu(p, "addbrev_r");
    FAIL() << "expected MuscleParameterError";
  } catch (const m::MuscleParameterError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("addbrev_r"), std::string::npos) << w;
    EXPECT_NE(w.find("TendonForceLengthCurve"), std::string::npos) << w;
    EXPECT_NE(w.find("strain_at_one_norm_force"), std::string::npos) << w;
  }
  p = addbrev();
  p.curves.force_velocity.max_eccentric_velocity_force_multiplier = 0.9;
  EXPECT_NE(m::checkCurveParams(p.curves).find("ForceVelocityCurve max_eccentric_velocity_force_multiplier"),
            std::string::npos);
  p = addbrev();
  p.curves.active_force_length.transition_norm_fiber_length = 1.2;
  EXPECT_NE(m::checkCurveParams(p.curves).find("ActiveForceLengthCurve transition_norm_fiber_length"),
            std::string::npos);
}

// ------------------------------------------------------- from an .osim file

namespace {
std::string millardOsim(const std::string& curves) {
  return R"(<?xml version="1.0" encoding="UTF-8" ?>
<OpenSimDocument Version="40000"><Model name="tiny">
 <Ground name="ground"/>
 <BodySet><objects><Body name="b"><mass>1</mass><mass_center>0 0 0</mass_center><inertia>0.1 0.1 0.1 0 0 0</inertia></Body></objects></BodySet>
 <JointSet><objects><PinJoint name="j"><socket_parent_frame>ground_offset</socket_parent_frame><socket_child_frame>b_offset</socket_child_frame>
  <coordinates><Coordinate name="q"/></coordinates>
  <frames><PhysicalOffsetFrame name="ground_offset"><socket_parent>/ground</socket_parent></PhysicalOffsetFrame>
  <PhysicalOffsetFrame name="b_offset"><socket_parent>/bodyset/b</socket_parent></PhysicalOffsetFrame></frames></PinJoint></objects></JointSet>
 <ForceSet><objects><Millard2012EquilibriumMuscle name="mus">
  <GeometryPath name="path"><PathPointSet><objects>
   <PathPoint name="p1"><socket_parent_frame>/ground</socket_parent_frame><location>0 0.3 0</location></PathPoint>
   <PathPoint name="p2"><socket_parent_frame>/bodyset/b</socket_parent_frame><location>0 -0.1 0</location></PathPoint>
  </objects></PathPointSet></GeometryPath>
  <max_isometric_force>1000</max_isometric_force><optimal_fiber_length>0.1</optimal_fiber_length>
  <tendon_slack_length>0.2</tendon_slack_length><pennation_angle_at_optimal>0.2</pennation_angle_at_optimal>
  )" + curves + R"(
 </Millard2012EquilibriumMuscle></objects></ForceSet>
</Model></OpenSimDocument>)";
}
}  // namespace

TEST(Millard2012FromFile, CurvePropertiesOfTheFileChangeTheForces) {
  const sinew::models::Model def = sinew::models::readOsimString(millardOsim(""), "tiny.osim");
  const sinew::models::Model raj = sinew::models::readOsimString(
      millardOsim("<ActiveForceLengthCurve name=\"a\"><min_norm_active_fiber_length>0.25</min_norm_active_fiber_length>"
                  "<transition_norm_fiber_length>0.77</transition_norm_fiber_length>"
                  "<max_norm_active_fiber_length>1.9</max_norm_active_fiber_length>"
                  "<shallow_ascending_slope>0.75</shallow_ascending_slope><minimum_value>0</minimum_value>"
                  "</ActiveForceLengthCurve>"
                  "<ForceVelocityCurve name=\"v\"><max_eccentric_velocity_force_multiplier>1.8</max_eccentric_velocity_force_multiplier></ForceVelocityCurve>"
                  "<FiberForceLengthCurve name=\"f\"><strain_at_one_norm_force>0.5</strain_at_one_norm_force></FiberForceLengthCurve>"
                  "<TendonForceLengthCurve name=\"t\"><strain_at_one_norm_force>0.06</strain_at_one_norm_force></TendonForceLengthCurve>"),
      "tiny.osim");
  ASSERT_EQ(raj.muscles.size(), 1u);
  for (const auto& w : raj.warnings) EXPECT_EQ(w.find("Curve"), std::string::npos) << "no curve warning: " << w;
  const auto& rp = raj.muscles[0].params;
  EXPECT_DOUBLE_EQ(rp.millard.active_force_length.min_norm_active_fiber_length, 0.25);
  EXPECT_DOUBLE_EQ(rp.millard.active_force_length.minimum_value, 0.0);
  EXPECT_DOUBLE_EQ(rp.millard.force_velocity.max_eccentric_velocity_force_multiplier, 1.8);
  EXPECT_DOUBLE_EQ(rp.millard.force_velocity.isometric_slope, 5.0) << "absent: OpenSim default";
  EXPECT_DOUBLE_EQ(rp.millard.fiber_force_length.stiffness_at_one_norm_force, 2.0 / 0.5) << "computed as OpenSim";
  EXPECT_DOUBLE_EQ(rp.millard.tendon_force_length.stiffness_at_one_norm_force, 1.375 / 0.06);
  EXPECT_DOUBLE_EQ(rp.tendon_strain_at_one_norm_force, 0.06);

  const m::Millard2012Muscle md(m::millardParamsFrom(def.muscles[0].params), "mus");
  const m::Millard2012Muscle mr(m::millardParamsFrom(rp), "mus");
  const double l_mt = 0.2 + 0.09;  // l~ about 0.92
  const double l_long = 0.2 + 0.15;  // passive range
  EXPECT_GT(std::abs(md.calcRigidTendonForces(l_mt, 0).active_per_activation -
                     mr.calcRigidTendonForces(l_mt, 0).active_per_activation), 1.0);
  EXPECT_GT(mr.calcRigidTendonForces(l_mt, 0.5).active_per_activation,
            md.calcRigidTendonForces(l_mt, 0.5).active_per_activation)
      << "the larger eccentric multiplier";
  EXPECT_GT(mr.calcRigidTendonForces(l_long, 0).passive, md.calcRigidTendonForces(l_long, 0).passive)
      << "the smaller strain at one norm force";
  // Defaults equal the muscles module's own defaults.
  EXPECT_DOUBLE_EQ(md.activeForceLength().value(0.8),
                   m::buildActiveForceLengthCurve(m::ActiveForceLengthCurveParams{}).value(0.8));
}

TEST(Millard2012FromFile, BadPropertiesNameMuscleCurveAndProperty) {
  auto message = [](const std::string& curves) -> std::string {
    try {
      sinew::models::readOsimString(millardOsim(curves), "tiny.osim");
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  };
  std::string w = message("<TendonForceLengthCurve name=\"t\"><strain_at_one_norm_force>0</strain_at_one_norm_force>"
                          "</TendonForceLengthCurve>");
  EXPECT_NE(w.find("'mus'"), std::string::npos) << w;
  EXPECT_NE(w.find("TendonForceLengthCurve: expected strain_at_one_norm_force > 0, got 0"), std::string::npos) << w;
  EXPECT_NE(w.find("tiny.osim:"), std::string::npos) << w;
  w = message("<FiberForceLengthCurve name=\"f\"><strain_at_one_norm_force>-0.1</strain_at_one_norm_force>"
              "</FiberForceLengthCurve>");
  EXPECT_NE(w.find("FiberForceLengthCurve: expected strain_at_one_norm_force > strain_at_zero_force"), std::string::npos)
      << w;
  w = message("<FiberForceLengthCurve name=\"f\"><curviness>0.5</curviness></FiberForceLengthCurve>");
  EXPECT_NE(w.find("all given or all absent"), std::string::npos) << w;
  w = message("<ForceVelocityCurve name=\"v\"><isometric_slope>0.5</isometric_slope></ForceVelocityCurve>");
  EXPECT_NE(w.find("ForceVelocityCurve: expected isometric_slope > 1, got 0.5"), std::string::npos) << w;
  w = message("<ActiveForceLengthCurve name=\"a\"><minimum_value>-1</minimum_value></ActiveForceLengthCurve>");
  EXPECT_NE(w.find("ActiveForceLengthCurve: expected minimum_value >= 0"), std::string::npos) << w;
  EXPECT_EQ(message(""), "");
}

TEST(Millard2012FromFile, OpenSim3WrapperElementAndAllOptionalProperties) {
  // OpenSim 3 writes an object property inside an element of the same name.
  const sinew::models::Model m = sinew::models::readOsimString(
      millardOsim("<FiberForceLengthCurve><FiberForceLengthCurve name=\"f\">"
                  "<strain_at_one_norm_force>0.6</strain_at_one_norm_force>"
                  "<stiffness_at_low_force>0.3</stiffness_at_low_force>"
                  "<stiffness_at_one_norm_force>5</stiffness_at_one_norm_force><curviness>0.4</curviness>"
                  "</FiberForceLengthCurve></FiberForceLengthCurve>"
                  "<TendonForceLengthCurve name=\"t\"><stiffness_at_one_norm_force>30</stiffness_at_one_norm_force>"
                  "<norm_force_at_toe_end>0.5</norm_force_at_toe_end><curviness>0.2</curviness></TendonForceLengthCurve>"),
      "tiny.osim");
  const auto& f = m.muscles[0].params.millard.fiber_force_length;
  EXPECT_DOUBLE_EQ(f.strain_at_one_norm_force, 0.6);
  EXPECT_DOUBLE_EQ(f.stiffness_at_low_force, 0.3);
  EXPECT_DOUBLE_EQ(f.stiffness_at_one_norm_force, 5.0) << "given: not computed from the strains";
  EXPECT_DOUBLE_EQ(f.curviness, 0.4);
  const auto& t = m.muscles[0].params.millard.tendon_force_length;
  EXPECT_DOUBLE_EQ(t.strain_at_one_norm_force, 0.049);
  EXPECT_DOUBLE_EQ(t.stiffness_at_one_norm_force, 30.0);
  EXPECT_DOUBLE_EQ(t.norm_force_at_toe_end, 0.5);
  const m::Millard2012Muscle mu(m::millardParamsFrom(m.muscles[0].params), "mus");
  EXPECT_NEAR(mu.fiberForceLength().derivative(1.6), 5.0, 1e-9);
  EXPECT_NEAR(mu.tendonForceLength().value(1 + 0.049 - 0.5 / 30.0), 0.5, 1e-12);
}

// OpenSim writes an unset optional property as an empty element
// (opensim-models' Tug_of_War_Millard.osim: <stiffness_at_one_norm_force />):
// it is absent, and the optional properties are computed from the strains.
TEST(Millard2012FromFile, EmptyOptionalPropertiesAreAbsent) {
  const sinew::models::Model m = sinew::models::readOsimString(
      millardOsim("<FiberForceLengthCurve name=\"f\"><strain_at_one_norm_force>0.5</strain_at_one_norm_force>"
                  "<stiffness_at_low_force></stiffness_at_low_force><stiffness_at_one_norm_force />"
                  "<curviness> </curviness></FiberForceLengthCurve>"
                  "<TendonForceLengthCurve name=\"t\"><strain_at_one_norm_force>0.06</strain_at_one_norm_force>"
                  "<stiffness_at_one_norm_force/><norm_force_at_toe_end/><curviness/></TendonForceLengthCurve>"),
      "tiny.osim");
  const auto& c = m.muscles.at(0).params.millard;
  EXPECT_DOUBLE_EQ(c.fiber_force_length.stiffness_at_one_norm_force, 2.0 / 0.5);
  EXPECT_DOUBLE_EQ(c.fiber_force_length.stiffness_at_low_force, 0.2);
  EXPECT_DOUBLE_EQ(c.fiber_force_length.curviness, 0.75);
  EXPECT_DOUBLE_EQ(c.tendon_force_length.stiffness_at_one_norm_force, 1.375 / 0.06);
  EXPECT_DOUBLE_EQ(c.tendon_force_length.norm_force_at_toe_end, 2.0 / 3.0);
  // A required property left empty is still an error naming it.
  EXPECT_THROW(sinew::models::readOsimString(
                   millardOsim("<FiberForceLengthCurve name=\"f\"><strain_at_one_norm_force /></FiberForceLengthCurve>"),
                   "tiny.osim"),
               sinew::models::ParseError);
}
