// NGV-path calibration (see ngv_fit.hpp).
#include <sinew/calibration/errors.hpp>
#include <sinew/calibration/ngv_fit.hpp>

#include <ceres/ceres.h>
#include <ceres/dynamic_numeric_diff_cost_function.h>

#include "ceres_run.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <stdexcept>
#include <thread>

namespace sinew::calibration {

namespace {

using K = wrapping::MuscleParameter::Kind;
constexpr double kInf = std::numeric_limits<double>::infinity();
// Random-start spreads (docs/calibration_ngv.md): Chen2025 §II-C for points.
constexpr double kPointSpreadMm = 30.0;
constexpr double kTranslationSpreadMm = 10.0;
constexpr double kAngleSpreadRad = 0.3;
constexpr double kSizeFactorLo = 0.7, kSizeFactorHi = 1.3;

// inSubtree[b] for the subtree rooted at body `root` (parents precede children).
std::vector<bool> subtree(const wrapping::MuscleDescription& d, int root) {
  std::vector<bool> in(d.bodies.size(), false);
  for (std::size_t b = 0; b < d.bodies.size(); ++b) {
    int a = int(b);
    while (a > root) a = d.bodies[std::size_t(a)].parent;
    in[b] = a == root;
  }
  return in;
}

// Bodies a segment's length depends on: its end points and its obstacles.
std::vector<int> segmentBodies(const wrapping::MuscleDescription& d, std::size_t k) {
  std::vector<int> b{d.points[k].body, d.points[k + 1].body};
  for (int oi : d.segment_obstacles[k]) b.push_back(d.obstacles[std::size_t(oi)].body);
  return b;
}

// deforms[k][j]: coordinate j moves the bodies of segment k relative to each other.
std::vector<std::vector<bool>> segmentDeformation(const wrapping::MuscleDescription& d) {
  const std::size_t nseg = d.points.size() - 1;
  std::vector<std::vector<bool>> out(nseg, std::vector<bool>(std::size_t(d.num_coordinates), false));
  for (std::size_t b = 1; b < d.bodies.size(); ++b) {
    const int j = d.bodies[b].coordinate;
    if (j < 0) continue;
    const std::vector<bool> in = subtree(d, int(b));
    for (std::size_t k = 0; k < nseg; ++k) {
      bool any_in = false, any_out = false;
      for (int bb : segmentBodies(d, k)) (in[std::size_t(bb)] ? any_in : any_out) = true;
      if (any_in && any_out) out[k][std::size_t(j)] = true;
    }
  }
  return out;
}

bool anyTrue(const std::vector<bool>& v) { return std::find(v.begin(), v.end(), true) != v.end(); }

// Greedy nearest-neighbour order of the configurations (warm starts follow a short walk).
std::vector<Eigen::Index> smoothOrder(const Eigen::MatrixXd& Q) {
  const Eigen::Index N = Q.rows();
  std::vector<Eigen::Index> order;
  std::vector<bool> used(std::size_t(N), false);
  Eigen::Index cur = 0;
  for (Eigen::Index i = 1; i < N; ++i)
    if (Q.row(i).norm() < Q.row(cur).norm()) cur = i;
  for (Eigen::Index step = 0; step < N; ++step) {
    order.push_back(cur);
    used[std::size_t(cur)] = true;
    Eigen::Index next = -1;
    double best = kInf;
    for (Eigen::Index i = 0; i < N; ++i) {
      if (used[std::size_t(i)]) continue;
      const double dist = (Q.row(i) - Q.row(cur)).squaredNorm();
      if (dist < best) best = dist, next = i;
    }
    if (next < 0) break;
    cur = next;
  }
  return order;
}

bool allFinite(const Eigen::Ref<const Eigen::MatrixXd>& m) { return m.allFinite(); }

// Exact Jacobian (calcMomentArmFit): one evaluation per call.
class NgvCost final : public ceres::CostFunction {
 public:
  NgvCost(const NgvFitProblem& prob, wrapping::MuscleSensitivityEvaluator* ev, long* count)
      : prob_(prob), ev_(ev), count_(count) {
    set_num_residuals(int(prob.Q.rows() * prob.Q.cols()));
    mutable_parameter_block_sizes()->push_back(prob.dim());
  }
  bool Evaluate(double const* const* params, double* res, double** jac) const override {
    ++*count_;
    const bool want = jac && jac[0];
    const NgvResiduals r = evalNgvResiduals(*ev_, prob_, Eigen::Map<const Eigen::VectorXd>(params[0], prob_.dim()), want);
    if (!r.ok) return false;  // Ceres shrinks the step (or fails the start at its initial point)
    Eigen::Map<Eigen::VectorXd>(res, num_residuals()) = r.res_mm;
    if (want)
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(jac[0], num_residuals(),
                                                                                          prob_.dim()) = r.jac;
    return true;
  }

