// arm26 validation against OpenSim's stored results and numbers (data/arm26).
#include <sinew/engine/engine.hpp>
#include <sinew/engine/errors.hpp>
#include <sinew/engine/kinematics.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/errors.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace sinew;

namespace {

const std::string kArm26 = std::string(SINEW_DATA_DIR) + "/arm26/";
constexpr double kDeg = M_PI / 180;
std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6e", x);
  return buf;
}

}  // namespace

TEST(Arm26Validation, InverseDynamicsMatchesOpenSimTutorial) {
  // Tutorial IK motion + canonical model, 6 Hz (OpenSim ID tool, FilteredResults).
  const auto model = models::readOsim(kArm26 + "arm26.osim");
  const auto motion = models::readStorage(kArm26 + "arm26_InverseKinematics_tutorial.mot");
  const auto ref = models::readStorage(kArm26 + "reference-opensim-tutorial/InverseDynamics/FilteredResults/arm26_InverseDynamics.sto");
  engine::PipelineOptions opt;
  opt.run_static_optimization = false;
  const auto r = engine::runPipeline(model, motion, /*in_degrees=*/true, opt);
  ASSERT_EQ(r.inverse_dynamics.rows(), ref.rows());
  for (const std::string col : {"r_shoulder_elev_moment", "r_elbow_flex_moment"}) {
    const auto a = r.inverse_dynamics.column(col), b = ref.column(col);
    double ss = 0, peak = 0;
    for (size_t k = 0; k < a.size(); ++k) {
      EXPECT_NEAR(r.inverse_dynamics.time[k], ref.time[k], 1e-7);
      ss += (a[k] - b[k]) * (a[k] - b[k]);
      peak = std::max(peak, std::abs(b[k]));
    }
    const double rms = std::sqrt(ss / a.size());
    RecordProperty(col + "_rms", sci(rms));
    EXPECT_GT(peak, 1.0) << col;
    EXPECT_LE(rms, 1e-2) << col;
    EXPECT_LE(rms, 1e-6) << col << " (measured 3e-9 when written; the reference prints 8 decimals)";
  }
}

TEST(Arm26Validation, BICshortMaxElbowMomentArmOnArm26Optimize) {
  // OpenSim SimpleOptimizationExample: max BICshort elbow moment arm 0.049390 m.
  const auto model = models::readOsim(kArm26 + "Arm26_Optimize.osim");
  engine::Engine e(model);
  const int elbow = e.assembly().findCoordinate("r_elbow_flex");
  const int bic = [&] {
    for (int i = 0; i < e.numMuscles(); ++i)
      if (e.muscleNames()[i] == "BICshort") return i;
    return -1;
  }();
  ASSERT_GE(elbow, 0);
  ASSERT_GE(bic, 0);
  Eigen::VectorXd q(e.numCoordinates()), u = Eigen::VectorXd::Zero(e.numCoordinates());
  for (int j = 0; j < e.numCoordinates(); ++j) q[j] = e.assembly().coordinates()[j].default_value;
  auto r = [&](double x) {
    q[elbow] = x;
    e.setFrame(0, q, u);
    return e.momentArms()(elbow, bic);
  };
  // Coarse grid, then golden-section refinement of the (smooth, unimodal) maximum.
  double best = 0, best_x = 0;
  for (int k = 0; k <= 130; ++k)
    if (r(k * kDeg) > best) best = r(k * kDeg), best_x = k * kDeg;
  double a = std::max(0.0, best_x - kDeg), b = std::min(130 * kDeg, best_x + kDeg);
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 60; ++it) {
    const double c = b - g * (b - a), d = a + g * (b - a);
    (r(c) > r(d) ? b : a) = (r(c) > r(d) ? d : c);
  }
  const double rmax = r(0.5 * (a + b));
  RecordProperty("BICshort_max_moment_arm", sci(rmax));
  RecordProperty("at_elbow_deg", std::to_string(0.5 * (a + b) / kDeg));
  EXPECT_NEAR(rmax, 0.049390, 1e-5);
}

