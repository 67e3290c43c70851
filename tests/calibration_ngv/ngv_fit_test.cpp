// NGV-path calibration (calibration/ngv_fit.hpp): free-parameter choice, the
// Ceres Jacobian against central differences of re-solved paths, recovery of a
// perturbed single-cylinder muscle from noise-free targets, and the written .osim
// reloaded in the engine giving the calibrated paths' moment arms back.
#include "../common/finite_difference.hpp"

#include <sinew/calibration/errors.hpp>
#include <sinew/calibration/ngv_fit.hpp>
#include <sinew/engine/engine.hpp>
#include <sinew/engine/ngv_muscle.hpp>
#include <sinew/models/model.hpp>

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>

#include "calibrate_ngv.hpp"

using namespace sinew;
namespace cal = sinew::calibration;

namespace {

const std::string kArm26 = std::string(SINEW_DATA_DIR) + "/arm26/arm26.osim";

// n configurations uniform over arm26's ranges (seeded) and the engine's moment arms there.
void engineTargets(const models::Model& model, int n, unsigned seed, Eigen::MatrixXd& Q, Eigen::MatrixXd& T,
                   const std::string& muscle) {
  engine::Engine e(model);
  const int mi = int(std::find(e.muscleNames().begin(), e.muscleNames().end(), muscle) - e.muscleNames().begin());
  std::mt19937 rng(seed);
  Q.resize(n, 2);
  T.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    Q(i, 0) = std::uniform_real_distribution<double>(-1.5, 3.1)(rng);
    Q(i, 1) = std::uniform_real_distribution<double>(0.0, 2.26)(rng);
    e.setFrame(0, Q.row(i).transpose(), Eigen::VectorXd::Zero(2));
    T.row(i) = e.momentArms().col(mi).transpose();
  }
}

TEST(NgvFit, FreeParametersAndCrossedCoordinates) {
  const models::Model model = models::readOsim(kArm26);
  struct Expect {
    const char* muscle;
    int dim;
    std::vector<int> coords;
  };
  // BRA: 2 points + TRI (3 translation, 2 angles: the cylinder's own axis is a null
  // direction, radius). TRIlat: p4, p5 + TRI (p1-p4 rigid on the humerus).
  // BICshort: p2, p3, p5, p6 (the base and humerus pairs are rigid).
  for (const Expect& x : {Expect{"BRA", 12, {1}}, Expect{"TRIlat", 12, {1}}, Expect{"BICshort", 12, {0, 1}}}) {
    const wrapping::MuscleDescription d = engine::describeNgvMuscle(model, x.muscle);
    std::vector<std::string> notes;
    const auto P = cal::freeParameters(d, &notes);
    EXPECT_EQ(int(P.size()), x.dim) << x.muscle;
    EXPECT_EQ(cal::crossedCoordinates(d), x.coords) << x.muscle;
    for (const auto& p : P) EXPECT_NE(p.name, "TRI.rot_z") << x.muscle;
  }
  // Fixed parameters change no moment arm: moving TRIlat's p2 leaves every row as is.
  const wrapping::MuscleDescription d = engine::describeNgvMuscle(model, "TRIlat");
  wrapping::MuscleDescription d2 = d;
  d2.points[1].p_B += Eigen::Vector3d(0.004, -0.003, 0.002);
  wrapping::MuscleSensitivityEvaluator e1(d), e2(d2);
  Eigen::VectorXd q(2);
  q << 0.4, 1.3;
  EXPECT_NEAR((e1.evaluate(q, {}).moment_arm - e2.evaluate(q, {}).moment_arm).norm(), 0.0, 1e-12);
}

