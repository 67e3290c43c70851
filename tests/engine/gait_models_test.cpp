// The three OpenSim gait models of data/gait/: they load whole, inverse
// dynamics with ground reactions matches OpenSim's stored result
// (gait10dof18musc), and the whole-body Newton equation holds on every model:
// the root translations' generalized forces are the net external force that
// is missing, sum_i m_i a_i - sum_i m_i g - F_ext (docs/validation.md, gait).
#include <gtest/gtest.h>

#include <sinew/engine/engine.hpp>
#include <sinew/engine/kinematics.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/external_loads.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include "models/osim_fixtures.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace {

namespace se = sinew::engine;
namespace sm = sinew::models;

const std::string kGait = std::string(SINEW_DATA_DIR) + "/gait/";

struct GaitCase {
  std::string model, motion, loads;
  size_t coordinates, muscles, wrap_objects;
};

const GaitCase kG10{"gait10dof18musc/subject01.osim", "gait10dof18musc/subject01_walk_IK.mot",
                    "gait10dof18musc/subject01_walk_grf.xml", 10, 18, 0};
const GaitCase kG23{"gait2392/subject01_simbody.osim", "gait2392/subject01_walk1_ik.mot",
                    "gait2392/subject01_walk1_grf.xml", 23, 92, 0};
const GaitCase kRaj{"rajagopal-walk/subject_walk_scaled.osim", "rajagopal-walk/coordinates.sto",
                    "rajagopal-walk/grf_walk.xml", 33, 80, 44};

TEST(GaitModels, LoadWhole) {
  for (const GaitCase& g : {kG10, kG23, kRaj}) {
    const sm::Model m = sm::readOsim(kGait + g.model);
    EXPECT_EQ(m.coordinates().size(), g.coordinates) << g.model;
    EXPECT_EQ(m.muscles.size(), g.muscles) << g.model;
    EXPECT_EQ(m.wrap_objects.size(), g.wrap_objects) << g.model;
    const se::Engine e(m);
    EXPECT_EQ(e.numCoordinates(), static_cast<int>(g.coordinates)) << g.model;
    EXPECT_EQ(e.numMuscles(), static_cast<int>(g.muscles)) << g.model;
  }
  const sm::Model raj = sm::readOsim(kGait + kRaj.model);
  ASSERT_EQ(raj.couplers.size(), 2u);
  EXPECT_EQ(raj.couplers[0].dependent, "knee_angle_r_beta");
  EXPECT_EQ(raj.couplers[0].independent, "knee_angle_r");
}

// RMS per column over matching times; the bound max(0.1, 0.5 % of peak).
TEST(GaitModels, Gait10dofInverseDynamicsMatchesOpenSim) {
  const sm::Model model = sm::readOsim(kGait + kG10.model);
  const sm::Motion motion = sm::readMotion(kGait + kG10.motion, std::nullopt);
  se::PipelineOptions opt;  // the setup walk_Setup_ID.xml: 0 .. 2.5 s, 6 Hz
  opt.lowpass_hz = 6.0;
  opt.start_time = 0.0;
  opt.end_time = 2.5;
  opt.run_static_optimization = false;
  opt.external_loads = sm::readExternalLoads(kGait + kG10.loads);
  const se::PipelineResult r = se::runPipeline(model, motion.table, motion.in_degrees, opt);
  const sm::Storage ref = sm::readStorage(kGait + "gait10dof18musc/subject01_walk_ID.sto");
  ASSERT_EQ(r.inverse_dynamics.time.size(), ref.time.size());
  for (size_t k = 0; k < ref.time.size(); ++k) ASSERT_NEAR(r.inverse_dynamics.time[k], ref.time[k], 1e-6);
  ASSERT_EQ(r.inverse_dynamics.labels, ref.labels);
  for (size_t c = 0; c < ref.labels.size(); ++c) {
    double sq = 0, peak = 0;
    for (size_t k = 0; k < ref.time.size(); ++k) {
      const double d = r.inverse_dynamics.data[k][c] - ref.data[k][c];
      sq += d * d;
      peak = std::max(peak, std::abs(ref.data[k][c]));
    }
    const double rms = std::sqrt(sq / double(ref.time.size()));
    EXPECT_LE(rms, std::max(0.1, 0.005 * peak)) << ref.labels[c];
    EXPECT_LE(rms, 1e-3) << ref.labels[c] << ": measured 1e-4 or less";
  }
}