TEST(Arm26Validation, LengthsAndMomentArmsContinuousOverElbowRange) {
  // Sweep 0..130 deg in 0.25 deg steps (warm-started, as in a motion): every path
  // converges, lengths agree with the integral of the moment arms, and no moment
  // arm step is much larger than its neighbours' steps (no jumps at lift-off).
  const auto model = models::readOsim(kArm26 + "arm26.osim");
  engine::Engine e(model);
  const int elbow = e.assembly().findCoordinate("r_elbow_flex");
  const int n = 520;
  const double h = 130 * kDeg / n;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(e.numCoordinates()), u = q;
  Eigen::MatrixXd L(n + 1, e.numMuscles()), R(n + 1, e.numMuscles());
  int contact_changes = 0;
  std::vector<std::vector<bool>> last;
  for (int k = 0; k <= n; ++k) {
    q[elbow] = k * h;
    e.setFrame(0, q, u);
    for (int i = 0; i < e.numMuscles(); ++i) {
      ASSERT_TRUE(e.pathDiagnostics(i).converged) << e.muscleNames()[i] << " at " << k * h / kDeg << " deg: "
                                                  << e.pathDiagnostics(i).message;
      L(k, i) = e.muscleLengths()[i];
      R(k, i) = e.momentArms()(elbow, i);
      if (k > 0 && e.pathDiagnostics(i).in_contact != last[i]) ++contact_changes;
    }
    last.clear();
    for (int i = 0; i < e.numMuscles(); ++i) last.push_back(e.pathDiagnostics(i).in_contact);
  }
  EXPECT_GT(contact_changes, 0) << "the sweep should include touch-down/lift-off events";
  for (int i = 0; i < e.numMuscles(); ++i) {
    double worst_trap = 0, worst_jump = 0;
    for (int k = 0; k < n; ++k) {
      // dL/dq = -r: trapezoid rule over one step.
      worst_trap = std::max(worst_trap, std::abs(L(k + 1, i) - L(k, i) + 0.5 * h * (R(k, i) + R(k + 1, i))));
      const double step = std::abs(R(k + 1, i) - R(k, i));
      double neigh = 0;
      if (k > 0) neigh = std::max(neigh, std::abs(R(k, i) - R(k - 1, i)));
      if (k + 1 < n) neigh = std::max(neigh, std::abs(R(k + 2, i) - R(k + 1, i)));
      worst_jump = std::max(worst_jump, step - 3 * neigh);
    }
    RecordProperty(e.muscleNames()[i] + "_trapezoid", sci(worst_trap));
    RecordProperty(e.muscleNames()[i] + "_jump_excess", sci(worst_jump));
    EXPECT_LT(worst_trap, 1e-6) << e.muscleNames()[i];
    EXPECT_LT(worst_jump, 2e-5) << e.muscleNames()[i];
  }
}

