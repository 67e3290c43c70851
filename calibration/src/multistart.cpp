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
  int best = -1;
  auto bestNorm = [&]() { return best < 0 ? std::numeric_limits<double>::infinity() : results[best].cost_nonsmooth / per; };
  int ran = 0;
  auto stageTo = [&](int to) {
    to = std::min(to, total);
    if (to <= ran) return;
    runRange(ran, to, opt.solve, nullptr);
    for (int s = ran; s < to; ++s) {
      out.cpu_time_s += results[s].time_s;
      if (best < 0 || results[s].cost_nonsmooth < results[best].cost_nonsmooth) best = s;
    }
    ran = to;
  };
  const double k = opt.threshold;
  stageTo(kFirstStage);
  if (bestNorm() < k) out.stage = 1;
  if (!out.stage) {
    stageTo(kSecondStage);
    if (bestNorm() < k) out.stage = 2;
  }
  if (!out.stage) {
    while (bestNorm() >= 100 * k && ran < total) stageTo(ran + std::max(opt.batch, opt.jobs));
    if (bestNorm() < 100 * k) out.stage = 3;
  }
  if (bestNorm() >= k) {
    // The 14 lowest costs that stopped at the iteration limit, continued (Chen2025 §II-C).
    std::vector<int> lim;
    for (int s = 0; s < ran; ++s)
      if (results[s].hit_iteration_limit && std::isfinite(results[s].cost)) lim.push_back(s);
    std::sort(lim.begin(), lim.end(), [&](int a, int b) { return results[a].cost_nonsmooth < results[b].cost_nonsmooth; });
    if (lim.size() > static_cast<size_t>(kRefineCount)) lim.resize(kRefineCount);
    if (!lim.empty()) {
      std::vector<Eigen::VectorXd> pts;
      for (int s : lim) pts.push_back(results[s].p);
      SolveOptions so = opt.solve;
      so.max_iterations = opt.final_max_iterations;
      results.resize(static_cast<size_t>(ran) + lim.size());
      runRange(ran, ran + static_cast<int>(lim.size()), so, &pts);
      for (size_t i = 0; i < lim.size(); ++i) {
        const SolveResult& r = results[static_cast<size_t>(ran) + i];
        out.cpu_time_s += r.time_s;
        if (r.cost_nonsmooth < results[best].cost_nonsmooth) best = ran + static_cast<int>(i);
      }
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
    SolveResult cur = results[best];
    for (double factor : opt.polish_gain_factors) {
      MuscleProblem sharper = prob;
      sharper.smoothing.step_gain *= factor;
      SolveResult polished = solveFrom(sharper, cur.p, so);
      out.cpu_time_s += polished.time_s;
      if (!(polished.cost_nonsmooth <= cur.cost_nonsmooth)) continue;
      polished.history.insert(polished.history.begin(), cur.history.begin(), cur.history.end());
      cur = std::move(polished);
    }
    results[best] = std::move(cur);
  }
  out.starts_run = ran;
  out.best_start = best < ran ? best : -1;
  out.best = results[best];
  out.normalized_cost = bestNorm();
  for (int s = 0; s < ran; ++s) out.start_costs.push_back(results[s].cost);
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace sinew::calibration