// Newton for the whole body: with the root a 6-coordinate CustomJoint whose
// translations run along ground x, y, z, those coordinates' generalized
// forces are sum m a_com - sum m g - F_ext (ground frame).
void expectWholeBodyNewton(const GaitCase& g, double t0, double t1) {
  const sm::Model model = sm::readOsim(kGait + g.model);
  const sm::Motion motion = sm::readMotion(kGait + g.motion, std::nullopt);
  se::Engine e(model);
  const sm::ExternalLoads loads = sm::readExternalLoads(kGait + g.loads);
  e.setExternalLoads(loads);
  std::vector<bool> rot;
  se::KinematicsOptions kopt;
  for (const auto& c : e.assembly().coordinates()) {
    rot.push_back(c.rotational);
    kopt.default_values.push_back(c.default_value);
  }
  const se::CoordinateTrajectories kin(motion.table, e.coordinateNames(), rot, motion.in_degrees, kopt);
  const int it[3] = {e.assembly().findCoordinate("pelvis_tx"), e.assembly().findCoordinate("pelvis_ty"),
                     e.assembly().findCoordinate("pelvis_tz")};  // gait10dof18musc has no pelvis_tz
  ASSERT_GE(it[0], 0);
  ASSERT_GE(it[1], 0);
  Eigen::VectorXd q, qd, qdd, tau;
  double worst = 0, scale = 0;
  for (double t = t0; t <= t1; t += 0.05) {
    kin.eval(t, q, qd, qdd);
    e.setFrame(t, q, qd, /*with_kinematics=*/false);
    e.calcInverseDynamics(qdd, tau);
    // sum m a_com from Simbody's body accelerations for this udot.
    SimTK::Vector udot(e.state().getNU(), 0.0);
    for (int j = 0; j < e.numCoordinates(); ++j) udot[e.assembly().coordinates()[j].u_index] = qdd[j];
    SimTK::Vector_<SimTK::SpatialVec> A_GB;
    e.matter().calcBodyAccelerationFromUDot(e.state(), udot, A_GB);
    SimTK::Vec3 ma(0), mg(0);
    const SimTK::Vec3 g_G(model.gravity[0], model.gravity[1], model.gravity[2]);
    for (SimTK::MobilizedBodyIndex b(1); b < e.matter().getNumBodies(); ++b) {
      const SimTK::MobilizedBody& mb = e.matter().getMobilizedBody(b);
      const double m = mb.getBodyMass(e.state());
      const SimTK::Vec3 c_G = mb.getBodyRotation(e.state()) * mb.getBodyMassCenterStation(e.state());
      const SimTK::Vec3 w = mb.getBodyAngularVelocity(e.state());
      // a_com = a_o + alpha x c + w x (w x c)
      ma += m * (A_GB[b][1] + SimTK::cross(A_GB[b][0], c_G) + SimTK::cross(w, SimTK::cross(w, c_G)));
      mg += m * g_G;
    }
    SimTK::Vec3 f_ext(0);
    for (size_t i = 0; i < loads.forces.size(); ++i) {
      const sm::ExternalLoadSample s = loads.sample(static_cast<int>(i), t);
      f_ext += SimTK::Vec3(s.force[0], s.force[1], s.force[2]);  // all three files: forces in ground
    }
    const SimTK::Vec3 expected = ma - mg - f_ext;
    for (int k = 0; k < 3; ++k) {
      if (it[k] < 0) continue;
      worst = std::max(worst, std::abs(tau[it[k]] - expected[k]));
      scale = std::max(scale, std::abs(f_ext[k]));
    }
  }
  EXPECT_GT(scale, 500.0) << g.model << ": the trial has ground reactions";
  EXPECT_LT(worst, 1e-6 * scale) << g.model;
}

