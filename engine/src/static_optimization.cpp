// Static optimization driver: input checks, warm start, block solves with
// bisection fallback, per-frame results (see static_optimization.hpp).
#include "sinew/engine/static_optimization.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include "sinew/engine/so_qp.hpp"
#include "static_optimization_nlp.hpp"

namespace sinew::engine {

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string frameLabel(const SOProblem& pb, int k) {
  std::ostringstream os;
  os << "static optimization frame " << k << " (t = " << pb.frames[k].time << " s)";
  return os.str();
}

bool allFinite(const Eigen::MatrixXd& m) { return m.allFinite(); }

bool succeeded(Ipopt::ApplicationReturnStatus s) {
  return s == Ipopt::Solve_Succeeded || s == Ipopt::Solved_To_Acceptable_Level;
}

// Sets an Ipopt option from text: integer, else number, else string.
void setIpoptOption(Ipopt::OptionsList& opts, const std::string& name, const std::string& value) {
  char* end = nullptr;
  const long iv = std::strtol(value.c_str(), &end, 10);
  bool ok;
  if (end && *end == '\0' && !value.empty()) {
    ok = opts.SetIntegerValue(name, static_cast<Ipopt::Index>(iv));
    if (!ok) ok = opts.SetNumericValue(name, static_cast<double>(iv));
  } else {
    const double dv = std::strtod(value.c_str(), &end);
    ok = (end && *end == '\0' && !value.empty()) ? opts.SetNumericValue(name, dv) : opts.SetStringValue(name, value);
  }
  if (!ok) throw SOInputError("static optimization: Ipopt rejected option '" + name + "' = '" + value + "'");
}

// Clamps a warm start into the bounds (Ipopt then pushes it into the interior).
void clampToBounds(const SOProblem& pb, Eigen::Ref<Eigen::VectorXd> x) {
  const int nm = pb.numMuscles();
  for (int i = 0; i < nm; ++i) x[i] = std::clamp(x[i], pb.a_min[i], pb.a_max[i]);
  for (size_t r = 0; r < pb.reserves.size(); ++r)
    x[nm + r] = std::clamp(x[nm + r], pb.reserves[r].min_control, pb.reserves[r].max_control);
}

Eigen::VectorXd startingPoint(const SOProblem& pb, int k, bool warm) {
  const int nm = pb.numMuscles();
  const int nr = static_cast<int>(pb.reserves.size());
  Eigen::VectorXd x(nm + nr);
  if (warm) {
    x = minimumNormSolution(pb, pb.frames[k]);
    if (!x.allFinite()) x.setZero();
  } else {
    x.head(nm) = 0.5 * (pb.a_min + pb.a_max);
    x.tail(nr).setZero();
  }
  clampToBounds(pb, x);
  return x;
}

// Rows of (2) after the frame's folds, restricted to the equation rows (all when empty).
Eigen::MatrixXd foldAndSelect(const SOProblem& pb, const SOFrame& fr, Eigen::MatrixXd M) {
  for (const SOFrame::Fold& f : fr.folds) M.row(f.to) += f.factor * M.row(f.from);
  if (pb.equation_rows.empty()) return M;
  Eigen::MatrixXd out(pb.equation_rows.size(), M.cols());
  for (size_t j = 0; j < pb.equation_rows.size(); ++j) out.row(j) = M.row(pb.equation_rows[j]);
  return out;
}

// Per-frame quantities from the final x of frame k (violation from x, not from Ipopt).
SOFrameResult frameResult(const SOProblem& pb, int k, Eigen::VectorXd xk, int status, int iterations,
                          const SOOptions& opt) {
  const int nm = pb.numMuscles();
  const int nr = static_cast<int>(pb.reserves.size());
  const SOFrame& fr = pb.frames[k];
  clampToBounds(pb, xk);  // Ipopt may relax bounds by ~1e-8 (bound_relax_factor)

  SOFrameResult res;
  res.time = fr.time;
  res.status = status;
  res.iterations = iterations;
  res.activation = xk.head(nm);
  res.reserve_control = xk.tail(nr);
  res.force = res.activation.cwiseProduct(fr.f_active);
  if (fr.f_passive.size() == nm) res.force += fr.f_passive;
  res.reserve_force.resize(nr);
  for (int r = 0; r < nr; ++r) res.reserve_force[r] = pb.reserves[r].optimal_force * res.reserve_control[r];

  // Eq. (2) residual.
  int worst = 0;
  if (pb.isPlain()) {
    res.residual = fr.R * res.force - fr.tau;
    for (int r = 0; r < nr; ++r) res.residual[pb.reserves[r].coordinate] += res.reserve_force[r];
    res.constraint_residual = res.residual;
    res.constraint_violation = res.residual.size() ? res.residual.cwiseAbs().maxCoeff(&worst) : 0.0;
  } else {
    res.residual = fr.R * res.force - fr.tau + pb.reserveGeneralizedForce(fr, res.reserve_force);
    res.constraint_residual = foldAndSelect(pb, fr, res.residual);
    res.constraint_violation =
        res.constraint_residual.size() ? res.constraint_residual.cwiseAbs().maxCoeff(&worst) : 0.0;
    if (!pb.equation_rows.empty() && res.constraint_residual.size()) worst = pb.equation_rows[worst];
  }

  const double p = pb.exponent;
  res.cost = 0;
  for (int i = 0; i < nm; ++i) res.cost += std::pow(std::abs(res.activation[i]), p);
  res.cost += res.reserve_control.squaredNorm();

  const bool finite = xk.allFinite() && res.residual.allFinite();
  res.ok = succeeded(static_cast<Ipopt::ApplicationReturnStatus>(status)) && finite &&
           res.constraint_violation <= opt.constraint_tolerance;
  if (!res.ok) {
    std::ostringstream os;
    os << frameLabel(pb, k) << ": Ipopt " << ipoptStatusName(status) << " after " << iterations
       << " iterations; largest constraint violation " << res.constraint_violation << " at "
       << pb.coordinateName(worst) << " (tolerance " << opt.constraint_tolerance << ")";
    std::vector<std::string> at_max;
    for (int i = 0; i < nm; ++i)
      if (res.activation[i] >= pb.a_max[i] - 1e-6) at_max.push_back(pb.muscle_names[i]);
    if (!at_max.empty()) {
      os << "; muscles at max activation:";
      for (const auto& n : at_max) os << ' ' << n;
    }
    if (!finite) os << "; non-finite values replaced by the starting point";
    res.message = os.str();
  }
  return res;
}

struct Solver {
  const SOProblem& pb;
  const SOOptions& opt;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  std::vector<Eigen::VectorXd> x0;  // per-frame starting points
  SOResult& out;

