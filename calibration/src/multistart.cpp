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

MultiStartResult calibrateMultiStart(const MuscleProblem& prob, const MultiStartOptions& opt) {
  const MusclePath& mp = *prob.path;
  const auto t0 = std::chrono::steady_clock::now();
  MultiStartResult out;
  const int total = opt.starts > 0 ? opt.starts : 14 * mp.dim;
  out.starts_available = total;
  const double per = static_cast<double>(std::max<size_t>(1, prob.poses.size() * mp.coordinates.size()));
  std::vector<SolveResult> results(static_cast<size_t>(total));

  auto runRange = [&](int from, int to, const SolveOptions& so, const std::vector<Eigen::VectorXd>* from_points) {
    std::atomic<int> next{from};
    auto worker = [&]() {
      for (int s = next++; s < to; s = next++) {
        const Eigen::VectorXd p0 =
            from_points ? (*from_points)[static_cast<size_t>(s - from)] : randomInitialPoint(mp, *prob.chain, opt.seed, s);
        results[static_cast<size_t>(s)] = solveFrom(prob, p0, so);
      }
    };
    const int nthreads = std::max(1, std::min(opt.jobs, to - from));
    std::vector<std::thread> pool;
    for (int t = 1; t < nthreads; ++t) pool.emplace_back(worker);
    worker();
    for (auto& t : pool) t.join();
  };
  // Best so far over separable blocks (separableBlocks): each block takes its
  // parameters from the start with the lowest non-smooth J_b. The combination is
  // evaluated as a whole and kept only if it beats the best single start.
  const std::vector<SeparableBlock> blocks = separableBlocks(mp, *prob.chain);
  auto blockCost = [&](const SolveResult& r, const SeparableBlock& b) {
    double c = 0;
    for (int col : b.columns) c += r.column_cost_nonsmooth[col];
    return c;
  };
  SolveResult best_r;
  bool have_best = false;
  int best_single = -1;
  std::vector<int> best_from;
  const Smoothing hard = [&] {
    Smoothing h = prob.smoothing;
    h.smooth = false;
    return h;
  }();
  auto recombine = [&](int count) {
    int single = -1;
    for (int s = 0; s < count; ++s)
      if (single < 0 || results[s].cost_nonsmooth < results[single].cost_nonsmooth) single = s;
    if (single < 0) return;
    best_single = single;
    best_r = results[single];
    best_from.assign(blocks.size(), single);
    have_best = true;
    if (blocks.size() < 2) return;
    SolveResult comb = results[single];
    std::vector<int> from(blocks.size(), single);
    for (size_t b = 0; b < blocks.size(); ++b) {
      for (int s = 0; s < count; ++s)
        if (blockCost(results[s], blocks[b]) < blockCost(results[from[b]], blocks[b])) from[b] = s;
      for (int i : blocks[b].params) comb.p[i] = results[from[b]].p[i];
      comb.hit_iteration_limit = comb.hit_iteration_limit || results[from[b]].hit_iteration_limit;
      comb.iterations = std::max(comb.iterations, results[from[b]].iterations);
    }
    if (from == best_from) return;
    comb.column_cost_nonsmooth = columnCosts(prob, comb.p, hard);
    comb.cost_nonsmooth = comb.column_cost_nonsmooth.sum();
    if (!(comb.cost_nonsmooth < best_r.cost_nonsmooth)) return;
    comb.cost = costJ(prob, comb.p, prob.smoothing);
    best_r = std::move(comb);
    best_from = from;
  };
  auto bestNorm = [&]() { return have_best ? best_r.cost_nonsmooth / per : std::numeric_limits<double>::infinity(); };
  int ran = 0;
  auto stageTo = [&](int to) {
    to = std::min(to, total);
    if (to <= ran) return;
    runRange(ran, to, opt.solve, nullptr);
    for (int s = ran; s < to; ++s) out.cpu_time_s += results[s].time_s;
    ran = to;
    recombine(ran);
  };
  const double k = opt.threshold;
  stageTo(kFirstStage);
  if (bestNorm() < k) out.stage = 1;
  if (!out.stage) {
    stageTo(kSecondStage);
    if (bestNorm() < k) out.stage = 2;
  }
  if (!out.stage) {
    // Stage 3 (until < 100k), with our stall stop: no relative improvement of
    // opt.stall_improvement over opt.stall_batches batches ends it (targets that no
    // path of the structure fits, e.g. two geodesic branches, never reach 100k).
    std::vector<double> after;  // best J/(N m) after each stage-3 batch
    while (bestNorm() >= 100 * k && ran < total) {
      stageTo(ran + std::max(opt.batch, opt.jobs));
      after.push_back(bestNorm());
      const size_t nb = static_cast<size_t>(std::max(0, opt.stall_batches));
      const bool flat = after.size() > nb && after.back() > (1 - opt.stall_improvement) * after[after.size() - 1 - nb];
      if (nb > 0 && flat) {
        out.stalled = true;
        break;
      }
    }
    if (bestNorm() < 100 * k) out.stage = 3;
  }
  if (bestNorm() >= k) {
    // The 14 lowest costs that stopped at the iteration limit, continued (Chen2025 §II-C);
    // with separable blocks the 14 lowest J_b of each block (a start good in one
    // block can be poor in another), so up to 14 per block.
    std::vector<int> limited;
    for (int s = 0; s < ran; ++s)
      if (results[s].hit_iteration_limit && std::isfinite(results[s].cost)) limited.push_back(s);
    std::vector<int> lim;
    for (const SeparableBlock& b : blocks) {
      std::vector<int> order = limited;
      std::stable_sort(order.begin(), order.end(),
                       [&](int x, int y) { return blockCost(results[x], b) < blockCost(results[y], b); });
      if (order.size() > static_cast<size_t>(kRefineCount)) order.resize(kRefineCount);
      for (int s : order)
        if (std::find(lim.begin(), lim.end(), s) == lim.end()) lim.push_back(s);
    }
    if (!lim.empty()) {
      std::vector<Eigen::VectorXd> pts;
      for (int s : lim) pts.push_back(results[s].p);
      SolveOptions so = opt.solve;
      so.max_iterations = opt.final_max_iterations;
      results.resize(static_cast<size_t>(ran) + lim.size());
      runRange(ran, ran + static_cast<int>(lim.size()), so, &pts);
      for (size_t i = 0; i < lim.size(); ++i) out.cpu_time_s += results[static_cast<size_t>(ran) + i].time_s;
      recombine(static_cast<int>(results.size()));
      if (bestNorm() < k) out.stage = 4;
    }
    if (!out.stage) out.stage = 5;
  }
  // Polish the best point with the longer iteration limit (the multi-start's
  // early exit accepts J/(N m) < k; the validation target needs the local optimum),
  // with sharper soft steps in turn (smoothing continuation: the smooth model's
  // optimum moves towards the non-smooth one that Eq. (17) validates).
  {
    SolveOptions so = opt.solve;
    so.max_iterations = opt.final_max_iterations;
    SolveResult cur = best_r;
    for (double factor : opt.polish_gain_factors) {
      MuscleProblem sharper = prob;
      sharper.smoothing.step_gain *= factor;
      SolveResult polished = solveFrom(sharper, cur.p, so);
      out.cpu_time_s += polished.time_s;
      if (!(polished.cost_nonsmooth <= cur.cost_nonsmooth)) continue;
      polished.history.insert(polished.history.begin(), cur.history.begin(), cur.history.end());
      cur = std::move(polished);
    }
    best_r = std::move(cur);
  }
  out.starts_run = ran;
  out.best_start = best_single < ran ? best_single : -1;
  for (int s : best_from) out.block_starts.push_back(s < ran ? s : -1);
  out.best = best_r;
  out.normalized_cost = bestNorm();
  for (int s = 0; s < ran; ++s) out.start_costs.push_back(results[s].cost);
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace sinew::calibration
