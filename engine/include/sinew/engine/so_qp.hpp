// Exact dense solver for one static-optimization frame with activation exponent
// p = 2: a strictly convex QP with a diagonal Hessian, linear equalities and
// bounds (independent of Simbody and Ipopt):
//
//   minimize    ½ xᵀ D x + cᵀ x            D = diag(d), d > 0          (Q1)
//   subject to  A x = b                     (m × n, m = equation rows)   (Q2)
//               l <= x <= u                 (entries may be ±infinity)   (Q3)
//
// Method: the Lagrangian dual of (Q1)–(Q3) over the equality multipliers λ only
// (the bounds stay in the inner minimisation, which separates per variable):
//
//   θ(λ) = min_{l<=x<=u} ½ xᵀDx + cᵀx − λᵀ(Ax − b),                      (Q4)
//   x(λ) = clamp(D⁻¹(Aᵀλ − c), l, u),                                     (Q5)
//   ∇θ(λ) = b − A x(λ),   ∂²θ(λ) ∋ −A_F D_F⁻¹ A_Fᵀ  (F: x_j strictly inside) (Q6)
//
// θ is concave and piecewise quadratic; it is maximised by Newton steps on the
// Schur complement S = A_F D_F⁻¹ A_Fᵀ (m × m, Cholesky) with an exact line search
// along the step (θ' is piecewise linear: the breakpoints are where an x_j
// reaches a bound). Every step fixes the free set F implied by λ, i.e. it is the
// equality-constrained QP of an active set, so once F is right one step gives the
// exact solution — this is the primal–dual active-set method written as a
// semismooth Newton method: M. Hintermüller, K. Ito, K. Kunisch, "The
// primal-dual active set strategy as a semismooth Newton method", SIAM J. Optim.
// 13(3) (2003) 865–888, Alg. (PDAS) and §2 (HIK2003); the dual of a separable QP
// and the Schur-complement (range-space) solve of the equality QP: J. Nocedal,
// S. J. Wright, "Numerical Optimization", 2nd ed., Springer 2006, Eqs. (16.5),
// (16.16) and §16.6 (NW2006); warm start with the previous frame's multipliers
// (i.e. its active set) as in NW2006 §16.5.
//
// Stationarity, dual feasibility (bound multipliers of the right sign) and
// complementarity hold by construction of (Q5); primal feasibility (Q2) is the
// convergence test. On exit all four KKT conditions are recomputed from x, λ
// (QPResult). Infeasibility is certified by Farkas' lemma: a direction y with
// bᵀy > max_{l<=x<=u} yᵀA x (the dual is then unbounded along y). The solver
// reports, it never throws.
#pragma once

#include <string>

#include <Eigen/Dense>

namespace sinew::engine {

/// (Q1)–(Q3). Sizes: d, c, lower, upper (n); A (m × n); b (m).
struct BoxQP {
  Eigen::VectorXd d;       ///< (n) Hessian diagonal, every entry > 0
  Eigen::VectorXd c;       ///< (n) linear term; empty = 0
  Eigen::MatrixXd A;       ///< (m × n)
  Eigen::VectorXd b;       ///< (m)
  Eigen::VectorXd lower;   ///< (n) may be -inf (or <= -1e19)
  Eigen::VectorXd upper;   ///< (n) may be +inf (or >= 1e19)
};

enum class QPStatus {
  Solved,          ///< KKT conditions hold to QPOptions::kkt_tolerance
  Infeasible,      ///< Farkas certificate found: no x satisfies (Q2)–(Q3)
  IterationLimit,  ///< no KKT point within max_iterations (e.g. infeasible without a certificate)
};

const char* toString(QPStatus s);

struct QPOptions {
  int max_iterations = 100;
  /// Relative KKT tolerance: |(Ax − b)_i| <= tol · max(1, |b_i|, Σ_j |A_ij x_j|), and
  /// stationarity/complementarity relative to max(1, |d_j x_j|, |c_j|, |(Aᵀλ)_j|).
  double kkt_tolerance = 1e-10;
  /// Tikhonov shift of S relative to its largest diagonal entry (S may be singular
  /// when few variables are free or rows of A are dependent).
  double schur_regularization = 1e-13;
};

/// Warm-start state carried from frame to frame: the last multipliers λ.
struct QPWorkspace {
  Eigen::VectorXd lambda;  ///< (m) empty = cold start
  void reset() { lambda.resize(0); }
};

struct QPResult {
  QPStatus status = QPStatus::IterationLimit;
  int iterations = 0;               ///< Newton steps (each one m × m Cholesky)
  Eigen::VectorXd x;                ///< (n) within [l, u] always
  Eigen::VectorXd lambda;           ///< (m) equality multipliers: D x + c − Aᵀλ − z = 0
  Eigen::VectorXd z;                ///< (n) bound multipliers (> 0 at lower, < 0 at upper)
  double primal_residual = 0;       ///< max_i relative |(Ax − b)_i|
  double stationarity = 0;          ///< max_j relative |D x + c − Aᵀλ − z|_j on free j (0 by construction)
  double complementarity = 0;       ///< max_j relative |z_j|·distance to the nearer bound, and sign errors
  int free_variables = 0;           ///< |F| at the solution
  std::string message;              ///< empty when solved
};

/// Solves (Q1)–(Q3); `ws.lambda` (if its size is m) is the warm start and is
/// overwritten with the solution's λ when solved (reset when not).
QPResult solveBoxQP(const BoxQP& qp, QPWorkspace& ws, const QPOptions& options = {});

}  // namespace sinew::engine