TEST(GaitModels, WholeBodyNewtonGait10dof) { expectWholeBodyNewton(kG10, 0.5, 1.5); }
TEST(GaitModels, WholeBodyNewtonGait2392) { expectWholeBodyNewton(kG23, 0.6, 1.5); }
TEST(GaitModels, WholeBodyNewtonRajagopal) { expectWholeBodyNewton(kRaj, 0.5, 1.7); }

// GimbalJoint / PlanarJoint read as Custom joints of identity axes: the child's
// pose is OpenSim's (Simbody Gimbal: body-fixed X-Y-Z; Planar: rotation about z,
// translation in the parent's x-y plane), and u = q̇ (finite differences).
sm::Model jointVariant(const std::string& type, const std::string& coords) {
  using fixtures::kTiny4;
  using fixtures::replaced;
  std::string x = replaced(kTiny4, "<PinJoint name=\"pin\">", "<" + type + " name=\"pin\">");
  x = replaced(x, "</PinJoint>", "</" + type + ">");
  x = replaced(x, "<Coordinate name=\"q\"><default_value>0.1</default_value><range>-1 1</range><clamped>true</clamped></Coordinate>",
               coords);
  return sm::readOsimString(x, "tiny.osim");
}

TEST(GaitModels, GimbalAndPlanarJointsAreOpenSimsMobilizers) {
  const sm::Model gimbal = jointVariant("GimbalJoint", "<Coordinate name=\"a\"/><Coordinate name=\"b\"/><Coordinate name=\"c\"/>");
  ASSERT_EQ(gimbal.joints[0].type, sm::JointType::Custom);
  se::Engine e(gimbal);
  ASSERT_EQ(e.numCoordinates(), 3);
  Eigen::VectorXd q(3), u(3);
  q << 0.3, -0.7, 1.1;
  u << 0.4, 0.2, -0.5;
  e.setFrame(0, q, u);
  const SimTK::MobilizedBody& link = e.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(1));
  const SimTK::Rotation R = link.getBodyRotation(e.state());
  const SimTK::Rotation expected = se::bodyFixedXYZ({0.3, -0.7, 1.1});
  EXPECT_LT((R.asMat33() - expected.asMat33()).norm(), 1e-14);
  // u = q̇: the angular velocity equals d/dt of the body-fixed rotation.
  const double h = 1e-6;
  const SimTK::Rotation Rp = se::bodyFixedXYZ({0.3 + h * 0.4, -0.7 + h * 0.2, 1.1 - h * 0.5});
  const SimTK::Rotation Rm = se::bodyFixedXYZ({0.3 - h * 0.4, -0.7 - h * 0.2, 1.1 + h * 0.5});
  const SimTK::Mat33 Rdot = (Rp.asMat33() - Rm.asMat33()) / (2 * h);
  const SimTK::Mat33 W = Rdot * ~R.asMat33();  // [w]x
  const SimTK::Vec3 w_fd(W(2, 1), W(0, 2), W(1, 0));
  EXPECT_LT((link.getBodyAngularVelocity(e.state()) - w_fd).norm(), 1e-8);

  const sm::Model planar = jointVariant("PlanarJoint", "<Coordinate name=\"rz\"/><Coordinate name=\"tx\"/><Coordinate name=\"ty\"/>");
  se::Engine p(planar);
  ASSERT_EQ(p.assembly().coordinates()[1].rotational, false);
  q << 0.5, 0.2, -0.1;
  p.setFrame(0, q, u);
  const SimTK::MobilizedBody& pl = p.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(1));
  const SimTK::Transform X = pl.getBodyTransform(p.state());
  EXPECT_LT((X.p() - SimTK::Vec3(0.2, 1.0 - 0.1, 0)).norm(), 1e-14);  // ground_offset at (0, 1, 0)
  EXPECT_LT((X.R().asMat33() - SimTK::Rotation(0.5, SimTK::ZAxis).asMat33()).norm(), 1e-14);
  EXPECT_LT((pl.getBodyOriginVelocity(p.state()) - SimTK::Vec3(0.2, -0.5, 0)).norm(), 1e-14);
}

}  // namespace