  // Solves frames together; frames that fail are bisected down to single-frame solves.
  void solveBlock(const std::vector<int>& frames) {
    const int nv = pb.numMuscles() + static_cast<int>(pb.reserves.size());
    Eigen::VectorXd xs(nv * static_cast<Eigen::Index>(frames.size()));
    for (size_t k = 0; k < frames.size(); ++k) xs.segment(k * nv, nv) = x0[frames[k]];

    Ipopt::SmartPtr<detail::BlockSONlp> nlp = new detail::BlockSONlp(pb, frames, xs);
    const auto t0 = Clock::now();
    const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::GetRawPtr(nlp));
    out.ipopt_seconds += secondsSince(t0);
    out.callback_seconds += nlp->callbackSeconds();
    ++out.ipopt_calls;
    const int iterations = Ipopt::IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;

    std::vector<int> retry;
    for (size_t k = 0; k < frames.size(); ++k) {
      SOFrameResult r = frameResult(pb, frames[k], nlp->solution().segment(k * nv, nv), status, iterations, opt);
      r.solved_alone = frames.size() == 1;
      if (!r.ok && frames.size() > 1) retry.push_back(frames[k]);
      out.frames[frames[k]] = std::move(r);
    }
    if (retry.empty()) return;
    if (!succeeded(status)) {
      // The whole block failed: every frame's x is suspect; bisect all of them.
      retry = frames;
    }
    if (retry.size() == 1) {
      solveBlock(retry);
      return;
    }
    const auto mid = retry.begin() + static_cast<std::ptrdiff_t>(retry.size() / 2);
    solveBlock(std::vector<int>(retry.begin(), mid));
    solveBlock(std::vector<int>(mid, retry.end()));
  }
};