// Jacobian the Ceres cost function returns (evalNgvResiduals, mm / rad) against
// central differences of re-solved paths, at a perturbed (non-model) parameter set.
void checkJacobian(const std::string& muscle, double tol) {
  const models::Model model = models::readOsim(kArm26);
  const wrapping::MuscleDescription d = engine::describeNgvMuscle(model, muscle);
  Eigen::MatrixXd Q, T;
  engineTargets(model, 6, 3, Q, T, muscle);
  const cal::NgvFitProblem prob = cal::makeNgvFitProblem(d, Q, T);
  Eigen::VectorXd p = prob.p_initial;
  for (int i = 0; i < prob.dim(); ++i) p[i] += (prob.is_angle[std::size_t(i)] ? 0.02 : 1.0) * std::sin(1.0 + i);
  wrapping::MuscleSensitivityEvaluator ev(prob.description);
  const cal::NgvResiduals r = cal::evalNgvResiduals(ev, prob, p, true);
  ASSERT_TRUE(r.ok) << r.message;
  ASSERT_GT(r.res_mm.norm(), 1e-3) << "perturbed parameters should not fit exactly";
  // Step h s_j: s_j = 1 for lengths (h = 1e-3 mm), 0.3 for angles (3e-4 rad: the
  // angle columns are ~10x larger, their FD truncation error at 1e-3 rad is 1e-6).
  const wrapping::testing::Residual f = [&](int j, double h) {
    const double sj = prob.is_angle[std::size_t(j)] ? 0.3 : 1.0;
    Eigen::VectorXd pp = p;
    pp[j] += h * sj;
    wrapping::MuscleSensitivityEvaluator e2 = ev;  // warm starts at p
    const cal::NgvResiduals rr = cal::evalNgvResiduals(e2, prob, pp, false);
    EXPECT_TRUE(rr.ok) << rr.message;
    return Eigen::VectorXd(rr.res_mm / sj);
  };
  wrapping::testing::expectMatchesFiniteDifference(r.jac, f, 1e-3, tol, muscle);
  const Eigen::MatrixXd fd = wrapping::testing::finiteDifference(f, prob.dim(), 1e-3);
  double worst = 0;
  for (Eigen::Index j = 0; j < r.jac.cols(); ++j) {
    const double scale = std::max(r.jac.col(j).lpNorm<Eigen::Infinity>(), 1e-3 * r.jac.lpNorm<Eigen::Infinity>());
    worst = std::max(worst, (r.jac.col(j) - fd.col(j)).lpNorm<Eigen::Infinity>() / scale);
  }
  std::printf("%s: dim %d, %d residuals, worst column-relative |J - FD| %.2e\n", muscle.c_str(), prob.dim(),
              int(r.jac.rows()), worst);
  EXPECT_LT(worst, 10 * tol) << muscle;
}

TEST(NgvFit, JacobianMatchesCentralDifferencesBRA) { checkJacobian("BRA", 1e-6); }
TEST(NgvFit, JacobianMatchesCentralDifferencesTRIlat) { checkJacobian("TRIlat", 1e-6); }

// Invalid trial parameters (negative radius) are a failed evaluation, not NaN.
TEST(NgvFit, InvalidParametersFailCleanly) {
  const models::Model model = models::readOsim(kArm26);
  Eigen::MatrixXd Q, T;
  engineTargets(model, 3, 5, Q, T, "BRA");
  const cal::NgvFitProblem prob = cal::makeNgvFitProblem(engine::describeNgvMuscle(model, "BRA"), Q, T);
  Eigen::VectorXd p = prob.p_initial;
  for (int i = 0; i < prob.dim(); ++i)
    if (prob.params[std::size_t(i)].kind == wrapping::MuscleParameter::Kind::ObstacleDimension) p[i] = -1;
  wrapping::MuscleSensitivityEvaluator ev(prob.description);
  const cal::NgvResiduals r = cal::evalNgvResiduals(ev, prob, p, true);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.message.empty());
  EXPECT_THROW(cal::makeNgvFitProblem(prob.description, Q, T.leftCols(1)), cal::CalibrationError);
}

