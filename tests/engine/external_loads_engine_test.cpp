// ExternalLoadForces: OpenSim ExternalForce rules as Simbody body forces on
// small in-code models (hand values), a weight-cancelling force giving zero
// inverse dynamics, and the spline against Simbody's GCVSPL (what OpenSim's
// GCVSpline uses).
#include <sinew/engine/assembly.hpp>
#include <sinew/engine/errors.hpp>
#include <sinew/engine/external_loads.hpp>
#include <sinew/models/external_loads.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace sm = sinew::models;
using namespace sinew::engine;

namespace {

// ground -> "box" on a Slider along ground y (the gravity axis); ground ->
// "arm" on a Pin about ground z at (0, 1, 0).
sm::Model sliderAndPin() {
  sm::Model m;
  m.name = "slider_pin";
  m.source_file = "<slider_pin fixture>";
  m.gravity = {0, -9.80665, 0};
  m.bodies = {{"box", 3.0, {0.05, -0.1, 0.02}, {0.02, 0.03, 0.04, 0, 0, 0}},
              {"arm", 1.0, {0.1, 0, 0}, {0.001, 0.01, 0.01, 0, 0, 0}}};
  sm::Joint slide;
  slide.name = "slide";
  slide.type = sm::JointType::Slider;
  slide.parent_frame = {"ground_slide", "ground", {0.1, 0.5, 0.2}, {0, 0, 0}};
  slide.child_frame = {"box_slide", "box", {0, 0, 0}, {0, 0, 0}};
  slide.axis = {0, 1, 0};
  sm::Coordinate qy;
  qy.name = "box_ty";
  qy.rotational = false;
  slide.coordinate = qy;
  sm::Joint pin;
  pin.name = "pin";
  pin.type = sm::JointType::Pin;
  pin.parent_frame = {"ground_pin", "ground", {0, 1, 0}, {0, 0, 0}};
  pin.child_frame = {"arm_pin", "arm", {0, 0, 0}, {0, 0, 0}};
  pin.axis = {0, 0, 1};
  sm::Coordinate qz;
  qz.name = "arm_rz";
  pin.coordinate = qz;
  m.joints = {slide, pin};
  return m;
}

// Constant loads over 4 rows (so the spline path is used): one force with
// columns f*, p*, t*.
sm::ExternalLoads constantLoads(const sm::Vec3& f, const sm::Vec3& p, const sm::Vec3& tq, const std::string& body,
                                const std::string& force_in, const std::string& point_in, bool torque = true) {
  sm::ExternalLoads L;
  L.name = "test";
  L.data.labels = {"fx", "fy", "fz", "px", "py", "pz", "tx", "ty", "tz"};
  L.data.time = {0.0, 0.5, 1.0, 1.5};
  for (size_t r = 0; r < 4; ++r) L.data.data.push_back({f[0], f[1], f[2], p[0], p[1], p[2], tq[0], tq[1], tq[2]});
  sm::ExternalForce e;
  e.name = "F";
  e.applied_to_body = body;
  e.force_expressed_in_body = force_in;
  e.point_expressed_in_body = point_in;
  e.force_identifier = "f";
  e.point_identifier = "p";
  if (torque) e.torque_identifier = "t";
  L.forces = {e};
  L.resolve();
  return L;
}

struct Fixture {
  Assembly a{sliderAndPin()};
  SimTK::State s;
  Fixture(double q_box, double q_arm) {
    a.finalize();
    s = a.defaultState();
    s.updQ()[a.coordinates()[a.findCoordinate("box_ty")].q_index] = q_box;
    s.updQ()[a.coordinates()[a.findCoordinate("arm_rz")].q_index] = q_arm;
    a.system().realize(s, SimTK::Stage::Velocity);
  }
};

void expectVec(const SimTK::Vec3& v, const SimTK::Vec3& expected, double tol = 1e-12) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(v[k], expected[k], tol) << "component " << k;
}

}  // namespace