TEST(Arm26Validation, BadInputIsNamedAndNothingIsWritten) {
  const auto model = models::readOsim(kArm26 + "arm26.osim");
  auto motion = models::readStorage(kArm26 + "arm26_InverseKinematics_tutorial.mot");
  engine::PipelineOptions opt;
  opt.run_static_optimization = false;
  // Time range outside the motion.
  opt.start_time = 0.5;
  opt.end_time = 2.0;
  try {
    engine::runPipeline(model, motion, true, opt);
    FAIL();
  } catch (const engine::InputError& err) {
    EXPECT_NE(std::string(err.what()).find("outside"), std::string::npos) << err.what();
  }
  opt.start_time.reset();
  opt.end_time.reset();
  // Reserve on an unknown coordinate.
  opt.reserves.push_back({"knee_reserve", "knee_angle", 1, -1e300, 1e300});
  try {
    engine::runPipeline(model, motion, true, opt);
    FAIL();
  } catch (const engine::InputError& err) {
    EXPECT_NE(std::string(err.what()).find("knee_angle"), std::string::npos) << err.what();
  }
  opt.reserves.clear();
  // Motion without the elbow column: held at its default value with a warning
  // naming it, as OpenSim's ID tool does; with no coordinate column at all: an error.
  motion.labels[1] = "elbow";
  {
    opt.start_time = 0.0;
    opt.end_time = 0.05;
    const auto r = engine::runPipeline(model, motion, true, opt);
    bool warned = false;
    for (const auto& w : r.warnings) warned |= w.find("r_elbow_flex") != std::string::npos;
    EXPECT_TRUE(warned);
    opt.start_time.reset();
    opt.end_time.reset();
  }
  motion.labels[0] = "shoulder";
  try {
    engine::runPipeline(model, motion, true, opt);
    FAIL();
  } catch (const std::exception& err) {
    EXPECT_NE(std::string(err.what()).find("r_shoulder_elev"), std::string::npos) << err.what();
  }
  // Output into a path that is a file: WriteError, no temporary directory left.
  motion = models::readStorage(kArm26 + "arm26_InverseKinematics_tutorial.mot");
  opt.start_time = 0.0;
  opt.end_time = 0.1;
  const auto r = engine::runPipeline(model, motion, true, opt);
  const auto tmp = std::filesystem::temp_directory_path() / "sinew_engine_test_blocker";
  std::filesystem::remove_all(tmp);
  { std::ofstream(tmp.string()) << "x"; }
  EXPECT_THROW(engine::writePipelineOutputs(r, tmp.string(), false, "{}"), models::WriteError);
  for (const auto& p : std::filesystem::directory_iterator(tmp.parent_path()))
    EXPECT_EQ(p.path().string().find("sinew_engine_test_blocker.sinew-tmp"), std::string::npos) << p.path();
  std::filesystem::remove_all(tmp);
  // And a good write produces the OpenSim-named files.
  const auto dir = std::filesystem::temp_directory_path() / "sinew_engine_test_out";
  std::filesystem::remove_all(dir);
  const auto files = engine::writePipelineOutputs(r, dir.string(), false, "{}");
  EXPECT_TRUE(std::filesystem::exists(dir / "inverse_dynamics.sto"));
  EXPECT_TRUE(std::filesystem::exists(dir / "arm26_MuscleAnalysis_MomentArm_r_elbow_flex.sto"));
  EXPECT_TRUE(std::filesystem::exists(dir / "JointReaction_ReactionLoads.sto"));
  const auto back = models::readStorage((dir / "JointReaction_ReactionLoads.sto").string());
  EXPECT_EQ(back.labels[0], "offset_on_base_in_ground_fx");
  EXPECT_EQ(back.rows(), r.reactions.rows());
  std::filesystem::remove_all(dir);
}

