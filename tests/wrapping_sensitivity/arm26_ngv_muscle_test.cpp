// Engine-free NGV moment-arm rows of arm26 muscles (engine/ngv_muscle.hpp +
// wrapping/muscle_sensitivity.hpp): equal to the Simbody engine's moment arms and
// lengths, and their parameter derivatives equal central differences of
// re-evaluated (re-solved) paths.
#include "../common/finite_difference.hpp"

#include <sinew/engine/engine.hpp>
#include <sinew/engine/ngv_muscle.hpp>
#include <sinew/models/model.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

using namespace sinew;

namespace {

const std::string kArm26 = std::string(SINEW_DATA_DIR) + "/arm26/arm26.osim";

std::vector<Eigen::Vector2d> configurations() {
  return {{0.0, 0.1}, {0.3, 0.6}, {0.8, 1.2}, {-0.4, 1.9}, {1.5, 0.3}};
}

TEST(Arm26NgvMuscle, MomentArmsAndLengthsEqualTheEngine) {
  const models::Model model = models::readOsim(kArm26);
  engine::Engine e(model);
  const auto& enames = e.coordinateNames();
  double worst_r = 0, worst_l = 0;
  for (int i = 0; i < e.numMuscles(); ++i) {
    const std::string& name = e.muscleNames()[std::size_t(i)];
    std::vector<std::string> qnames;
    wrapping::MuscleSensitivityEvaluator ev(engine::describeNgvMuscle(model, name, &qnames));
    ASSERT_EQ(qnames.size(), enames.size());
    for (const Eigen::Vector2d& qv : configurations()) {
      Eigen::VectorXd q(2), u = Eigen::VectorXd::Zero(2);
      q << qv[0], qv[1];
      e.setFrame(0, q, u);
      const wrapping::MuscleSensitivity s = ev.evaluate(q, {});
      EXPECT_TRUE(s.ok) << name << ": " << s.message;
      for (std::size_t j = 0; j < qnames.size(); ++j) {
        ASSERT_EQ(qnames[j], enames[j]);
        const double r_engine = e.momentArms()(Eigen::Index(j), i);
        EXPECT_NEAR(s.moment_arm[Eigen::Index(j)], r_engine, 1e-9) << name << " " << qnames[j] << " q " << qv.transpose();
        worst_r = std::max(worst_r, std::abs(s.moment_arm[Eigen::Index(j)] - r_engine));
      }
      EXPECT_NEAR(s.length, e.muscleLengths()[i], 1e-10) << name;
      worst_l = std::max(worst_l, std::abs(s.length - e.muscleLengths()[i]));
    }
  }
  std::printf("arm26, 6 muscles x 5 configurations: |r - r_engine| <= %.2e m, |L - L_engine| <= %.2e m\n", worst_r,
              worst_l);
}

// Numeric ellipsoids shot at tight tolerance so that the FD oracle resolves 1e-6.
wrapping::MuscleDescription tighten(wrapping::MuscleDescription d) {
  wrapping::NumericShootOptions no;
  no.rel_tol = 1e-13;
  no.abs_tol = 1e-15;
  for (auto& o : d.obstacles)
    if (const auto* el = dynamic_cast<const wrapping::EllipsoidSurface*>(o.surface.get()))
      o.surface = std::make_shared<wrapping::EllipsoidSurface>(el->radii(), no);
  return d;
}

void checkMuscle(const std::string& name, const Eigen::Vector2d& qv, double h, double tol) {
  const models::Model model = models::readOsim(kArm26);
  const wrapping::MuscleDescription d = tighten(engine::describeNgvMuscle(model, name));
  const std::vector<wrapping::MuscleParameter> params = wrapping::allMuscleParameters(d);
  const Eigen::VectorXd theta0 = wrapping::getMuscleParameterValues(d, params);
  wrapping::MuscleSensitivityEvaluator ev(d);
  Eigen::VectorXd q(2);
  q << qv[0], qv[1];
  const wrapping::MuscleSensitivity s = ev.evaluate(q, params);
  ASSERT_TRUE(s.ok) << s.message;
  int contacts = 0;
  for (bool c : s.in_contact) contacts += c ? 1 : 0;
  Eigen::MatrixXd A(3, Eigen::Index(params.size()));
  A.row(0) = s.dlength;
  A.bottomRows(2) = s.dmoment_arm;
  const wrapping::testing::Residual f = [&](int p, double h) {
    Eigen::VectorXd th = theta0;
    th[p] += h;
    wrapping::MuscleSensitivityEvaluator e2 = ev;  // warm starts of the base solve
    e2.setDescription(wrapping::withMuscleParameterValues(d, params, th));
    const wrapping::MuscleSensitivity r = e2.evaluate(q, {});
    EXPECT_TRUE(r.ok) << name << ": " << r.message;
    EXPECT_EQ(r.in_contact, s.in_contact) << name << ": contact set changed under the FD step";
    Eigen::VectorXd y(3);
    y << r.length, r.moment_arm;
    return y;
  };
  wrapping::testing::expectMatchesFiniteDifference(A, f, h, tol, name);
  const Eigen::MatrixXd fd = wrapping::testing::finiteDifference(f, int(A.cols()), h);
  double worst = 0;
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    const double scale = std::max(A.col(j).lpNorm<Eigen::Infinity>(), 1e-3 * A.lpNorm<Eigen::Infinity>());
    worst = std::max(worst, (A.col(j) - fd.col(j)).lpNorm<Eigen::Infinity>() / scale);
  }
  std::printf("%s at q = (%.2f, %.2f): %zu parameters, %d contacts, worst relative error %.2e\n", name.c_str(), qv[0],
              qv[1], params.size(), contacts, worst);
  EXPECT_GT(contacts, 0) << name << ": test configuration should wrap";
}