// p = 2: every frame as the exact box QP of so_qp.hpp, ½xᵀ(2I)x = Eq. (1), A x = b
// from constraintSystem, bounds (3); warm-started with the previous frame's
// multipliers. Returns the frames left for Ipopt (not solved, or over the
// constraint tolerance).
std::vector<int> solveFramesByQP(const SOProblem& pb, const SOOptions& opt, SOResult& out) {
  const auto t0 = Clock::now();
  const int nm = pb.numMuscles();
  const int nr = static_cast<int>(pb.reserves.size());
  BoxQP qp;
  qp.d = Eigen::VectorXd::Constant(nm + nr, 2.0);
  qp.lower.resize(nm + nr);
  qp.upper.resize(nm + nr);
  qp.lower.head(nm) = pb.a_min;
  qp.upper.head(nm) = pb.a_max;
  for (int r = 0; r < nr; ++r) {
    qp.lower[nm + r] = pb.reserves[r].min_control;
    qp.upper[nm + r] = pb.reserves[r].max_control;
  }
  QPWorkspace ws;
  std::vector<int> left;
  for (int k = 0; k < static_cast<int>(pb.frames.size()); ++k) {
    pb.constraintSystem(pb.frames[k], qp.A, qp.b);
    const QPResult q = solveBoxQP(qp, ws);
    out.qp_iterations += q.iterations;
    if (q.status == QPStatus::Solved) {
      SOFrameResult r = frameResult(pb, k, q.x, Ipopt::Solve_Succeeded, q.iterations, opt);
      r.solver = SOFrameSolver::QP;  // solved_alone stays false: it marks Ipopt's per-frame fallback
      if (r.ok) {
        out.frames[k] = std::move(r);
        ++out.qp_frames;
        continue;
      }
    }
    left.push_back(k);
  }
  out.qp_seconds = secondsSince(t0);
  return left;
}

}  // namespace

const char* toString(SOFrameSolver s) { return s == SOFrameSolver::QP ? "qp" : "ipopt"; }

std::string SOProblem::coordinateName(int j) const {
  if (j >= 0 && j < static_cast<int>(coordinate_names.size())) return coordinate_names[j];
  return "coordinate " + std::to_string(j);
}

