// Multi-start with Chen2025's staged schedule (§II-C), parallel threads.
#include <sinew/calibration/calibrate.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <thread>

namespace sinew::calibration {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kAnchorSpreadMm = 30.0;  // Chen2025 §II-C: +-30 mm around the reference values
constexpr double kCentreSpreadMm = 10.0;  // cylinder centre scatter around its line section
constexpr double kRadiusMinMm = 5.0, kRadiusMaxMm = 30.0;
constexpr int kFirstStage = 42, kSecondStage = 84;  // Chen2025 §II-C: 3 and 6 parfor loops of 14
constexpr int kRefineCount = 14;
}  // namespace

Eigen::VectorXd randomInitialPoint(const MusclePath& mp, const Chain& chain, std::uint64_t seed, int s) {
  std::seed_seq seq{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                    static_cast<std::uint32_t>(s), 0x5eedu};
  std::mt19937_64 rng(seq);
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  Eigen::VectorXd p = mp.p_initial;
  for (const auto& a : mp.anchors)
    for (int k = 0; k < 3; ++k) {
      const int i = a.param + k;
      p[i] = std::clamp(mp.p_initial[i] + U(-kAnchorSpreadMm, kAnchorSpreadMm), mp.lower[i], mp.upper[i]);
    }
  const ChainPose pose0 = chain.calcPose(chain.defaultQ());
  auto anchorG = [&](const AnchorDef& a) -> Eigen::Vector3d {
    return pose0.R_GB[a.body] * (1e-3 * p.segment<3>(a.param)) + pose0.p_GB[a.body];
  };
  for (const auto& sd : mp.segments) {
    const Eigen::Vector3d A = anchorG(mp.anchors[sd.anchor_a]), B = anchorG(mp.anchors[sd.anchor_b]);
    const double nsec = static_cast<double>(sd.cylinders.size());
    for (size_t i = 0; i < sd.cylinders.size(); ++i) {
      const CylinderDef& c = mp.cylinders[sd.cylinders[i]];
      const double lambda = U(i / nsec, (i + 1) / nsec);
      Eigen::Vector3d cG = A + lambda * (B - A);
      for (int k = 0; k < 3; ++k) cG[k] += 1e-3 * U(-kCentreSpreadMm, kCentreSpreadMm);
      const Eigen::Vector3d cB = pose0.R_GB[c.body].transpose() * (cG - pose0.p_GB[c.body]);
      p[c.param] = U(kRadiusMinMm, kRadiusMaxMm);
      p.segment<3>(c.param + 1) = 1e3 * cB;
      p[c.param + 4] = U(-kPi, kPi);
      p[c.param + 5] = U(-kPi, kPi);
    }
  }
  return p;
}

namespace {

// State of one multi-start: the results of every start run so far and the best
// point, which combines separable blocks (separableBlocks): each block takes its
// parameters from the start with the lowest non-smooth J_b. The combination is
// evaluated as a whole and kept only if it beats the best single start.
class MultiStart {
 public:
  MultiStart(const MuscleProblem& prob, const MultiStartOptions& opt)
      : prob_(prob), opt_(opt), mp_(*prob.path), total_(opt.starts > 0 ? opt.starts : 14 * mp_.dim) {
    out_.starts_available = total_;
    per_ = static_cast<double>(std::max<size_t>(1, prob.poses.size() * mp_.coordinates.size()));
    results_.resize(static_cast<size_t>(total_));
    blocks_ = separableBlocks(mp_, *prob.chain);
    hard_ = prob.smoothing;
    hard_.smooth = false;
  }

  double bestNorm() const {
    return have_best_ ? best_r_.cost_nonsmooth / per_ : std::numeric_limits<double>::infinity();
  }

  // Stages 1 and 2 (42 and 84 starts), then stage 3 until J/(N m) < 100k.
  void runStages() {
    const double k = opt_.threshold;
    stageTo(kFirstStage);
    if (bestNorm() < k) out_.stage = 1;
    if (!out_.stage) {
      stageTo(kSecondStage);
      if (bestNorm() < k) out_.stage = 2;
    }
    if (!out_.stage) runStage3();
  }

