// The exact p = 2 static-optimization QP (so_qp.hpp): KKT conditions checked
// independently of the solver on random feasible QPs (general diagonal Hessian,
// linear term, infinite and equal bounds); against Ipopt on random gait-sized SO
// problems; infeasible problems certified and handed to Ipopt; warm starts.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "sinew/engine/so_qp.hpp"
#include "sinew/engine/static_optimization.hpp"

namespace se = sinew::engine;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// KKT residuals recomputed here, relative as in QPOptions::kkt_tolerance (1e-10) with
// headroom for the rounding of this file's own products.
constexpr double kKktCheck = 1e-9;

struct Kkt {
  double primal = 0, stationarity = 0, sign = 0, bounds = 0;
};

// Independent KKT check of (Q1)–(Q3) at (x, λ): z = D x + c − Aᵀλ must vanish where
// x is strictly inside, be >= 0 at a lower bound and <= 0 at an upper bound.
Kkt kkt(const se::BoxQP& qp, const Eigen::VectorXd& x, const Eigen::VectorXd& lambda) {
  Kkt k;
  const Eigen::VectorXd r = qp.A * x - qp.b;
  for (Eigen::Index i = 0; i < r.size(); ++i) {
    const double scale = std::max({1.0, std::abs(qp.b[i]), (qp.A.row(i).cwiseAbs() * x.cwiseAbs()).value()});
    k.primal = std::max(k.primal, std::abs(r[i]) / scale);
  }
  const Eigen::VectorXd s = qp.A.transpose() * lambda;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const double c = qp.c.size() ? qp.c[j] : 0.0;
    const double z = qp.d[j] * x[j] + c - s[j];
    const double scale = std::max({1.0, std::abs(qp.d[j] * x[j]), std::abs(c), std::abs(s[j])});
    k.bounds = std::max({k.bounds, qp.lower[j] - x[j], x[j] - qp.upper[j]});
    const bool at_l = x[j] == qp.lower[j], at_u = x[j] == qp.upper[j];
    if (at_l && at_u) continue;
    if (at_l) k.sign = std::max(k.sign, -z / scale);
    else if (at_u) k.sign = std::max(k.sign, z / scale);
    else k.stationarity = std::max(k.stationarity, std::abs(z) / scale);
  }
  return k;
}

void expectKkt(const se::BoxQP& qp, const se::QPResult& r, const std::string& what) {
  ASSERT_EQ(r.status, se::QPStatus::Solved) << what << ": " << r.message;
  const Kkt k = kkt(qp, r.x, r.lambda);
  EXPECT_LE(k.primal, kKktCheck) << what;
  EXPECT_LE(k.stationarity, kKktCheck) << what;
  EXPECT_LE(k.sign, kKktCheck) << what;
  EXPECT_LE(k.bounds, 0.0) << what;
  EXPECT_LE(r.primal_residual, 1e-10) << what;  // the solver's own report agrees
}

// n variables, m rows, a feasible point x_true inside mixed bounds (some
// infinite, some equal), a fraction of x_true on its bounds.
se::BoxQP randomQP(std::mt19937& rng, int n, int m) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  se::BoxQP qp;
  qp.d.resize(n);
  qp.c.resize(n);
  qp.lower.resize(n);
  qp.upper.resize(n);
  Eigen::VectorXd x_true(n);
  for (int j = 0; j < n; ++j) {
    qp.d[j] = 0.2 + 3.0 * u01(rng);
    qp.c[j] = 2.0 * u(rng);
    const double kind = u01(rng), base = -u01(rng), width = 0.1 + u01(rng);
    qp.lower[j] = kind < 0.1 ? -kInf : base;                                         // 10 % no lower bound
    qp.upper[j] = kind > 0.9 ? kInf : (kind >= 0.1 && kind < 0.15 ? base : base + width);  // 10 % none, 5 % equal
    const double lo = std::isfinite(qp.lower[j]) ? qp.lower[j] : qp.upper[j] - 1.0;
    const double hi = std::isfinite(qp.upper[j]) ? qp.upper[j] : lo + 1.0;
    const double pick = u01(rng);
    x_true[j] = pick < 0.2 ? lo : (pick < 0.3 ? hi : lo + (hi - lo) * u01(rng));
  }
  qp.A.resize(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) qp.A(i, j) = u01(rng) < 0.4 ? 100.0 * u(rng) : 0.0;  // sparse-ish, N·m scale
  qp.b = qp.A * x_true;
  return qp;
}