TEST(Arm26Validation, WrappedMomentArmsAndPowerAreExact) {
  // At elbow 100 deg TRIlong/TRIlat/TRImed touch TRI and BIClong wraps BIClonghh:
  // moment arms (Eq. 81 with unit speeds) against central differences of L(q), and
  // the power of the force element against -T . Ldot.
  const auto model = models::readOsim(kArm26 + "arm26.osim");
  engine::Engine e(model);
  Eigen::VectorXd q(2), u(2);
  q << 20 * kDeg, 100 * kDeg;
  u << 0.7, -1.9;
  e.setFrame(0, q, u);
  int wrapped = 0;
  for (int i = 0; i < e.numMuscles(); ++i)
    for (bool c : e.pathDiagnostics(i).in_contact) wrapped += c ? 1 : 0;
  ASSERT_GE(wrapped, 4);
  const Eigen::MatrixXd R = e.momentArms();
  const Eigen::VectorXd Ldot = e.muscleLengtheningSpeeds();
  const double h = 1e-5;
  for (int j = 0; j < 2; ++j) {
    Eigen::VectorXd qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    e.setFrame(0, qp, Eigen::VectorXd::Zero(2));
    const Eigen::VectorXd Lp = e.muscleLengths();
    e.setFrame(0, qm, Eigen::VectorXd::Zero(2));
    const Eigen::VectorXd Lm = e.muscleLengths();
    for (int i = 0; i < e.numMuscles(); ++i)
      EXPECT_NEAR(-(Lp[i] - Lm[i]) / (2 * h), R(j, i), 1e-8) << e.muscleNames()[i] << " / " << e.coordinateNames()[j];
  }
  e.setFrame(0, q, u);
  Eigen::VectorXd T(6);
  T << 100, 200, 150, 300, 80, 400;
  e.setMuscleTensions(T);
  const auto& s = e.state();
  e.system().realize(s, SimTK::Stage::Dynamics);
  const auto& all = e.system().getRigidBodyForces(s, SimTK::Stage::Dynamics);
  const auto& grav = e.assembly().gravity().getBodyForces(s);
  double P = 0;
  for (int b = 0; b < e.matter().getNumBodies(); ++b) {
    const SimTK::SpatialVec F = all[b] - grav[b];
    const auto& V = e.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(b)).getBodyVelocity(s);
    P += ~F[0] * V[0] + ~F[1] * V[1];
  }
  const double expected = -T.dot(Ldot);
  EXPECT_GT(std::abs(expected), 1.0);
  EXPECT_NEAR(P, expected, 1e-9 * std::abs(expected));
  EXPECT_LT((Ldot + R.transpose() * u).norm(), 1e-12);
}