  // The 14 lowest costs that stopped at the iteration limit, continued (Chen2025 §II-C);
  // with separable blocks the 14 lowest J_b of each block (a start good in one
  // block can be poor in another), so up to 14 per block.
  void continueIterationLimited() {
    const std::vector<int> lim = iterationLimitedToContinue();
    if (!lim.empty()) {
      std::vector<Eigen::VectorXd> pts;
      for (int s : lim) pts.push_back(results_[s].p);
      SolveOptions so = opt_.solve;
      so.max_iterations = opt_.final_max_iterations;
      results_.resize(static_cast<size_t>(ran_) + lim.size());
      runRange(ran_, ran_ + static_cast<int>(lim.size()), so, &pts);
      for (size_t i = 0; i < lim.size(); ++i) out_.cpu_time_s += results_[static_cast<size_t>(ran_) + i].time_s;
      recombine(static_cast<int>(results_.size()));
      if (bestNorm() < opt_.threshold) out_.stage = 4;
    }
    if (!out_.stage) out_.stage = 5;
  }

  // Polish the best point with the longer iteration limit (the multi-start's
  // early exit accepts J/(N m) < k; the validation target needs the local optimum),
  // with sharper soft steps in turn (smoothing continuation: the smooth model's
  // optimum moves towards the non-smooth one that Eq. (17) validates).
  void polishBest() {
    SolveOptions so = opt_.solve;
    so.max_iterations = opt_.final_max_iterations;
    SolveResult cur = best_r_;
    for (double factor : opt_.polish_gain_factors) {
      MuscleProblem sharper = prob_;
      sharper.smoothing.step_gain *= factor;
      SolveResult polished = solveFrom(sharper, cur.p, so);
      out_.cpu_time_s += polished.time_s;
      if (!(polished.cost_nonsmooth <= cur.cost_nonsmooth)) continue;
      polished.history.insert(polished.history.begin(), cur.history.begin(), cur.history.end());
      cur = std::move(polished);
    }
    best_r_ = std::move(cur);
  }

  MultiStartResult finish(std::chrono::steady_clock::time_point t0) {
    out_.starts_run = ran_;
    out_.best_start = best_single_ < ran_ ? best_single_ : -1;
    for (int s : best_from_) out_.block_starts.push_back(s < ran_ ? s : -1);
    out_.best = best_r_;
    out_.normalized_cost = bestNorm();
    for (int s = 0; s < ran_; ++s) out_.start_costs.push_back(results_[s].cost);
    out_.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out_;
  }