// A gait-sized SO problem (nm muscles on nc coordinates, each crossing 1..4 of
// them; weak bounded reserves on some coordinates), feasible by construction.
se::SOProblem randomSO(unsigned seed, int nm, int nc, int frames, int reserves) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  se::SOProblem pb;
  for (int i = 0; i < nm; ++i) pb.muscle_names.push_back("m" + std::to_string(i));
  pb.a_min = Eigen::VectorXd::Constant(nm, 0.01);
  pb.a_max = Eigen::VectorXd::Constant(nm, 1.0);
  for (int r = 0; r < reserves; ++r)
    pb.reserves.push_back({"res" + std::to_string(r), (r * 7) % nc, 1.0 + 9.0 * u01(rng), -5.0, 5.0, -1});
  Eigen::MatrixXd R0 = Eigen::MatrixXd::Zero(nc, nm);
  for (int i = 0; i < nm; ++i) {
    const int first = static_cast<int>(u01(rng) * nc) % nc;
    const int span = 1 + static_cast<int>(u01(rng) * 4);
    for (int c = 0; c < span; ++c) R0((first + c) % nc, i) = (u01(rng) < 0.5 ? -1 : 1) * (0.01 + 0.05 * u01(rng));
  }
  Eigen::VectorXd f0(nm), a0(nm), phase(nm);
  for (int i = 0; i < nm; ++i) {
    f0[i] = 200.0 + 1800.0 * u01(rng);
    a0[i] = 0.3 * u01(rng);
    phase[i] = 6.3 * u01(rng);
  }
  for (int k = 0; k < frames; ++k) {
    // Slowly varying from frame to frame, as a walking trial: moment arms, force
    // capacities and the activation pattern (about a third of it at a_min).
    se::SOFrame f;
    f.time = 0.01 * k;
    f.R = R0 * (1.0 + 0.05 * std::sin(0.3 * k));
    f.f_active = f0 * (1.0 + 0.1 * std::cos(0.2 * k));
    Eigen::VectorXd a(nm);
    for (int i = 0; i < nm; ++i) a[i] = std::max(0.01, a0[i] * std::sin(phase[i] + 0.15 * k));
    f.tau = f.R * f.f_active.cwiseProduct(a);
    for (size_t r = 0; r < pb.reserves.size(); ++r)
      f.tau[pb.reserves[r].coordinate] += pb.reserves[r].optimal_force * std::sin(0.1 * k + static_cast<double>(r));
    pb.frames.push_back(f);
  }
  return pb;
}

double cost(const se::SOFrameResult& r) {
  return r.activation.squaredNorm() + r.reserve_control.squaredNorm();  // Eq. (1), p = 2
}

TEST(SOQP, RandomFeasibleProblemsSatisfyKkt) {
  std::mt19937 rng(20u);
  int solved = 0, with_active_bounds = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 10 + trial % 90, m = 1 + (trial * 7) % std::max(1, n / 3);
    const se::BoxQP qp = randomQP(rng, n, m);
    se::QPWorkspace ws;
    const se::QPResult r = se::solveBoxQP(qp, ws);
    expectKkt(qp, r, "trial " + std::to_string(trial));
    solved += r.status == se::QPStatus::Solved;
    with_active_bounds += r.free_variables < n;
  }
  EXPECT_EQ(solved, 200);
  EXPECT_GT(with_active_bounds, 150);  // the bounds really matter in these problems
}

TEST(SOQP, EqualityOnlyProblemIsTheClosedForm) {
  std::mt19937 rng(21u);
  se::BoxQP qp = randomQP(rng, 30, 8);
  qp.lower.setConstant(-kInf);
  qp.upper.setConstant(kInf);
  se::QPWorkspace ws;
  const se::QPResult r = se::solveBoxQP(qp, ws);
  expectKkt(qp, r, "no bounds");
  // x = D⁻¹(Aᵀλ − c), (A D⁻¹ Aᵀ) λ = b + A D⁻¹ c (NW2006 Eq. (16.5) eliminated).
  const Eigen::VectorXd dinv = qp.d.cwiseInverse();
  const Eigen::MatrixXd S = qp.A * dinv.asDiagonal() * qp.A.transpose();
  const Eigen::VectorXd lambda = S.ldlt().solve(qp.b + qp.A * dinv.cwiseProduct(qp.c));
  const Eigen::VectorXd x = dinv.cwiseProduct(qp.A.transpose() * lambda - qp.c);
  EXPECT_LT((r.x - x).cwiseAbs().maxCoeff(), 1e-10 * std::max(1.0, x.cwiseAbs().maxCoeff()));
  EXPECT_LE(r.iterations, 1);
}