void SOProblem::validate() const {
  const int nm = numMuscles();
  const int nc = numCoordinates();
  auto fail = [](const std::string& m) { throw SOInputError("static optimization: " + m); };
  if (nm == 0 && reserves.empty()) fail("no muscles and no reserve actuators");
  if (!(exponent >= 1.0) || !std::isfinite(exponent))
    fail("activation exponent must be a finite number >= 1, got " + std::to_string(exponent));
  if (a_min.size() != nm || a_max.size() != nm)
    fail("a_min/a_max must have one entry per muscle (" + std::to_string(nm) + "), got " +
         std::to_string(a_min.size()) + "/" + std::to_string(a_max.size()));
  for (int i = 0; i < nm; ++i) {
    if (!std::isfinite(a_min[i]) || !std::isfinite(a_max[i]) || a_min[i] > a_max[i])
      fail("muscle '" + muscle_names[i] + "': activation bounds must be finite with min <= max, got [" +
           std::to_string(a_min[i]) + ", " + std::to_string(a_max[i]) + "]");
    if (exponent < 2.0 && a_min[i] < 0)  // |a|^p is not twice differentiable at 0 for p < 2
      fail("muscle '" + muscle_names[i] + "': min activation must be >= 0 when the exponent is below 2");
  }
  if (!coordinate_names.empty() && static_cast<int>(coordinate_names.size()) != nc)
    fail("coordinate_names has " + std::to_string(coordinate_names.size()) + " entries, frames have " +
         std::to_string(nc) + " coordinates");
  for (const Reserve& r : reserves) {
    if (r.column < 0 && (r.coordinate < 0 || r.coordinate >= nc))
      fail("reserve '" + r.name + "' acts on coordinate index " + std::to_string(r.coordinate) +
           ", expected 0.." + std::to_string(nc - 1));
    if (!std::isfinite(r.optimal_force) || r.optimal_force <= 0)
      fail("reserve '" + r.name + "': optimal_force must be finite and > 0, got " + std::to_string(r.optimal_force));
    if (std::isnan(r.min_control) || std::isnan(r.max_control) || r.min_control > r.max_control)
      fail("reserve '" + r.name + "': min_control must be <= max_control");
  }
  const int ncol = numColumnReserves();
  std::vector<bool> column_used(ncol, false);
  for (const Reserve& r : reserves) {
    if (r.column < 0) continue;
    if (r.column >= ncol || column_used[r.column])
      fail("reserve '" + r.name + "': column " + std::to_string(r.column) + " must be unique and in 0.." +
           std::to_string(ncol - 1));
    column_used[r.column] = true;
  }
  for (size_t j = 0; j < equation_rows.size(); ++j)
    if (equation_rows[j] < 0 || equation_rows[j] >= nc || (j > 0 && equation_rows[j] <= equation_rows[j - 1]))
      fail("equation_rows must be increasing coordinate indices in 0.." + std::to_string(nc - 1));
  for (size_t k = 0; k < frames.size(); ++k) {
    const SOFrame& f = frames[k];
    const std::string where = "frame " + std::to_string(k) + " (t = " + std::to_string(f.time) + " s): ";
    if (ncol > 0 && (f.actuator_columns.rows() != nc || f.actuator_columns.cols() != ncol))
      fail(where + "actuator_columns is " + std::to_string(f.actuator_columns.rows()) + "x" +
           std::to_string(f.actuator_columns.cols()) + ", expected " + std::to_string(nc) + "x" + std::to_string(ncol));
    if (ncol > 0 && !allFinite(f.actuator_columns)) fail(where + "actuator_columns contain NaN or infinity");
    for (const SOFrame::Fold& fo : f.folds)
      if (fo.from < 0 || fo.from >= nc || fo.to < 0 || fo.to >= nc || fo.from == fo.to || !std::isfinite(fo.factor))
        fail(where + "fold " + coordinateName(fo.from) + " -> " + coordinateName(fo.to) +
             " needs two different coordinate rows and a finite factor");
    if (f.tau.size() != nc) fail(where + "tau has " + std::to_string(f.tau.size()) + " entries, expected " + std::to_string(nc));
    if (f.R.rows() != nc || f.R.cols() != nm)
      fail(where + "moment-arm matrix is " + std::to_string(f.R.rows()) + "x" + std::to_string(f.R.cols()) +
           ", expected " + std::to_string(nc) + "x" + std::to_string(nm));
    if (f.f_active.size() != nm)
      fail(where + "f_active has " + std::to_string(f.f_active.size()) + " entries, expected " + std::to_string(nm));
    if (f.f_passive.size() != 0 && f.f_passive.size() != nm)
      fail(where + "f_passive has " + std::to_string(f.f_passive.size()) + " entries, expected 0 or " + std::to_string(nm));
    if (!allFinite(f.tau) || !allFinite(f.R) || !allFinite(f.f_active) || !allFinite(f.f_passive))
      fail(where + "tau, moment arms or muscle forces contain NaN or infinity");
    for (int i = 0; i < nm; ++i)
      if (f.f_active[i] < 0) fail(where + "muscle '" + muscle_names[i] + "' has negative active force per activation");
  }
}