 private:
  const NgvFitProblem& prob_;
  wrapping::MuscleSensitivityEvaluator* ev_;
  long* count_;
};

// Residuals only; Ceres forms the forward-difference Jacobian (dim + 1 calls).
struct NgvNumericFunctor {
  const NgvFitProblem* prob;
  wrapping::MuscleSensitivityEvaluator* ev;
  long* count;
  bool operator()(double const* const* params, double* res) const {
    ++*count;
    const NgvResiduals r = evalNgvResiduals(*ev, *prob, Eigen::Map<const Eigen::VectorXd>(params[0], prob->dim()), false);
    if (!r.ok) return false;
    Eigen::Map<Eigen::VectorXd>(res, r.res_mm.size()) = r.res_mm;
    return true;
  }
};

}  // namespace

int NgvFitProblem::numFitted() const {
  int n = 0;
  for (Eigen::Index i = 0; i < target.rows(); ++i)
    for (Eigen::Index j = 0; j < target.cols(); ++j) n += std::isnan(target(i, j)) ? 0 : 1;
  return n;
}

std::vector<int> crossedCoordinates(const wrapping::MuscleDescription& d) {
  const auto def = segmentDeformation(d);
  std::vector<int> out;
  for (int j = 0; j < d.num_coordinates; ++j) {
    bool crossed = false;
    for (const auto& seg : def) crossed = crossed || seg[std::size_t(j)];
    if (crossed) out.push_back(j);
  }
  return out;
}

std::vector<wrapping::MuscleParameter> freeParameters(const wrapping::MuscleDescription& d,
                                                      std::vector<std::string>* notes) {
  const auto def = segmentDeformation(d);
  const std::size_t nseg = def.size();
  std::vector<bool> seg_free(nseg);
  for (std::size_t k = 0; k < nseg; ++k) seg_free[k] = anyTrue(def[k]);
  std::vector<bool> obst_free(d.obstacles.size(), false);
  for (std::size_t k = 0; k < nseg; ++k)
    if (seg_free[k])
      for (int oi : d.segment_obstacles[k]) obst_free[std::size_t(oi)] = true;
  std::vector<wrapping::MuscleParameter> out;
  std::set<std::string> fixed_points, fixed_obst, null_rot;
  for (const wrapping::MuscleParameter& p : wrapping::allMuscleParameters(d)) {
    if (p.kind == K::PointLocation) {
      const std::size_t i = std::size_t(p.index);
      const bool free = (i > 0 && seg_free[i - 1]) || (i < nseg && seg_free[i]);
      if (free) out.push_back(p);
      else fixed_points.insert("p" + std::to_string(i + 1));
      continue;
    }
    const wrapping::MuscleObstacle& o = d.obstacles[std::size_t(p.index)];
    if (!obst_free[std::size_t(p.index)]) {
      fixed_obst.insert(o.name);
      continue;
    }
    if (p.kind == K::ObstacleEulerXYZ) {
      const std::string t = o.surface->typeName();
      // Exact null directions: a sphere under any rotation, a cylinder / torus about
      // its own z axis (R = Rx Ry Rz: the third angle turns S about its z).
      if (t == "sphere" || ((t == "cylinder" || t == "torus") && p.component == 2)) {
        null_rot.insert(p.name);
        continue;
      }
    }
    out.push_back(p);
  }
  if (notes) {
    for (const auto& s : fixed_points)
      notes->push_back(s + " fixed: its segments keep their length under every coordinate");
    for (const auto& s : fixed_obst) notes->push_back("wrap object " + s + " fixed: on a rigid segment");
    for (const auto& s : null_rot) notes->push_back(s + " fixed: rotation about the surface's symmetry axis");
  }
  return out;
}

NgvFitProblem makeNgvFitProblem(const wrapping::MuscleDescription& d, const Eigen::MatrixXd& Q,
                                const Eigen::MatrixXd& target_m, const NgvBounds& bounds) {
  const std::string who = "muscle '" + d.muscle + "'";
  if (Q.cols() != d.num_coordinates || target_m.rows() != Q.rows() || target_m.cols() != Q.cols() || Q.rows() == 0)
    throw CalibrationError(who + ": configurations " + std::to_string(Q.rows()) + "x" + std::to_string(Q.cols()) +
                                " and targets " + std::to_string(target_m.rows()) + "x" +
                                std::to_string(target_m.cols()) + ", expected N x " +
                                std::to_string(d.num_coordinates) + " both, N > 0");
  NgvFitProblem prob;
  prob.description = d;
  prob.params = freeParameters(d, &prob.notes);
  if (prob.params.empty()) throw CalibrationError(who + ": no parameter changes a moment arm");
  prob.coordinates = crossedCoordinates(d);
  const std::vector<Eigen::Index> order = smoothOrder(Q);
  prob.Q.resize(Q.rows(), Q.cols());
  prob.target = Eigen::MatrixXd::Constant(Q.rows(), Q.cols(), std::nan(""));
  for (std::size_t n = 0; n < order.size(); ++n) {
    prob.Q.row(Eigen::Index(n)) = Q.row(order[n]);
    for (int j : prob.coordinates) {
      const double t = target_m(order[n], j);
      if (!std::isfinite(t))
        throw CalibrationError(who + ": target moment arm of coordinate " + std::to_string(j) +
                                    " at configuration " + std::to_string(order[n]) + " is not finite");
      prob.target(Eigen::Index(n), j) = t;
    }
  }
  const int P = prob.dim();
  prob.is_angle.resize(std::size_t(P));
  prob.lower.resize(P);
  prob.upper.resize(P);
  for (int i = 0; i < P; ++i) prob.is_angle[std::size_t(i)] = prob.params[std::size_t(i)].kind == K::ObstacleEulerXYZ;
  prob.p_initial = fromSI(prob, wrapping::getMuscleParameterValues(d, prob.params));
  for (int i = 0; i < P; ++i) {
    const double v = prob.p_initial[i];
    switch (prob.params[std::size_t(i)].kind) {
      case K::PointLocation: prob.lower[i] = v - bounds.point_box_mm, prob.upper[i] = v + bounds.point_box_mm; break;
      case K::ObstacleTranslation:
        prob.lower[i] = v - bounds.translation_box_mm, prob.upper[i] = v + bounds.translation_box_mm;
        break;
      case K::ObstacleEulerXYZ: prob.lower[i] = -kInf, prob.upper[i] = kInf; break;
      case K::ObstacleDimension: prob.lower[i] = bounds.min_size_mm, prob.upper[i] = kInf; break;
    }
  }
  return prob;
}

Eigen::VectorXd toSI(const NgvFitProblem& prob, const Eigen::VectorXd& p) {
  Eigen::VectorXd t = p;
  for (int i = 0; i < prob.dim(); ++i)
    if (!prob.is_angle[std::size_t(i)]) t[i] *= 1e-3;
  return t;
}

Eigen::VectorXd fromSI(const NgvFitProblem& prob, const Eigen::VectorXd& theta) {
  Eigen::VectorXd p = theta;
  for (int i = 0; i < prob.dim(); ++i)
    if (!prob.is_angle[std::size_t(i)]) p[i] *= 1e3;
  return p;
}

wrapping::MuscleDescription describeAt(const NgvFitProblem& prob, const Eigen::VectorXd& p) {
  return wrapping::withMuscleParameterValues(prob.description, prob.params, toSI(prob, p));
}

NgvResiduals evalNgvResiduals(wrapping::MuscleSensitivityEvaluator& ev, const NgvFitProblem& prob,
                              const Eigen::VectorXd& p, bool with_jacobian) {
  NgvResiduals out;
  if (!p.allFinite()) {
    out.ok = false;
    out.message = "non-finite parameters";
    return out;
  }
  wrapping::MomentArmFit f;
  try {
    ev.setDescription(describeAt(prob, p));
    static const std::vector<wrapping::MuscleParameter> none;
    f = wrapping::calcMomentArmFit(ev, prob.Q, prob.target, with_jacobian ? prob.params : none);
  } catch (const std::exception& e) {  // invalid size (e.g. torus r >= R), solver exception
    out.ok = false;
    out.message = e.what();
    return out;
  }
  if (!f.ok) {
    out.ok = false;
    out.message = f.message;
    return out;
  }
  // Units / sign as calibrate.hpp: res_mm = r_model - r_target = -1000 (r_target - r).
  out.res_mm = -1e3 * f.residual;
  if (with_jacobian) {
    out.jac = -f.jacobian;  // length parameter in mm: the two factors 1000 cancel
    for (int i = 0; i < prob.dim(); ++i)
      if (prob.is_angle[std::size_t(i)]) out.jac.col(i) *= 1e3;
  }
  out.cost = out.res_mm.squaredNorm();
  if (!allFinite(out.res_mm) || (with_jacobian && !allFinite(out.jac))) {
    out.ok = false;
    out.message = "non-finite residual or Jacobian";
  }
  return out;
}

SolveResult solveNgvFrom(const NgvFitProblem& prob, const Eigen::VectorXd& p0, const SolveOptions& opt) {
  const int P = prob.dim();
  SolveResult out;
  out.p = p0;
  if (opt.bounds) out.p = out.p.cwiseMax(prob.lower).cwiseMin(prob.upper);
  long count = 0;
  wrapping::MuscleSensitivityEvaluator ev(prob.description);  // one per solve (= per thread at a time)
  {  // A start whose paths do not solve is dropped here (Ceres would fail on it and log an error).
    const NgvResiduals r0 = evalNgvResiduals(ev, prob, out.p, false);
    ++count;
    if (!r0.ok) {
      out.cost_initial = out.cost = kInf;
      out.fevals = count;
      out.termination = "FAILURE: initial point: " + r0.message;
      return out;
    }
  }
  ceres::Problem problem;
  ceres::CostFunction* cost = nullptr;
  if (opt.gradient == Gradient::Analytic) {
    cost = new NgvCost(prob, &ev, &count);
  } else {
    auto* nd = new ceres::DynamicNumericDiffCostFunction<NgvNumericFunctor, ceres::FORWARD>(
        new NgvNumericFunctor{&prob, &ev, &count});
    nd->AddParameterBlock(P);
    nd->SetNumResiduals(int(prob.Q.rows() * prob.Q.cols()));
    cost = nd;
  }
  problem.AddResidualBlock(cost, nullptr, out.p.data());
  const ceres::Solver::Summary summary =
      detail::runTrustRegion(problem, out.p.data(), P, prob.lower.data(), prob.upper.data(), opt, &count, out);
  if (summary.termination_type == ceres::FAILURE || !std::isfinite(out.cost)) {
    out.cost = kInf;
    out.termination += ": " + summary.message;
  }
  return out;
}

Eigen::VectorXd randomNgvStart(const NgvFitProblem& prob, std::uint64_t seed, int s) {
  std::seed_seq seq{std::uint32_t(seed), std::uint32_t(seed >> 32), std::uint32_t(s), 0x9e37u};
  std::mt19937_64 rng(seq);
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  Eigen::VectorXd p = prob.p_initial;
  for (int i = 0; i < prob.dim(); ++i) {
    switch (prob.params[std::size_t(i)].kind) {
      case K::PointLocation: p[i] += U(-kPointSpreadMm, kPointSpreadMm); break;
      case K::ObstacleTranslation: p[i] += U(-kTranslationSpreadMm, kTranslationSpreadMm); break;
      case K::ObstacleEulerXYZ: p[i] += U(-kAngleSpreadRad, kAngleSpreadRad); break;
      case K::ObstacleDimension: p[i] *= U(kSizeFactorLo, kSizeFactorHi); break;
    }
  }
  return p.cwiseMax(prob.lower).cwiseMin(prob.upper);
}

bool pathsConsistent(const NgvFitProblem& prob, const Eigen::VectorXd& p, double tol_m) {
  wrapping::MuscleDescription d;
  try {
    d = describeAt(prob, p);
  } catch (const std::exception&) {
    return false;
  }
  wrapping::MuscleSensitivityEvaluator warm(d);
  for (Eigen::Index n = 0; n < prob.Q.rows(); ++n) {
    const Eigen::VectorXd q = prob.Q.row(n).transpose();
    wrapping::MuscleSensitivityEvaluator cold(d);
    const wrapping::MuscleSensitivity sw = warm.evaluate(q, {}), sc = cold.evaluate(q, {});
    if (!sw.ok || !sc.ok) return false;
    for (int j : prob.coordinates)
      if (!(std::abs(sw.moment_arm[j] - sc.moment_arm[j]) <= tol_m)) return false;
  }
  return true;
}

NgvMultiStartResult calibrateNgvMultiStart(const NgvFitProblem& prob, const NgvMultiStartOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  NgvMultiStartResult res;
  MultiStartResult& out = res.ms;
  const int offset = opt.include_initial ? 1 : 0;
  const int total = (opt.starts > 0 ? opt.starts : 14 * prob.dim()) + offset;
  out.starts_available = total;
  const double per = double(std::max(1, prob.numFitted()));
  std::vector<SolveResult> results(static_cast<std::size_t>(total));
  auto startPoint = [&](int i) {
    return i < offset ? prob.p_initial : randomNgvStart(prob, opt.seed, i - offset);
  };
  auto runRange = [&](int from, int to) {
    std::atomic<int> next{from};
    auto worker = [&]() {
      for (int s = next++; s < to; s = next++) results[std::size_t(s)] = solveNgvFrom(prob, startPoint(s), opt.solve);
    };
    const int nthreads = std::max(1, std::min(opt.jobs, to - from));
    std::vector<std::thread> pool;
    for (int t = 1; t < nthreads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  };
  int best = -1, ran = 0, round = 0;
  auto norm = [&](int s) { return s < 0 ? kInf : results[std::size_t(s)].cost / per; };
  const int batch = std::max({1, opt.batch, opt.jobs});
  while (ran < total) {
    const int to = std::min(total, ran + batch);
    runRange(ran, to);
    for (int s = ran; s < to; ++s) {
      out.cpu_time_s += results[std::size_t(s)].time_s;
      if (best < 0 || results[std::size_t(s)].cost < results[std::size_t(best)].cost) best = s;
    }
    ran = to;
    ++round;
    if (norm(best) < opt.threshold) {
      out.stage = round == 1 ? 1 : 2;
      break;
    }
  }
  if (!out.stage) out.stage = 5;
  // The lowest-cost consistent start (the engine must find the same paths).
  std::vector<int> order;
  for (int s = 0; s < ran; ++s)
    if (std::isfinite(results[std::size_t(s)].cost)) order.push_back(s);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return results[std::size_t(a)].cost < results[std::size_t(b)].cost; });
  int chosen = -1;
  for (std::size_t i = 0; i < order.size() && i < 14; ++i) {
    if (pathsConsistent(prob, results[std::size_t(order[i])].p)) {
      chosen = order[i];
      res.consistent = true;
      break;
    }
    ++res.rejected;
  }
  if (chosen < 0) chosen = best;
  // Polish with the longer iteration limit (the early exit accepts J/(N m) < k;
  // the validation target needs the local optimum); kept only if still consistent.
  if (chosen >= 0 && std::isfinite(results[std::size_t(chosen)].cost)) {
    SolveOptions so = opt.solve;
    so.max_iterations = opt.final_max_iterations;
    SolveResult polished = solveNgvFrom(prob, results[std::size_t(chosen)].p, so);
    out.cpu_time_s += polished.time_s;
    if (polished.cost <= results[std::size_t(chosen)].cost && (!res.consistent || pathsConsistent(prob, polished.p))) {
      const auto& h0 = results[std::size_t(chosen)].history;
      polished.history.insert(polished.history.begin(), h0.begin(), h0.end());
      polished.cost_initial = results[std::size_t(chosen)].cost_initial;
      polished.iterations += results[std::size_t(chosen)].iterations;
      polished.fevals += results[std::size_t(chosen)].fevals;
      results[std::size_t(chosen)] = polished;
    }
  }
  out.starts_run = ran;
  out.best_start = chosen - offset;
  if (chosen >= 0) out.best = results[std::size_t(chosen)];
  else out.best.cost = kInf;
  out.normalized_cost = norm(chosen);
  for (int s = 0; s < ran; ++s) out.start_costs.push_back(results[std::size_t(s)].cost);
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return res;
}

NgvValidation validateNgv(const NgvFitProblem& prob, const Eigen::VectorXd& p) {
  NgvValidation v;
  v.mean_abs_mm = Eigen::VectorXd::Zero(Eigen::Index(prob.coordinates.size()));
  wrapping::MuscleSensitivityEvaluator ev(describeAt(prob, p));
  const Eigen::Index N = prob.Q.rows();
  for (Eigen::Index n = 0; n < N; ++n) {
    const wrapping::MuscleSensitivity s = ev.evaluate(prob.Q.row(n).transpose(), {});
    if (!s.ok) ++v.failed;
    for (std::size_t k = 0; k < prob.coordinates.size(); ++k) {
      const int j = prob.coordinates[k];
      double e = 1e3 * std::abs(s.moment_arm[j] - prob.target(n, j));
      if (!std::isfinite(e)) e = kInf;
      v.mean_abs_mm[Eigen::Index(k)] += e / double(N);
      v.max_abs_mm = std::max(v.max_abs_mm, e);
    }
  }
  return v;
}

}  // namespace sinew::calibration