TEST(SOQP, InfeasibleProblemIsCertified) {
  std::mt19937 rng(22u);
  int certified = 0;
  for (int trial = 0; trial < 50; ++trial) {
    se::BoxQP qp = randomQP(rng, 20 + trial, 5);
    for (Eigen::Index j = 0; j < qp.d.size(); ++j) {  // finite box so that the capacity is finite
      if (!std::isfinite(qp.lower[j])) qp.lower[j] = -1.0;
      if (!std::isfinite(qp.upper[j])) qp.upper[j] = 1.0;
    }
    // Row 0 asks for 2× the most the box can give.
    double capacity = 0;
    for (Eigen::Index j = 0; j < qp.d.size(); ++j)
      capacity += std::max(qp.A(0, j) * qp.lower[j], qp.A(0, j) * qp.upper[j]);
    qp.b[0] = 2.0 * std::abs(capacity) + 1.0;
    se::QPWorkspace ws;
    ws.lambda = Eigen::VectorXd::Ones(5);  // warm start must not hide it
    const se::QPResult r = se::solveBoxQP(qp, ws);
    EXPECT_NE(r.status, se::QPStatus::Solved) << "trial " << trial;
    certified += r.status == se::QPStatus::Infeasible;
    EXPECT_EQ(r.status, se::QPStatus::Infeasible) << "trial " << trial << ": " << r.message;
    EXPECT_FALSE(r.message.empty());
    EXPECT_EQ(ws.lambda.size(), 0) << "a failed solve must not leave a warm start";
    EXPECT_TRUE(r.x.allFinite());
    EXPECT_TRUE((r.x.array() >= qp.lower.array()).all() && (r.x.array() <= qp.upper.array()).all());
  }
  EXPECT_EQ(certified, 50);  // a Farkas direction, not just the iteration limit
}

TEST(SOQP, WarmStartGivesTheSameSolutionInFewerSteps) {
  const se::SOProblem pb = randomSO(23u, 60, 20, 30, 5);
  se::BoxQP qp;
  const int nv = 65;
  qp.d = Eigen::VectorXd::Constant(nv, 2.0);
  qp.lower = Eigen::VectorXd::Constant(nv, -5.0);
  qp.upper = Eigen::VectorXd::Constant(nv, 5.0);
  qp.lower.head(60).setConstant(0.01);
  qp.upper.head(60).setConstant(1.0);
  se::QPWorkspace warm;
  int it_warm = 0, it_cold = 0;
  for (const se::SOFrame& f : pb.frames) {
    pb.constraintSystem(f, qp.A, qp.b);
    se::QPWorkspace cold;
    const se::QPResult rw = se::solveBoxQP(qp, warm);
    const se::QPResult rc = se::solveBoxQP(qp, cold);
    expectKkt(qp, rw, "warm");
    expectKkt(qp, rc, "cold");
    EXPECT_LT((rw.x - rc.x).cwiseAbs().maxCoeff(), 1e-9);  // strictly convex: one minimiser
    it_warm += rw.iterations;
    it_cold += rc.iterations;
  }
  EXPECT_LT(it_warm, it_cold);
}