// FD steps [m or rad]: arm26 sizes are 3-35 mm. BIClong's short contact on its
// 20 mm ellipsoid is strongly curved in theta (FD truncation 4e-6 at h = 1e-6,
// 4e-8 at 1e-7), so it gets the smaller step.
TEST(Arm26NgvMuscle, TRIlongDerivativesMatchFiniteDifferences) { checkMuscle("TRIlong", {0.3, 1.2}, 1e-6, 1e-6); }
TEST(Arm26NgvMuscle, BRADerivativesMatchFiniteDifferences) { checkMuscle("BRA", {0.2, 0.3}, 1e-6, 1e-6); }
TEST(Arm26NgvMuscle, BIClongDerivativesMatchFiniteDifferences) { checkMuscle("BIClong", {0.5, 1.0}, 1e-7, 1e-6); }

// The least-squares block: zero residual on targets from the engine itself; after
// moving the parameters, the residual is first-order predicted by the Jacobian.
TEST(Arm26NgvMuscle, MomentArmFitBlock) {
  const models::Model model = models::readOsim(kArm26);
  engine::Engine e(model);
  const int bra = 5;
  ASSERT_EQ(e.muscleNames()[bra], "BRA");
  Eigen::MatrixXd Q(6, 2), T(6, 2);
  for (int n = 0; n < 6; ++n) {
    Q.row(n) << 0.1 * n, 0.3 * n;
    e.setFrame(0, Q.row(n).transpose(), Eigen::VectorXd::Zero(2));
    T.row(n) = e.momentArms().col(bra).transpose();
  }
  T(0, 0) = std::nan("");  // masked row
  const wrapping::MuscleDescription d = engine::describeNgvMuscle(model, "BRA");
  const auto params = wrapping::allMuscleParameters(d);
  wrapping::MuscleSensitivityEvaluator ev(d);
  const wrapping::MomentArmFit f0 = wrapping::calcMomentArmFit(ev, Q, T, params);
  ASSERT_TRUE(f0.ok) << f0.message;
  EXPECT_LT(f0.cost, 1e-24);
  EXPECT_EQ(f0.jacobian.row(0).norm(), 0.0);
  Eigen::VectorXd dth = Eigen::VectorXd::Zero(Eigen::Index(params.size()));
  for (Eigen::Index p = 0; p < dth.size(); ++p) dth[p] = 1e-5 * std::sin(1.0 + double(p));
  ev.setDescription(wrapping::withMuscleParameterValues(d, params, wrapping::getMuscleParameterValues(d, params) + dth));
  const wrapping::MomentArmFit f1 = wrapping::calcMomentArmFit(ev, Q, T, params);
  const Eigen::VectorXd predicted = f0.residual + f0.jacobian * dth;
  EXPECT_GT((f1.residual - f0.residual).norm(), 1e-8);
  EXPECT_LT((f1.residual - predicted).norm(), 1e-3 * (f1.residual - f0.residual).norm());
  EXPECT_THROW(wrapping::calcMomentArmFit(ev, Q, T.leftCols(1), params), wrapping::WrappingError);
}

TEST(Arm26NgvMuscle, ApplyWritesParametersBack) {
  models::Model model = models::readOsim(kArm26);
  const wrapping::MuscleDescription d = engine::describeNgvMuscle(model, "TRIlat");
  const auto params = wrapping::allMuscleParameters(d);
  Eigen::VectorXd th = wrapping::getMuscleParameterValues(d, params);
  th.array() += 1e-3;
  engine::applyNgvMuscle(wrapping::withMuscleParameterValues(d, params, th), "TRIlat", model);
  const wrapping::MuscleDescription d2 = engine::describeNgvMuscle(model, "TRIlat");
  EXPECT_LT((wrapping::getMuscleParameterValues(d2, params) - th).norm(), 1e-15);
}

}  // namespace