bool SOOptions::isValid(std::string* why) const {
  auto bad = [&](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(convergence_tolerance > 0)) return bad("convergence_tolerance must be > 0");
  if (!(constraint_tolerance > 0)) return bad("constraint_tolerance must be > 0");
  if (max_iterations < 1) return bad("max_iterations must be >= 1");
  if (frames_per_block < 0) return bad("frames_per_block must be >= 0");
  return true;
}

int SOProblem::numColumnReserves() const {
  int n = 0;
  for (const Reserve& r : reserves) n += r.column >= 0 ? 1 : 0;
  return n;
}

bool SOProblem::isPlain() const {
  if (!equation_rows.empty() || numColumnReserves() > 0) return false;
  for (const SOFrame& f : frames)
    if (!f.folds.empty()) return false;
  return true;
}

Eigen::VectorXd SOProblem::reserveGeneralizedForce(const SOFrame& fr, const Eigen::VectorXd& reserve_force) const {
  Eigen::VectorXd g = Eigen::VectorXd::Zero(fr.tau.size());
  for (size_t r = 0; r < reserves.size(); ++r) {
    if (reserves[r].column >= 0)
      g += fr.actuator_columns.col(reserves[r].column) * reserve_force[r];
    else
      g[reserves[r].coordinate] += reserve_force[r];
  }
  return g;
}

void SOProblem::constraintSystem(const SOFrame& fr, Eigen::MatrixXd& A, Eigen::VectorXd& b) const {
  const int nm = numMuscles();
  const int nr = static_cast<int>(reserves.size());
  const int nc = static_cast<int>(fr.tau.size());
  A = Eigen::MatrixXd::Zero(nc, nm + nr);
  A.leftCols(nm) = fr.R * fr.f_active.asDiagonal();
  for (int r = 0; r < nr; ++r) {
    if (reserves[r].column >= 0)
      A.col(nm + r) = reserves[r].optimal_force * fr.actuator_columns.col(reserves[r].column);
    else
      A(reserves[r].coordinate, nm + r) = reserves[r].optimal_force;
  }
  b = fr.tau;
  if (fr.f_passive.size() == nm) b -= fr.R * fr.f_passive;
  A = foldAndSelect(*this, fr, A);
  b = foldAndSelect(*this, fr, b);
}

Eigen::VectorXd minimumNormSolution(const SOProblem& pb, const SOFrame& fr) {
  if (!pb.isPlain()) {
    Eigen::MatrixXd A;
    Eigen::VectorXd b;
    pb.constraintSystem(fr, A, b);
    const Eigen::MatrixXd AAt = A * A.transpose();
    const Eigen::VectorXd y = AAt.completeOrthogonalDecomposition().solve(b);
    return A.transpose() * y;
  }
  const int nm = pb.numMuscles();
  const int nr = static_cast<int>(pb.reserves.size());
  const int nc = static_cast<int>(fr.tau.size());
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nc, nm + nr);
  A.leftCols(nm) = fr.R * fr.f_active.asDiagonal();
  for (int r = 0; r < nr; ++r) A(pb.reserves[r].coordinate, nm + r) = pb.reserves[r].optimal_force;
  Eigen::VectorXd b = fr.tau;
  if (fr.f_passive.size() == nm) b -= fr.R * fr.f_passive;
  // x = Aᵀ (A Aᵀ)⁺ b: the least-norm solution of A x = b (pseudo-inverse if rank-deficient).
  const Eigen::MatrixXd AAt = A * A.transpose();
  const Eigen::VectorXd y = AAt.completeOrthogonalDecomposition().solve(b);
  return A.transpose() * y;
}