TEST(Arm26Validation, ResetWarmStartsMakesAFrameIndependentOfTheLastOne) {
  // Engine::resetWarmStarts: after it, a frame gives what a fresh engine gives,
  // whatever frame came before (sampled targets must not depend on their order).
  const auto model = models::readOsim(kArm26 + "arm26.osim");
  engine::Engine fresh(model), used(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(2);
  Eigen::VectorXd q(2), before(2);
  int compared = 0;
  // The first pair: without the reset, BIClong takes its other geodesic over the
  // ellipsoid BIClonghh (shoulder moment arm -10.5 mm instead of +19.1 mm, measured).
  for (const auto& [qs, qe, bs, be] : {std::array<double, 4>{-1.1186, 1.1587, 2.7168, 1.7639}, {-1.29, 0.39, 0.5, 2.0},
                                       {0.3, 1.2, -1.5, 0.1}, {2.6, 1.0, -1.0, 2.2}}) {
    q << qs, qe;
    before << bs, be;
    fresh.resetWarmStarts();
    fresh.setFrame(0, q, zero);
    used.setFrame(0, before, zero);
    used.resetWarmStarts();
    used.setFrame(0, q, zero);
    for (int m = 0; m < fresh.numMuscles(); ++m) {
      ASSERT_TRUE(fresh.pathDiagnostics(m).converged) << fresh.muscleNames()[m];
      EXPECT_EQ(fresh.pathDiagnostics(m).in_contact, used.pathDiagnostics(m).in_contact) << fresh.muscleNames()[m];
      for (int j = 0; j < 2; ++j) {
        EXPECT_NEAR(fresh.momentArms()(j, m), used.momentArms()(j, m), 1e-9) << fresh.muscleNames()[m] << " q " << qs;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, 4 * 2 * fresh.numMuscles());
}

namespace {
// arm26's two coordinates and TRIlong in an engine (tri = -1 if missing).
struct TrilongIndices {
  int shoulder, elbow, tri = -1;
  explicit TrilongIndices(const engine::Engine& e)
      : shoulder(e.assembly().findCoordinate("r_shoulder_elev")), elbow(e.assembly().findCoordinate("r_elbow_flex")) {
    for (int i = 0; i < e.numMuscles(); ++i)
      if (e.muscleNames()[i] == "TRIlong") tri = i;
  }
};
}  // namespace

TEST(Arm26Validation, OneSidedTrilongglenWrapsOnItsQuadrantSideOnly) {
  // EngineOptions::one_sided_cylinders. TRIlongglen (radius 3 mm, quadrant x) at shoulder 1.9..2.4 rad, elbow 2.1,
  // each configuration solved cold: the straight line passes within 1 mm of the
  // axis, so NGV alone found the wrap around either side (the shoulder moment arm
  // jumped by ~1 mm between neighbouring angles, measured before the one-sided
  // rule). OpenSim wraps around +x only: every contact must wind as
  // openSimCylinderWrapSide says and the moment arm must be smooth in q.
  const auto model = models::readOsim(kArm26 + "arm26.osim");
  engine::EngineOptions options;
  options.one_sided_cylinders = true;
  engine::Engine e(model, options);
  const TrilongIndices ix(e);
  const int shoulder = ix.shoulder, elbow = ix.elbow, tri = ix.tri;
  ASSERT_GE(tri, 0);
  const int n = 40;
  std::vector<double> r;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(e.numCoordinates()), u = q;
  for (int k = 0; k <= n; ++k) {
    q[shoulder] = 1.9 + 0.5 * k / n;
    q[elbow] = 2.1;
    e.resetWarmStarts();
    e.setFrame(0, q, u);
    const auto& d = e.pathDiagnostics(tri);
    ASSERT_TRUE(d.converged) << d.message;
    EXPECT_EQ(d.message.find("against its quadrant"), std::string::npos) << "q " << q[shoulder] << ": " << d.message;
    r.push_back(e.momentArms()(shoulder, tri));
  }
  double worst = 0;  // second differences of a smooth r(q) at step 0.0125 rad
  for (int k = 1; k < n; ++k) worst = std::max(worst, std::abs(r[k + 1] - 2 * r[k] + r[k - 1]));
  RecordProperty("max_second_difference_m", sci(worst));
  EXPECT_LT(worst, 1e-5) << "a jump between wrap sides is ~1e-3 m";
  EXPECT_GT(r.back() - r.front(), 5e-3);  // measured: -1.2 mm -> 13.1 mm
}

TEST(Arm26Validation, OneSidedWrapOverATinyCylinderStaysOnItsSide) {
  // A calibrated arm26 (calibrate, target seed 1, written .osim): TRIlong's
  // TRIlongglen became a 1.43 mm cylinder (quadrant x) and TRIlonghh left its path.
  // At shoulder -100..-60 deg (elbow 90 deg), each configuration solved cold, NGV
  // from the mid-arc hint ended at max_iterations on the wrong side (moment arm
  // 41.5 mm at -85 deg between 17 and 13 mm) or let the forced contact go (38.6 mm
  // at -95 deg between 29 and 21), measured before the engine solved such
  // segments again from the closed-form wrap of OpenSim's side. The moment arm must
  // be smooth in q and every solve converged on the quadrant's side.
  auto model = models::readOsim(kArm26 + "arm26.osim");
  for (auto& w : model.wrap_objects)
    if (w.name == "TRIlongglen") {
      w.translation = {-0.064010840422546109, -0.0064403542667698386, 0.1407643697968266};
      w.xyz_body_rotation = {0.61594179172675823, -3.4162489834917413, 2.3015091940883075};
      w.radius = 0.0014295797844119844;
      w.length = 0.1;
    }
  for (auto& m : model.muscles)
    if (m.name == "TRIlong") {
      m.path[0].location = {-0.081087308548027759, -0.0048777736645815653, 0.14526999491173306};
      m.path[1].location = {-0.02799145711489957, -0.062425411257562742, -0.070161340285861434};
      m.wraps.erase(std::remove_if(m.wraps.begin(), m.wraps.end(),
                                   [](const models::PathWrap& w) { return w.wrap_object == "TRIlonghh"; }),
                    m.wraps.end());
    }
  engine::EngineOptions options;
  options.one_sided_cylinders = true;
  engine::Engine e(model, options);
  const TrilongIndices ix(e);
  ASSERT_GE(ix.tri, 0);
  const double deg = 3.14159265358979323846 / 180;
  const int n = 40;
  std::vector<double> r, L;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(e.numCoordinates()), u = q;
  for (int k = 0; k <= n; ++k) {
    q[ix.shoulder] = (-100.0 + 40.0 * k / n) * deg;
    q[ix.elbow] = 90 * deg;
    e.resetWarmStarts();
    e.setFrame(0, q, u);
    const auto& d = e.pathDiagnostics(ix.tri);
    ASSERT_TRUE(d.converged) << q[ix.shoulder] << ": " << d.message;
    EXPECT_EQ(d.message.find("against its quadrant"), std::string::npos) << q[ix.shoulder] << ": " << d.message;
    r.push_back(e.momentArms()(ix.shoulder, ix.tri));
    L.push_back(e.muscleLengths()[ix.tri]);
  }
  double worst = 0, worst_fd = 0;  // second differences of a smooth r(q) at step 1 deg; r against -dL/dq
  for (int k = 1; k < n; ++k) {
    worst = std::max(worst, std::abs(r[k + 1] - 2 * r[k] + r[k - 1]));
    worst_fd = std::max(worst_fd, std::abs(r[k] + (L[k + 1] - L[k - 1]) / (2 * deg)));
  }
  RecordProperty("max_second_difference_m", sci(worst));
  RecordProperty("max_moment_arm_minus_central_difference_m", sci(worst_fd));
  EXPECT_LT(worst, 2e-4) << "the wrong side is ~2e-2 m away";
  EXPECT_LT(worst_fd, 1e-4);
  EXPECT_GT(r.front() - r.back(), 20e-3);  // measured: 29.3 mm at -100 deg, falling through 0 near -66 deg
}

TEST(Arm26Validation, OneSidedRuleMakesTrilongLengthJumpAsOpenSimDoes) {
  // Why EngineOptions::one_sided_cylinders is off by default: warm sweep of the
  // shoulder over -0.5..0 rad (elbow 0.7). TRIlong's path end on the humerus
  // crosses TRIlongglen's x = 0 plane while the line passes the -x side; OpenSim's
  // rule starts a wrap around +x there, so the length jumps (2.2 mm, measured);
  // with the quadrant as a hint the length stays continuous (dL = -r dq).
  const auto model = models::readOsim(kArm26 + "arm26.osim");
  auto worstJump = [&](bool one_sided) {
    engine::EngineOptions options;
    options.one_sided_cylinders = one_sided;
    engine::Engine e(model, options);
    const TrilongIndices ix(e);
    const int shoulder = ix.shoulder, elbow = ix.elbow, tri = ix.tri;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(e.numCoordinates()), u = q;
    const int n = 200;
    const double h = 0.5 / n;
    double worst = 0, L_prev = 0, r_prev = 0;
    for (int k = 0; k <= n; ++k) {
      q[shoulder] = -0.5 + k * h;
      q[elbow] = 0.7;
      e.setFrame(0, q, u);
      const double L = e.muscleLengths()[tri], r = e.momentArms()(shoulder, tri);
      if (k > 0) worst = std::max(worst, std::abs(L - L_prev + 0.5 * h * (r + r_prev)));
      L_prev = L;
      r_prev = r;
    }
    return worst;
  };
  const double hinted = worstJump(false), one_sided = worstJump(true);
  RecordProperty("hint_worst_step_m", sci(hinted));
  RecordProperty("one_sided_worst_step_m", sci(one_sided));
  EXPECT_LT(hinted, 1e-6);
  EXPECT_GT(one_sided, 1e-3);
}
