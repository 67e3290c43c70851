// Static optimization with body-actuator columns (PointActuator/TorqueActuator
// reserves), locked coordinates (rows dropped) and coupler folds (OpenSim
// StaticOptimizationTarget: only unconstrained coordinates are constraints).
#include <gtest/gtest.h>

#include <sinew/engine/static_optimization.hpp>

namespace se = sinew::engine;

namespace {

// 3 coordinates, 4 muscles, no bounds active for moderate tau.
se::SOProblem smallProblem() {
  se::SOProblem pb;
  pb.muscle_names = {"m0", "m1", "m2", "m3"};
  pb.coordinate_names = {"q0", "q1", "q2"};
  pb.a_min = Eigen::VectorXd::Constant(4, -10);  // p = 2: negative bounds allowed, keeps the QP bound-free
  pb.a_max = Eigen::VectorXd::Constant(4, 10);
  se::SOFrame f;
  f.time = 0.1;
  f.tau = Eigen::Vector3d(3.0, -2.0, 50.0);
  f.R.resize(3, 4);
  f.R << 0.04, -0.03, 0.02, 0.01,  //
      0.01, 0.02, -0.03, 0.02,     //
      0.05, 0.00, 0.01, -0.02;
  f.f_active = Eigen::Vector4d(500, 400, 300, 200);
  pb.frames = {f};
  return pb;
}

}  // namespace

TEST(StaticOptimizationConstraints, LockedCoordinateRowIsNotAConstraint) {
  se::SOProblem pb = smallProblem();
  // q2 is locked: its large tau (50) must not be matched; without the mask the
  // muscles could only reach it at huge cost.
  pb.equation_rows = {0, 1};
  ASSERT_FALSE(pb.isPlain());
  const se::SOResult res = se::solveStaticOptimization(pb);
  ASSERT_TRUE(res.allOk()) << res.frames[0].message;
  const se::SOFrameResult& fr = res.frames[0];
  EXPECT_EQ(fr.constraint_residual.size(), 2);
  EXPECT_LT(fr.constraint_residual.cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_GT(std::abs(fr.residual[2]), 1.0);  // full residual still reports the locked row
  // Same as solving the 2-row problem directly.
  se::SOProblem direct = smallProblem();
  direct.coordinate_names = {"q0", "q1"};
  direct.frames[0].tau = direct.frames[0].tau.head(2).eval();
  direct.frames[0].R = direct.frames[0].R.topRows(2).eval();
  const se::SOResult ref = se::solveStaticOptimization(direct);
  ASSERT_TRUE(ref.allOk());
  EXPECT_LT((fr.activation - ref.frames[0].activation).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(StaticOptimizationConstraints, CouplerFoldsDependentRowIntoIndependent) {
  se::SOProblem pb = smallProblem();
  // q2 = f(q0) with f'(q0) = 0.7: constraint rows q0 + 0.7 q2, q1.
  pb.equation_rows = {0, 1};
  pb.frames[0].folds = {{2, 0, 0.7}};
  const se::SOResult res = se::solveStaticOptimization(pb);
  ASSERT_TRUE(res.allOk()) << res.frames[0].message;
  const se::SOFrameResult& fr = res.frames[0];
  const Eigen::VectorXd& r = fr.residual;
  EXPECT_NEAR(r[0] + 0.7 * r[2], 0.0, 1e-6);
  EXPECT_NEAR(r[1], 0.0, 1e-6);
  // Closed form (bounds inactive, p = 2) equals the reduced minimum-norm solution.
  const Eigen::VectorXd x = se::minimumNormSolution(pb, pb.frames[0]);
  EXPECT_LT((fr.activation - x.head(4)).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(StaticOptimizationConstraints, BodyActuatorColumnEntersConstraint) {
  se::SOProblem pb = smallProblem();
  pb.frames[0].tau[2] = 0.5;
  se::Reserve fx;
  fx.name = "FX";
  fx.column = 0;
  fx.optimal_force = 100;
  fx.min_control = -1;
  fx.max_control = 1;
  pb.reserves = {fx};
  pb.frames[0].actuator_columns = Eigen::Vector3d(0.2, 0.0, 1.0);  // J^T d per unit force
  ASSERT_FALSE(pb.isPlain());
  const se::SOResult res = se::solveStaticOptimization(pb);
  ASSERT_TRUE(res.allOk()) << res.frames[0].message;
  const se::SOFrameResult& fr = res.frames[0];
  const se::SOFrame& f = pb.frames[0];
  const Eigen::VectorXd lhs = f.R * fr.force + f.actuator_columns.col(0) * fr.reserve_force[0];
  EXPECT_LT((lhs - f.tau).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(fr.reserve_force[0], 100 * fr.reserve_control[0], 1e-12);
  const Eigen::VectorXd x = se::minimumNormSolution(pb, f);
  EXPECT_LT((fr.reserve_control - x.tail(1)).cwiseAbs().maxCoeff(), 1e-5);
}

TEST(StaticOptimizationConstraints, BadColumnsAreRejected) {
  se::SOProblem pb = smallProblem();
  se::Reserve fx;
  fx.name = "FX";
  fx.column = 0;
  pb.reserves = {fx};
  EXPECT_THROW(pb.validate(), se::SOInputError);  // no actuator_columns
  pb.frames[0].actuator_columns = Eigen::Vector3d(0, 0, 1);
  EXPECT_NO_THROW(pb.validate());
  pb.equation_rows = {1, 0};
  EXPECT_THROW(pb.validate(), se::SOInputError);
  pb.equation_rows = {};
  pb.frames[0].folds = {{1, 1, 1.0}};
  EXPECT_THROW(pb.validate(), se::SOInputError);
}