namespace {

// The frames in `frames` (increasing) with Ipopt: blocks of frames_per_block,
// failing blocks bisected down to single frames.
void solveFramesByIpopt(const SOProblem& problem, const SOOptions& options, const std::vector<int>& frames,
                        SOResult& out) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->RethrowNonIpoptException(false);
  Ipopt::OptionsList& o = *app->Options();
  o.SetIntegerValue("print_level", options.print_level);
  o.SetStringValue("sb", "yes");
  o.SetNumericValue("tol", options.convergence_tolerance);
  o.SetNumericValue("constr_viol_tol", options.constraint_tolerance);
  // Ipopt's absolute complementarity test defaults to 1e-4; a tighter `tol` must tighten it too.
  o.SetNumericValue("compl_inf_tol", std::min(1e-4, options.convergence_tolerance));
  o.SetIntegerValue("max_iter", options.max_iterations);
  o.SetStringValue("jac_c_constant", "yes");  // Eq. (2) is linear in x
  o.SetStringValue("jac_d_constant", "yes");
  if (problem.exponent == 2.0) {
    // p = 2: a convex QP. Mehrotra's predictor-corrector (which also selects the
    // adaptive barrier update) needed 6 instead of 9 iterations on the 121 arm26
    // frames, same activations to 1e-4.
    o.SetStringValue("hessian_constant", "yes");
    o.SetStringValue("mehrotra_algorithm", "yes");
  }
  o.SetStringValue("mu_strategy", "adaptive");
  o.SetNumericValue("bound_relax_factor", 0.0);  // iterates stay inside [a_min, a_max]
  // MUMPS: small workspace over-allocation (Ipopt grows it on demand) and AMD
  // ordering; both measured faster on block-diagonal SO problems.
  o.SetIntegerValue("mumps_mem_percent", 5);
  o.SetIntegerValue("mumps_pivot_order", 0);
  for (const auto& [name, value] : options.ipopt_options) setIpoptOption(o, name, value);
  std::istringstream no_options_file;  // never read ./ipopt.opt
  if (app->Initialize(no_options_file) != Ipopt::Solve_Succeeded)
    throw SOInputError("static optimization: Ipopt failed to initialize");

  Solver solver{problem, options, app, std::vector<Eigen::VectorXd>(problem.frames.size()), out};
  for (const int k : frames) solver.x0[k] = startingPoint(problem, k, options.warm_start);

  const int F = static_cast<int>(frames.size());
  const int B = options.frames_per_block > 0 ? options.frames_per_block : F;
  for (int first = 0; first < F; first += B) {
    std::vector<int> block(frames.begin() + first, frames.begin() + std::min(F, first + B));
    solver.solveBlock(block);
  }
}

}  // namespace

SOResult solveStaticOptimization(const SOProblem& problem, const SOOptions& options) {
  const auto t_start = Clock::now();
  problem.validate();
  std::string why;
  if (!options.isValid(&why)) throw SOInputError("static optimization options: " + why);

  SOResult out;
  const int F = static_cast<int>(problem.frames.size());
  out.frames.resize(F);
  if (F == 0) return out;

  std::vector<int> for_ipopt;
  if (options.solver == SOSolver::Automatic && problem.exponent == 2.0) {
    for_ipopt = solveFramesByQP(problem, options, out);
  } else {
    for (int k = 0; k < F; ++k) for_ipopt.push_back(k);
  }
  if (!for_ipopt.empty()) solveFramesByIpopt(problem, options, for_ipopt, out);
  for (int k = 0; k < F; ++k)
    if (!out.frames[k].ok) out.failed_frames.push_back(k);
  out.total_seconds = secondsSince(t_start);
  return out;
}

std::string ipoptStatusName(int status) {
  switch (status) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
    default: return "status " + std::to_string(status);
  }
}

}  // namespace sinew::engine