 private:
  // Starts from..to-1 on opt.jobs threads, from random points or from_points.
  void runRange(int from, int to, const SolveOptions& so, const std::vector<Eigen::VectorXd>* from_points) {
    std::atomic<int> next{from};
    auto worker = [&]() {
      for (int s = next++; s < to; s = next++) {
        const Eigen::VectorXd p0 = from_points ? (*from_points)[static_cast<size_t>(s - from)]
                                               : randomInitialPoint(mp_, *prob_.chain, opt_.seed, s);
        results_[static_cast<size_t>(s)] = solveFrom(prob_, p0, so);
      }
    };
    const int nthreads = std::max(1, std::min(opt_.jobs, to - from));
    std::vector<std::thread> pool;
    for (int t = 1; t < nthreads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  }

  double blockCost(const SolveResult& r, const SeparableBlock& b) const {
    double c = 0;
    for (int col : b.columns) c += r.column_cost_nonsmooth[col];
    return c;
  }

  // Best so far over the first `count` results.
  void recombine(int count) {
    int single = -1;
    for (int s = 0; s < count; ++s)
      if (single < 0 || results_[s].cost_nonsmooth < results_[single].cost_nonsmooth) single = s;
    if (single < 0) return;
    best_single_ = single;
    best_r_ = results_[single];
    best_from_.assign(blocks_.size(), single);
    have_best_ = true;
    if (blocks_.size() < 2) return;
    SolveResult comb = results_[single];
    std::vector<int> from(blocks_.size(), single);
    for (size_t b = 0; b < blocks_.size(); ++b) {
      for (int s = 0; s < count; ++s)
        if (blockCost(results_[s], blocks_[b]) < blockCost(results_[from[b]], blocks_[b])) from[b] = s;
      for (int i : blocks_[b].params) comb.p[i] = results_[from[b]].p[i];
      comb.hit_iteration_limit = comb.hit_iteration_limit || results_[from[b]].hit_iteration_limit;
      comb.iterations = std::max(comb.iterations, results_[from[b]].iterations);
    }
    if (from == best_from_) return;
    comb.column_cost_nonsmooth = columnCosts(prob_, comb.p, hard_);
    comb.cost_nonsmooth = comb.column_cost_nonsmooth.sum();
    if (!(comb.cost_nonsmooth < best_r_.cost_nonsmooth)) return;
    comb.cost = costJ(prob_, comb.p, prob_.smoothing);
    best_r_ = std::move(comb);
    best_from_ = from;
  }

  // Random starts up to `to` (at most total), then the best so far.
  void stageTo(int to) {
    to = std::min(to, total_);
    if (to <= ran_) return;
    runRange(ran_, to, opt_.solve, nullptr);
    for (int s = ran_; s < to; ++s) out_.cpu_time_s += results_[s].time_s;
    ran_ = to;
    recombine(ran_);
  }

  // Stage 3 (until < 100k), with our stall stop: no relative improvement of
  // opt.stall_improvement over opt.stall_batches batches ends it (targets that no
  // path of the structure fits, e.g. two geodesic branches, never reach 100k).
  void runStage3() {
    const double k = opt_.threshold;
    std::vector<double> after;  // best J/(N m) after each stage-3 batch
    while (bestNorm() >= 100 * k && ran_ < total_) {
      stageTo(ran_ + std::max(opt_.batch, opt_.jobs));
      after.push_back(bestNorm());
      const size_t nb = static_cast<size_t>(std::max(0, opt_.stall_batches));
      const bool flat = after.size() > nb && after.back() > (1 - opt_.stall_improvement) * after[after.size() - 1 - nb];
      if (nb > 0 && flat) {
        out_.stalled = true;
        break;
      }
    }
    if (bestNorm() < 100 * k) out_.stage = 3;
  }

  // Starts that hit the iteration limit with a finite cost, up to 14 per block.
  std::vector<int> iterationLimitedToContinue() const {
    std::vector<int> limited;
    for (int s = 0; s < ran_; ++s)
      if (results_[s].hit_iteration_limit && std::isfinite(results_[s].cost)) limited.push_back(s);
    std::vector<int> lim;
    for (const SeparableBlock& b : blocks_) {
      std::vector<int> order = limited;
      std::stable_sort(order.begin(), order.end(),
                       [&](int x, int y) { return blockCost(results_[x], b) < blockCost(results_[y], b); });
      if (order.size() > static_cast<size_t>(kRefineCount)) order.resize(kRefineCount);
      for (int s : order)
        if (std::find(lim.begin(), lim.end(), s) == lim.end()) lim.push_back(s);
    }
    return lim;
  }

  const MuscleProblem& prob_;
  const MultiStartOptions& opt_;
  const MusclePath& mp_;
  const int total_;
  MultiStartResult out_;
  double per_ = 1;  ///< J normalisation: N poses times m coordinates
  std::vector<SolveResult> results_;
  std::vector<SeparableBlock> blocks_;
  Smoothing hard_;  ///< prob.smoothing without smoothing (the non-smooth J)
  SolveResult best_r_;
  bool have_best_ = false;
  int best_single_ = -1;
  std::vector<int> best_from_;
  int ran_ = 0;
};

}  // namespace

MultiStartResult calibrateMultiStart(const MuscleProblem& prob, const MultiStartOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  MultiStart ms(prob, opt);
  ms.runStages();
  if (ms.bestNorm() >= opt.threshold) ms.continueIterationLimited();
  ms.polishBest();
  return ms.finish(t0);
}

}  // namespace sinew::calibration