TEST(ExternalLoadForces, GroundForceAtGroundPointHandValues) {
  Fixture fx(0.3, 0.0);
  const auto box = fx.a.bodyIndex("box", "test");
  // Box origin: slider frame (0.1, 0.5, 0.2) + 0.3 along y.
  expectVec(fx.a.matter().getMobilizedBody(box).getBodyOriginLocation(fx.s), {0.1, 0.8, 0.2});
  const ExternalLoadForces ext(fx.a, constantLoads({10, -20, 5}, {0.3, 0.9, -0.1}, {1, 2, 3}, "box", "ground", "ground"));
  SimTK::Vector_<SimTK::SpatialVec> F(fx.a.matter().getNumBodies(), SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
  ext.addBodyForces(fx.s, 0.7, F);
  // r = p - o = (0.2, 0.1, -0.3); r x F = (-5.5, -4, -5); plus the torque (1, 2, 3).
  expectVec(F[box][1], {10, -20, 5});
  expectVec(F[box][0], {-4.5, -2, -2});
  for (int b = 0; b < F.size(); ++b) {
    if (b == int(box)) continue;
    expectVec(F[b][0], {0, 0, 0}, 0);
    expectVec(F[b][1], {0, 0, 0}, 0);
  }
  // Adds to what is there.
  ext.addBodyForces(fx.s, 0.7, F);
  expectVec(F[box][1], {20, -40, 10});
  // Empty vector: sized and zeroed.
  SimTK::Vector_<SimTK::SpatialVec> G;
  ext.addBodyForces(fx.s, 0.7, G);
  ASSERT_EQ(G.size(), fx.a.matter().getNumBodies());
  expectVec(G[box][0], {-4.5, -2, -2});
}

TEST(ExternalLoadForces, ForceExpressedInRotatedBodyIsRotated) {
  const double q = 0.5;
  Fixture fx(0.0, q);
  const auto arm = fx.a.bodyIndex("arm", "test");
  const double c = std::cos(q), s = std::sin(q);
  // Force (0, 1, 0) and torque (1, 0, 0) in arm; point (0.2, 0, 0) in arm.
  const ExternalLoadForces ext(fx.a, constantLoads({0, 1, 0}, {0.2, 0, 0}, {1, 0, 0}, "arm", "arm", "arm"));
  SimTK::Vector_<SimTK::SpatialVec> F;
  ext.addBodyForces(fx.s, 0.2, F);
  expectVec(F[arm][1], {-s, c, 0});
  // r = 0.2 (c, s, 0); r x F = 0.2 (c c + s s) z; torque rotated: (c, s, 0).
  expectVec(F[arm][0], {c, s, 0.2});
  // Same force with the point given in ground: the ground point 2 m along x
  // from the arm origin (0, 1, 0) gives moment 2 * c about z.
  const ExternalLoadForces ext2(fx.a, constantLoads({0, 1, 0}, {2, 1, 0}, {0, 0, 0}, "arm", "arm", "ground", false));
  SimTK::Vector_<SimTK::SpatialVec> F2;
  ext2.addBodyForces(fx.s, 0.2, F2);
  expectVec(F2[arm][1], {-s, c, 0});
  expectVec(F2[arm][0], {0, 0, 2 * c});
  // Force expressed in the box (translating only: no rotation), applied to the arm.
  const ExternalLoadForces ext3(fx.a, constantLoads({1, 2, 3}, {0, 0, 0}, {0, 0, 0}, "arm", "box", "arm", false));
  SimTK::Vector_<SimTK::SpatialVec> F3;
  ext3.addBodyForces(fx.s, 0.2, F3);
  expectVec(F3[arm][1], {1, 2, 3});
  expectVec(F3[arm][0], {0, 0, 0});
}

TEST(ExternalLoadForces, NoPointMeansBodyOrigin) {
  Fixture fx(0.3, 0.0);
  sm::ExternalLoads L = constantLoads({10, -20, 5}, {0.3, 0.9, -0.1}, {0, 0, 0}, "box", "ground", "ground", false);
  L.forces[0].point_identifier.clear();
  L.resolve();
  const ExternalLoadForces ext(fx.a, L);
  SimTK::Vector_<SimTK::SpatialVec> F;
  ext.addBodyForces(fx.s, 0.0, F);
  const auto box = fx.a.bodyIndex("box", "test");
  expectVec(F[box][1], {10, -20, 5});
  expectVec(F[box][0], {0, 0, 0});
  // Disabled: nothing.
  L.forces[0].enabled = false;
  const ExternalLoadForces off(fx.a, L);
  SimTK::Vector_<SimTK::SpatialVec> Z;
  off.addBodyForces(fx.s, 0.0, Z);
  expectVec(Z[box][1], {0, 0, 0}, 0);
}

TEST(ExternalLoadForces, WeightAtComGivesZeroInverseDynamics) {
  Fixture fx(0.25, 0.4);
  const auto& model = fx.a.model();
  const sm::Body& box = *model.findBody("box");
  const double W = box.mass * 9.80665;
  // Point expressed in the box (its COM) or in ground (the COM's ground location).
  const SimTK::Vec3 com_G =
      fx.a.matter().getMobilizedBody(fx.a.bodyIndex("box", "t")).findStationLocationInGround(fx.s, toVec3(box.com));
  for (int variant = 0; variant < 2; ++variant) {
    const sm::Vec3 p = variant == 0 ? box.com : sm::Vec3{com_G[0], com_G[1], com_G[2]};
    const ExternalLoadForces ext(fx.a, constantLoads({0, W, 0}, p, {0, 0, 0}, "box", "ground", variant == 0 ? "box" : "ground", false));
    SimTK::Vector_<SimTK::SpatialVec> F = fx.a.gravity().getBodyForces(fx.s);
    ext.addBodyForces(fx.s, 1.2, F);
    SimTK::Vector udot(fx.s.getNU(), 0.0), tau;
    fx.a.matter().calcResidualForceIgnoringConstraints(fx.s, SimTK::Vector(), F, udot, tau);
    const int ub = fx.a.coordinates()[fx.a.findCoordinate("box_ty")].u_index;
    EXPECT_NEAR(tau[ub], 0.0, 1e-10) << "variant " << variant;
    // Without the external force the slider carries the weight.
    SimTK::Vector tau0;
    fx.a.matter().calcResidualForceIgnoringConstraints(fx.s, SimTK::Vector(), fx.a.gravity().getBodyForces(fx.s), udot, tau0);
    EXPECT_NEAR(tau0[ub], W, 1e-10);
  }
}

TEST(ExternalLoadForces, UnknownBodyIsModelError) {
  Fixture fx(0.0, 0.0);
  EXPECT_THROW(ExternalLoadForces(fx.a, constantLoads({1, 0, 0}, {0, 0, 0}, {0, 0, 0}, "calcn_l", "ground", "ground")),
               ModelError);
  try {
    ExternalLoadForces(fx.a, constantLoads({1, 0, 0}, {0, 0, 0}, {0, 0, 0}, "box", "femur", "ground"));
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("force_expressed_in_body"), std::string::npos) << e.what();
  }
}

