// Static optimization solver on synthetic problems with known solutions:
// closed form (p = 2, no active bound), exhaustive active-set oracle (bounds
// active), stationarity (p = 3), infeasible frames, block vs per-frame solves,
// reserves, bad input.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "sinew/engine/static_optimization.hpp"

namespace se = sinew::engine;

namespace {

constexpr double kTightTol = 1e-10;

se::SOOptions tightOptions() {
  se::SOOptions o;
  o.convergence_tolerance = kTightTol;
  o.constraint_tolerance = 1e-9;
  return o;
}

// arm26-like sizes: 2 coordinates, 6 muscles (3 extensors, 3 flexors), moment
// arms of a few cm, forces of several hundred N.
se::SOProblem arm26LikeProblem(int frames, unsigned seed, double tau_scale = 1.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  se::SOProblem pb;
  pb.muscle_names = {"TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"};
  pb.coordinate_names = {"r_shoulder_elev", "r_elbow_flex"};
  pb.a_min = Eigen::VectorXd::Constant(6, 0.0);
  pb.a_max = Eigen::VectorXd::Constant(6, 1.0);
  const double fmax[6] = {798.52, 624.3, 624.3, 624.3, 435.56, 987.26};
  for (int k = 0; k < frames; ++k) {
    se::SOFrame f;
    f.time = k / 120.0;
    f.R.resize(2, 6);
    for (int i = 0; i < 6; ++i) {
      const double sign = i < 3 ? -1.0 : 1.0;
      f.R(1, i) = sign * (0.01 + 0.03 * u01(rng));
      f.R(0, i) = (i == 0 || i == 3 || i == 4) ? sign * (0.005 + 0.02 * u01(rng)) : 0.0;  // two-joint muscles only
    }
    f.f_active.resize(6);
    for (int i = 0; i < 6; ++i) f.f_active[i] = fmax[i] * (0.6 + 0.4 * u01(rng));
    f.f_passive = Eigen::VectorXd::Zero(6);
    // Feasible by construction: tau is produced by some activation pattern in
    // [0, tau_scale/10] (about a third of the muscles off).
    Eigen::VectorXd a_true(6);
    for (int i = 0; i < 6; ++i) a_true[i] = u01(rng) < 0.3 ? 0.0 : 0.1 * tau_scale * u01(rng);
    // tau = 0 makes a = 0 a doubly degenerate vertex (8 active constraints, all
    // multipliers 0) where an interior-point method stops ~sqrt(tol) away.
    if (a_true.maxCoeff() == 0.0) a_true[5] = 0.05 * tau_scale;
    f.tau = f.R * f.f_active.cwiseProduct(a_true);
    pb.frames.push_back(f);
  }
  return pb;
}

// Exhaustive oracle for p = 2: every assignment of each variable to
// {free, at lower, at upper}; the feasible, bound-respecting candidate of least
// cost. Exact for a strictly convex QP; independent of Ipopt.
Eigen::VectorXd activeSetOracle(const se::SOProblem& pb, const se::SOFrame& fr) {
  const int nm = pb.numMuscles();
  const int nr = static_cast<int>(pb.reserves.size());
  const int n = nm + nr;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(fr.tau.size(), n);
  A.leftCols(nm) = fr.R * fr.f_active.asDiagonal();
  Eigen::VectorXd lo(n), hi(n);
  lo.head(nm) = pb.a_min;
  hi.head(nm) = pb.a_max;
  for (int r = 0; r < nr; ++r) {
    A(pb.reserves[r].coordinate, nm + r) = pb.reserves[r].optimal_force;
    lo[nm + r] = pb.reserves[r].min_control;
    hi[nm + r] = pb.reserves[r].max_control;
  }
  Eigen::VectorXd b = fr.tau - fr.R * fr.f_passive;
  double best = std::numeric_limits<double>::infinity();
  Eigen::VectorXd best_x;
  int combos = 1;
  for (int i = 0; i < n; ++i) combos *= 3;
  for (int c = 0; c < combos; ++c) {
    Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
    std::vector<int> free_idx;
    int code = c;
    bool usable = true;
    for (int i = 0; i < n; ++i, code /= 3) {
      const int s = code % 3;
      if (s == 0) free_idx.push_back(i);
      else if (s == 1) x[i] = lo[i];
      else x[i] = hi[i];
      if (s != 0 && !std::isfinite(x[i])) usable = false;
    }
    if (!usable) continue;
    Eigen::VectorXd rhs = b - A * x;
    Eigen::MatrixXd Af(A.rows(), free_idx.size());
    for (size_t j = 0; j < free_idx.size(); ++j) Af.col(j) = A.col(free_idx[j]);
    if (!free_idx.empty()) {
      const Eigen::VectorXd xf = Af.transpose() * (Af * Af.transpose()).completeOrthogonalDecomposition().solve(rhs);
      for (size_t j = 0; j < free_idx.size(); ++j) x[free_idx[j]] = xf[j];
    }
    if ((A * x - b).cwiseAbs().maxCoeff() > 1e-9) continue;
    if (((x - lo).array() < -1e-12).any() || ((x - hi).array() > 1e-12).any()) continue;
    const double cost = x.squaredNorm();
    if (cost < best) {
      best = cost;
      best_x = x;
    }
  }
  return best_x;
}

Eigen::VectorXd stacked(const se::SOFrameResult& r) {
  Eigen::VectorXd x(r.activation.size() + r.reserve_control.size());
  x << r.activation, r.reserve_control;
  return x;
}

TEST(StaticOptimization, MatchesClosedFormWhenNoBoundIsActive) {
  se::SOProblem pb = arm26LikeProblem(30, 1u, 0.3);
  pb.a_min.setConstant(-10.0);  // no bound can be active: the closed form is the solution
  pb.a_max.setConstant(10.0);
  for (auto& f : pb.frames) f.f_passive << 5, 3, 2, 4, 1, 6;  // passive forces move to the right side
  for (const se::SOSolver solver : {se::SOSolver::Automatic, se::SOSolver::Ipopt}) {
    se::SOOptions options = tightOptions();
    options.solver = solver;
    const se::SOResult res = se::solveStaticOptimization(pb, options);
    ASSERT_TRUE(res.allOk());
    // Ipopt: one block NLP for all frames; default: the exact QP, Ipopt never started.
    EXPECT_EQ(res.ipopt_calls, solver == se::SOSolver::Ipopt ? 1 : 0);
    EXPECT_EQ(res.qp_frames, solver == se::SOSolver::Ipopt ? 0 : 30);
    for (size_t k = 0; k < pb.frames.size(); ++k) {
      const se::SOFrame& f = pb.frames[k];
      // x = Aᵀ(AAᵀ)⁻¹b written out independently of minimumNormSolution.
      const Eigen::MatrixXd A = f.R * f.f_active.asDiagonal();
      const Eigen::VectorXd b = f.tau - f.R * f.f_passive;
      const Eigen::VectorXd a = A.transpose() * (A * A.transpose()).ldlt().solve(b);
      EXPECT_LT((res.frames[k].activation - a).cwiseAbs().maxCoeff(), 1e-6) << "frame " << k;
      EXPECT_LT((se::minimumNormSolution(pb, f) - a).cwiseAbs().maxCoeff(), 1e-12);
      EXPECT_LT(res.frames[k].constraint_violation, 1e-9);
      EXPECT_NEAR(res.frames[k].cost, a.squaredNorm(), 1e-8);
      // Reported tendon force includes the passive part.
      EXPECT_LT((res.frames[k].force - (a.cwiseProduct(f.f_active) + f.f_passive)).cwiseAbs().maxCoeff(), 1e-6);
    }
  }
}

TEST(StaticOptimization, MatchesExhaustiveOracleWithActiveBounds) {
  se::SOProblem pb = arm26LikeProblem(12, 2u, 8.0);
  const se::SOResult res = se::solveStaticOptimization(pb, tightOptions());
  ASSERT_TRUE(res.allOk());
  int frames_with_active_bound = 0;
  for (size_t k = 0; k < pb.frames.size(); ++k) {
    const Eigen::VectorXd x_ref = activeSetOracle(pb, pb.frames[k]);
    ASSERT_EQ(x_ref.size(), 6);
    EXPECT_LT((res.frames[k].activation - x_ref).cwiseAbs().maxCoeff(), 1e-6) << "frame " << k;
    if ((x_ref.array() <= 1e-12).any()) ++frames_with_active_bound;
    // The unbounded closed form would break the bounds in those frames.
  }
  EXPECT_GT(frames_with_active_bound, 6);  // the test really exercises active bounds
}

TEST(StaticOptimization, UpperBoundActive) {
  se::SOProblem pb = arm26LikeProblem(1, 3u);
  Eigen::VectorXd a_true(6);
  a_true << 0.1, 0, 0, 0.05, 0.3, 0.3;  // feasible under the cap below
  pb.frames[0].tau = pb.frames[0].R * pb.frames[0].f_active.cwiseProduct(a_true);
  ASSERT_GT(activeSetOracle(pb, pb.frames[0])[3], 0.06) << "precondition: uncapped optimum above the cap";
  pb.a_max << 1, 1, 1, 0.05, 1, 1;  // cap BIClong so the cap binds
  const se::SOResult res = se::solveStaticOptimization(pb, tightOptions());
  ASSERT_TRUE(res.allOk()) << res.frames[0].message;
  const Eigen::VectorXd x_ref = activeSetOracle(pb, pb.frames[0]);
  EXPECT_NEAR(x_ref[3], 0.05, 1e-12);
  EXPECT_LT((res.frames[0].activation - x_ref).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(StaticOptimization, ExponentThreeSatisfiesStationarity) {
  se::SOProblem pb = arm26LikeProblem(8, 4u, 0.5);
  pb.exponent = 3;
  pb.a_min.setConstant(-10.0);  // interior solution: stationarity holds without bound multipliers
  pb.a_max.setConstant(10.0);
  const se::SOResult res = se::solveStaticOptimization(pb, tightOptions());
  ASSERT_TRUE(res.allOk()) << res.frames[res.failed_frames[0]].message;
  for (size_t k = 0; k < pb.frames.size(); ++k) {
    const se::SOFrame& f = pb.frames[k];
    const Eigen::VectorXd& a = res.frames[k].activation;
    // KKT without active bounds: 3 |a_i| a_i = (Aᵀ λ)_i for some λ (least squares).
    const Eigen::MatrixXd A = f.R * f.f_active.asDiagonal();
    const Eigen::VectorXd grad = 3.0 * a.cwiseAbs().cwiseProduct(a);
    const Eigen::VectorXd lambda = A.transpose().colPivHouseholderQr().solve(grad);
    EXPECT_LT((A.transpose() * lambda - grad).norm(), 1e-6 * grad.norm()) << "frame " << k;
    // And it differs from the p = 2 solution (the exponent is really used).
    EXPECT_GT((a - se::minimumNormSolution(pb, f)).norm(), 1e-4);
  }
}

TEST(StaticOptimization, BlockSolveEqualsPerFrameSolves) {
  const se::SOProblem pb = arm26LikeProblem(40, 5u, 6.0);
  se::SOOptions block = tightOptions();
  block.solver = se::SOSolver::Ipopt;  // the block mechanics of the Ipopt path
  se::SOOptions single = block;
  single.frames_per_block = 1;
  se::SOOptions chunks = block;
  chunks.frames_per_block = 7;
  const se::SOResult rb = se::solveStaticOptimization(pb, block);
  const se::SOResult rs = se::solveStaticOptimization(pb, single);
  const se::SOResult rc = se::solveStaticOptimization(pb, chunks);
  ASSERT_TRUE(rb.allOk() && rs.allOk() && rc.allOk());
  EXPECT_EQ(rb.ipopt_calls, 1);
  EXPECT_EQ(rs.ipopt_calls, 40);
  EXPECT_EQ(rc.ipopt_calls, 6);
  for (size_t k = 0; k < pb.frames.size(); ++k) {
    // Each within 1e-6 of the exact solution, hence within 2e-6 of each other.
    const Eigen::VectorXd exact = activeSetOracle(pb, pb.frames[k]);
    EXPECT_LT((rb.frames[k].activation - exact).cwiseAbs().maxCoeff(), 1e-6) << k;
    EXPECT_LT((rs.frames[k].activation - exact).cwiseAbs().maxCoeff(), 1e-6) << k;
    EXPECT_LT((rc.frames[k].activation - exact).cwiseAbs().maxCoeff(), 1e-6) << k;
    EXPECT_LT((rb.frames[k].activation - rs.frames[k].activation).cwiseAbs().maxCoeff(), 2e-6) << k;
  }
}

TEST(StaticOptimization, ColdStartReachesSameSolution) {
  const se::SOProblem pb = arm26LikeProblem(10, 6u, 6.0);
  se::SOOptions cold = tightOptions();
  cold.warm_start = false;
  const se::SOResult rw = se::solveStaticOptimization(pb, tightOptions());
  const se::SOResult rc = se::solveStaticOptimization(pb, cold);
  ASSERT_TRUE(rw.allOk() && rc.allOk());
  for (size_t k = 0; k < pb.frames.size(); ++k)
    EXPECT_LT((rw.frames[k].activation - rc.frames[k].activation).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(StaticOptimization, InfeasibleFrameIsReportedAndIsolated) {
  se::SOProblem pb = arm26LikeProblem(16, 7u, 4.0);
  // Frame 5 asks for far more elbow flexion moment than all flexors at full activation give.
  const se::SOFrame& f5 = pb.frames[5];
  double capacity = 0;
  for (int i = 0; i < 6; ++i) capacity += std::max(0.0, f5.R(1, i)) * f5.f_active[i];
  pb.frames[5].tau[1] = 3.0 * capacity;
  const se::SOResult res = se::solveStaticOptimization(pb, tightOptions());
  ASSERT_EQ(res.failed_frames, std::vector<int>{5});
  const se::SOFrameResult& bad = res.frames[5];
  EXPECT_FALSE(bad.ok);
  EXPECT_TRUE(bad.solved_alone);
  EXPECT_GT(bad.constraint_violation, capacity);  // at least 2× capacity short
  EXPECT_NE(bad.message.find("r_elbow_flex"), std::string::npos) << bad.message;
  EXPECT_NE(bad.message.find("frame 5"), std::string::npos) << bad.message;
  EXPECT_TRUE(bad.activation.allFinite());
  EXPECT_TRUE(bad.force.allFinite());
  EXPECT_TRUE((bad.activation.array() >= 0.0).all() && (bad.activation.array() <= 1.0).all());
  // The others still solved correctly, equal to their per-frame solutions.
  se::SOOptions single = tightOptions();
  single.frames_per_block = 1;
  const se::SOResult rs = se::solveStaticOptimization(pb, single);
  for (size_t k = 0; k < pb.frames.size(); ++k) {
    if (k == 5) continue;
    EXPECT_TRUE(res.frames[k].ok) << res.frames[k].message;
    EXPECT_LT((res.frames[k].activation - rs.frames[k].activation).cwiseAbs().maxCoeff(), 1e-6) << k;
  }
}

TEST(StaticOptimization, ReserveCarriesUncoveredCoordinate) {
  se::SOProblem pb = arm26LikeProblem(5, 8u);
  for (auto& f : pb.frames) f.R.row(0).setZero();  // no muscle crosses the shoulder
  pb.reserves = {{"r_shoulder_elev_reserve", 0, 10.0, -1e3, 1e3}, {"r_elbow_flex_reserve", 1, 1.0, -1e3, 1e3}};
  const se::SOResult res = se::solveStaticOptimization(pb, tightOptions());
  ASSERT_TRUE(res.allOk());
  for (size_t k = 0; k < pb.frames.size(); ++k) {
    const auto& r = res.frames[k];
    EXPECT_NEAR(r.reserve_force[0], pb.frames[k].tau[0], 1e-7);     // shoulder reserve does it all
    EXPECT_NEAR(r.reserve_control[0], pb.frames[k].tau[0] / 10.0, 1e-8);
    EXPECT_LT((stacked(r) - activeSetOracle(pb, pb.frames[k])).cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_GT(std::abs(r.reserve_control[1]), 1e-6);  // elbow reserve shares the elbow moment
  }
}

TEST(StaticOptimization, ReserveBoundsAreRespected) {
  se::SOProblem pb = arm26LikeProblem(3, 9u);
  pb.reserves = {{"r_elbow_flex_reserve", 1, 1.0, -0.2, 0.2}};
  pb.a_max.setConstant(0.02);  // weak muscles: the reserve saturates
  const se::SOResult res = se::solveStaticOptimization(pb, tightOptions());
  for (size_t k = 0; k < pb.frames.size(); ++k) {
    const auto& r = res.frames[k];
    EXPECT_LE(std::abs(r.reserve_control[0]), 0.2 + 1e-12);
    if (r.ok) {
      EXPECT_LT((stacked(r) - activeSetOracle(pb, pb.frames[k])).cwiseAbs().maxCoeff(), 1e-6);
    }
  }
}

TEST(StaticOptimization, BadInputThrowsNamedError) {
  se::SOProblem pb = arm26LikeProblem(4, 10u);
  pb.frames[3].R.resize(2, 5);
  try {
    se::solveStaticOptimization(pb);
    FAIL() << "expected SOInputError";
  } catch (const se::SOInputError& e) {
    EXPECT_NE(std::string(e.what()).find("frame 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("2x6"), std::string::npos) << e.what();
  }
  pb = arm26LikeProblem(2, 10u);
  pb.frames[1].tau[0] = std::nan("");
  EXPECT_THROW(se::solveStaticOptimization(pb), se::SOInputError);
  pb = arm26LikeProblem(2, 10u);
  pb.reserves = {{"bogus_reserve", 7, 1.0, -1, 1}};
  try {
    se::solveStaticOptimization(pb);
    FAIL() << "expected SOInputError";
  } catch (const se::SOInputError& e) {
    EXPECT_NE(std::string(e.what()).find("bogus_reserve"), std::string::npos) << e.what();
  }
  pb = arm26LikeProblem(2, 10u);
  pb.a_min[2] = 2.0;
  EXPECT_THROW(se::solveStaticOptimization(pb), se::SOInputError);
  se::SOOptions bad;
  bad.convergence_tolerance = 0;
  EXPECT_THROW(se::solveStaticOptimization(arm26LikeProblem(1, 1u), bad), se::SOInputError);
}

TEST(StaticOptimization, DefaultToleranceIsCloseToTightSolution) {
  // OpenSim's convergence criterion 1e-4 (our default) still gives activations
  // within 1e-2 of the tight solution on arm26-sized frames (measured up to
  // 5.5e-3: weakly active bounds sit at about mu/z off zero), inside the 0.025
  // RMS validation tolerance.
  const se::SOProblem pb = arm26LikeProblem(20, 11u, 6.0);
  const se::SOResult rd = se::solveStaticOptimization(pb);
  const se::SOResult rt = se::solveStaticOptimization(pb, tightOptions());
  ASSERT_TRUE(rd.allOk() && rt.allOk());
  for (size_t k = 0; k < pb.frames.size(); ++k) {
    EXPECT_LT((rd.frames[k].activation - rt.frames[k].activation).cwiseAbs().maxCoeff(), 1e-2);
    EXPECT_LT(rd.frames[k].constraint_violation, 1e-6);
  }
}

}  // namespace