// Noise-free targets of the model; calibration from random starts (not the model's
// own parameters) recovers the held-out moment arms to < 0.01 mm.
TEST(NgvFit, RecoversPerturbedSingleCylinderMuscle) {
  const models::Model model = models::readOsim(kArm26);
  const wrapping::MuscleDescription d = engine::describeNgvMuscle(model, "BRA");
  Eigen::MatrixXd Q, T, Qv, Tv;
  engineTargets(model, 24, 11, Q, T, "BRA");
  engineTargets(model, 25, 12, Qv, Tv, "BRA");
  const cal::NgvFitProblem prob = cal::makeNgvFitProblem(d, Q, T);
  const cal::NgvFitProblem vprob = cal::makeNgvFitProblem(d, Qv, Tv);
  cal::NgvMultiStartOptions mo;
  mo.starts = 8;
  mo.batch = 2;
  mo.jobs = 2;
  mo.seed = 7;
  const cal::NgvMultiStartResult nms = cal::calibrateNgvMultiStart(prob, mo);
  const cal::MultiStartResult& ms = nms.ms;
  EXPECT_TRUE(nms.consistent);
  EXPECT_TRUE(cal::pathsConsistent(prob, ms.best.p));
  ASSERT_TRUE(std::isfinite(ms.best.cost)) << ms.best.termination;
  EXPECT_GE(ms.best_start, 0) << "the model's own parameters are not a start by default";
  const double moved = (ms.best.p - prob.p_initial).norm();
  const cal::NgvValidation v = cal::validateNgv(vprob, ms.best.p);
  std::printf("BRA: %d starts, J/(N m) %.3g mm^2, |p - p_model| %.3g, validation mean %.3g mm, max %.3g mm, %.2f s\n",
              ms.starts_run, ms.normalized_cost, moved, v.mean_abs_mm[0], v.max_abs_mm, ms.time_s);
  EXPECT_LT(ms.normalized_cost, mo.threshold);
  EXPECT_EQ(v.failed, 0);
  EXPECT_LT(v.mean_abs_mm[0], 0.01);
  EXPECT_LT(v.max_abs_mm, 0.01);
}

// Two muscles sharing the wrap object TRI get different calibrated copies; the
// written .osim in the engine reproduces each description's NGV moment arms.
TEST(NgvFit, WrittenOsimGivesTheCalibratedMomentArmsInTheEngine) {
  const models::Model model = models::readOsim(kArm26);
  std::vector<wrapping::MuscleDescription> out;
  int k = 0;
  for (const char* m : {"BRA", "TRIlat", "TRIlong"}) {
    const wrapping::MuscleDescription d = engine::describeNgvMuscle(model, m);
    Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(1, 2), T = Eigen::MatrixXd::Zero(1, 2);
    const cal::NgvFitProblem prob = cal::makeNgvFitProblem(d, Q, T);
    Eigen::VectorXd p = prob.p_initial;
    for (int i = 0; i < prob.dim(); ++i)
      p[i] += (prob.is_angle[std::size_t(i)] ? 0.03 : 1.5) * std::sin(0.7 * i + k);
    out.push_back(cal::describeAt(prob, p));
    ++k;
  }
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("sinew_ngv_" + std::to_string(::getpid()) + ".osim")).string();
  sinew::calibration::tool::writeNgvCalibratedOsim(kArm26, out, file);
  const models::Model cm = models::readOsim(file);
  std::filesystem::remove(file);
  ASSERT_NE(cm.findWrapObject("TRI_BRA"), nullptr);
  ASSERT_NE(cm.findWrapObject("TRI_TRIlat"), nullptr);
  ASSERT_NE(cm.findWrapObject("TRI"), nullptr);  // TRImed keeps the original
  engine::Engine e(cm), e0(model);
  double worst = 0, changed = 0;
  for (const Eigen::Vector2d& qv : {Eigen::Vector2d(0.1, 0.4), Eigen::Vector2d(0.9, 1.5), Eigen::Vector2d(-0.6, 2.0)}) {
    const Eigen::VectorXd q = qv;
    e.setFrame(0, q, Eigen::VectorXd::Zero(2));
    e0.setFrame(0, q, Eigen::VectorXd::Zero(2));
    for (const auto& d : out) {
      const int mi = int(std::find(e.muscleNames().begin(), e.muscleNames().end(), d.muscle) - e.muscleNames().begin());
      wrapping::MuscleSensitivityEvaluator ev(d);
      const wrapping::MuscleSensitivity s = ev.evaluate(q, {});
      ASSERT_TRUE(s.ok) << d.muscle << ": " << s.message;
      worst = std::max(worst, (s.moment_arm - e.momentArms().col(mi)).lpNorm<Eigen::Infinity>());
      changed = std::max(changed, (e0.momentArms().col(mi) - e.momentArms().col(mi)).lpNorm<Eigen::Infinity>());
    }
    const int med = int(std::find(e.muscleNames().begin(), e.muscleNames().end(), "TRImed") - e.muscleNames().begin());
    EXPECT_NEAR((e0.momentArms().col(med) - e.momentArms().col(med)).norm(), 0.0, 1e-12) << "TRImed untouched";
  }
  std::printf("written .osim in the engine vs calibrated descriptions: %.2e m (parameters moved the arms by %.2e m)\n",
              worst, changed);
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(changed, 1e-4);
}

}  // namespace