TEST(SOQP, MatchesIpoptOnRandomGaitSizedProblems) {
  for (unsigned seed = 30; seed < 36; ++seed) {
    const se::SOProblem pb = randomSO(seed, 80, 24, 10, 6);
    se::SOOptions tight;
    tight.convergence_tolerance = 1e-10;
    tight.constraint_tolerance = 1e-9;
    se::SOOptions ipopt = tight;
    ipopt.solver = se::SOSolver::Ipopt;
    const se::SOResult rq = se::solveStaticOptimization(pb, tight);
    const se::SOResult ri = se::solveStaticOptimization(pb, ipopt);
    ASSERT_TRUE(rq.allOk() && ri.allOk()) << "seed " << seed;
    EXPECT_EQ(rq.qp_frames, 10);
    EXPECT_EQ(rq.ipopt_calls, 0);  // Ipopt never started
    EXPECT_EQ(ri.qp_frames, 0);
    for (size_t k = 0; k < pb.frames.size(); ++k) {
      const se::SOFrameResult& q = rq.frames[k];
      EXPECT_EQ(q.solver, se::SOFrameSolver::QP);
      EXPECT_EQ(ri.frames[k].solver, se::SOFrameSolver::Ipopt);
      // Ipopt's interior point ends ~µ/z off the active bounds (measured up to 1.8e-6 at tol 1e-10).
      EXPECT_LT((q.activation - ri.frames[k].activation).cwiseAbs().maxCoeff(), 1e-5) << seed << "/" << k;
      EXPECT_LT((q.reserve_control - ri.frames[k].reserve_control).cwiseAbs().maxCoeff(), 1e-5) << seed << "/" << k;
      // Exact: never worse than the interior-point answer, and on the constraints to rounding.
      EXPECT_LE(cost(q), cost(ri.frames[k]) + 1e-12 * cost(q)) << seed << "/" << k;
      EXPECT_LT(q.constraint_violation, 1e-8);
    }
  }
}

TEST(SOQP, InfeasibleFrameFallsBackToIpoptAndIsReported) {
  se::SOProblem pb = randomSO(40u, 30, 10, 12, 0);
  // Frame 4 asks coordinate 3 for three times what its muscles can give.
  double capacity = 0;
  for (int i = 0; i < 30; ++i) capacity += std::abs(pb.frames[4].R(3, i)) * pb.frames[4].f_active[i];
  pb.frames[4].tau[3] = 3.0 * capacity;
  pb.coordinate_names.clear();
  for (int c = 0; c < 10; ++c) pb.coordinate_names.push_back("q" + std::to_string(c));
  const se::SOResult res = se::solveStaticOptimization(pb);
  ASSERT_EQ(res.failed_frames, std::vector<int>{4});
  EXPECT_EQ(res.qp_frames, 11);
  EXPECT_EQ(res.ipopt_calls, 1);  // only the failing frame went to Ipopt
  const se::SOFrameResult& bad = res.frames[4];
  EXPECT_EQ(bad.solver, se::SOFrameSolver::Ipopt);
  EXPECT_NE(bad.message.find("Ipopt"), std::string::npos) << bad.message;  // reported as before
  EXPECT_NE(bad.message.find("q3"), std::string::npos) << bad.message;
  EXPECT_NE(bad.message.find("frame 4"), std::string::npos) << bad.message;
  for (size_t k = 0; k < pb.frames.size(); ++k) {
    if (k != 4) {
      EXPECT_EQ(res.frames[k].solver, se::SOFrameSolver::QP) << k;
    }
  }
}

TEST(SOQP, OtherExponentsStayWithIpopt) {
  se::SOProblem pb = randomSO(41u, 20, 6, 3, 2);
  pb.exponent = 3;
  const se::SOResult res = se::solveStaticOptimization(pb);
  EXPECT_EQ(res.qp_frames, 0);
  EXPECT_GE(res.ipopt_calls, 1);
  for (const auto& f : res.frames) EXPECT_EQ(f.solver, se::SOFrameSolver::Ipopt);
}

TEST(SOQP, NoEquationRowsClampsTheUnconstrainedMinimum) {
  se::BoxQP qp;
  qp.d = Eigen::Vector3d(2, 1, 4);
  qp.c = Eigen::Vector3d(-4, 1, 0);
  qp.lower = Eigen::Vector3d(0, 0, -1);
  qp.upper = Eigen::Vector3d(1, 1, 1);
  qp.A.resize(0, 3);
  qp.b.resize(0);
  se::QPWorkspace ws;
  const se::QPResult r = se::solveBoxQP(qp, ws);
  ASSERT_EQ(r.status, se::QPStatus::Solved) << r.message;
  EXPECT_EQ(r.x, Eigen::Vector3d(1, 0, 0));  // −c/d = (2, −1, 0) clamped
}

}  // namespace