// OpenSim's ExternalForce uses GCVSpline(3, ...) with error variance 0, i.e.
// SimTK::SplineFitter::fitFromErrorVariance(3, t, y, 0): compare Sinew's natural
// cubic interpolating spline with it on the real GRF data, inside and outside
// the data's time range.
TEST(ExternalLoadForces, SplineMatchesSimbodyGcvspl) {
  const sm::ExternalLoads L =
      sm::readExternalLoads(std::string(SINEW_DATA_DIR) + "/gait/gait2392/subject01_walk1_grf.xml");
  const sm::Storage& D = L.data;
  const size_t n = D.rows();  // all 1501 rows
  const int nn = static_cast<int>(n);
  SimTK::Vector x(nn), y(nn);
  for (const int col : {L.forces[0].force_columns[1], L.forces[1].force_columns[1], L.forces[0].point_columns[0]}) {
    for (size_t r = 0; r < n; ++r) {
      x[int(r)] = D.time[r];
      y[int(r)] = D.data[r][col];
    }
    // GCC 12 reports a false use-after-free inside Simbody's Spline copy constructor
    // (clang has no such warning group).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuse-after-free"
#endif
    const SimTK::Spline sp = SimTK::SplineFitter<SimTK::Real>::fitFromErrorVariance(3, x, y, 0.0).getSpline();
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
    // Evaluated with GCVSPL's SPLDER directly, as GCVSPLUtil::splder does
    // (that wrapper asserts t in range when assertions are on; OpenSim's
    // release builds evaluate outside the range too).
    const SimTK::Vector coeff = sp.getControlPointValues();
    const auto gcv = [&](double t) {
      int ider = 0, m = 2, nk = nn;
      int interval = std::max(1, std::min(nn - 1, int(std::ceil(nn * (t - x[0]) / (x[nn - 1] - x[0])))));
      SimTK::Real q[4];
      return SimTK_splder_(&ider, &m, &nk, &t, &x[0], &coeff[0], &interval, q, 1);
    };
    sm::ExternalLoads S;
    S.data.labels = {"vx", "vy", "vz"};
    for (size_t r = 0; r < n; ++r) S.data.time.push_back(x[int(r)]);
    for (size_t r = 0; r < n; ++r) S.data.data.push_back({y[int(r)], 0, 0});
    sm::ExternalForce f;
    f.name = "f";
    f.applied_to_body = "b";
    f.force_identifier = "v";
    S.forces = {f};
    S.resolve();
    double range = 0;
    for (size_t r = 0; r < n; ++r) range = std::max(range, std::abs(y[int(r)]));
    for (double t = x[0] - 0.02; t <= x[int(n) - 1] + 0.02; t += 0.00037) {
      EXPECT_NEAR(S.sample(0, t).force[0], gcv(t), 1e-9 * range + 1e-12) << "column " << D.labels[col] << " t " << t;
    }
  }
}
