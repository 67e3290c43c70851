// `sinew bench id --frames N[,N...]`: cost per frame of engine::runPipeline
// against the number of frames (issue 24's scale anomaly: the reactions stage of
// `sinew id --no-so` grew 15x from 1,600 to 3,200 arm26 frames). The motion is
// the given one repeated back and forth (forward, then reversed, ... with times
// continuing at its first step), so every length has the same poses and speeds;
// per stage ms/frame from PipelineTiming, the median over reps. Flat cost per
// frame is expected: the ratio max/min over the sizes is printed (target <= 1.5).
#include "bench_id_scaling.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "sinew/engine/pipeline.hpp"
#include "sinew/models/io.hpp"

namespace sinew::bench {

namespace {

using Clock = std::chrono::steady_clock;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

models::Storage repeatMotion(const models::Storage& base, int frames) {
  const size_t n = base.rows();
  if (n < 2) throw std::invalid_argument("repeatMotion: the motion needs at least 2 rows");
  const double dt = base.time[1] - base.time[0];
  models::Storage out = base;
  out.time.clear();
  out.data.clear();
  out.header.clear();  // nRows etc. of the original would be stale
  out.time.reserve(static_cast<size_t>(frames));
  out.data.reserve(static_cast<size_t>(frames));
  // Row sequence 0 .. n-1, n-2 .. 0, 1 .. : no jump at a seam.
  const size_t period = 2 * (n - 1);
  for (int k = 0; k < frames; ++k) {
    const size_t p = static_cast<size_t>(k) % period;
    const size_t row = p < n ? p : period - p;
    out.time.push_back(base.time[0] + dt * k);
    out.data.push_back(base.data[row]);
  }
  return out;
}

int runIdScaling(const models::Model& model, const std::string& motion_file, const std::vector<int>& frames,
                 int reps, bool run_so, bool json_out) {
  const models::Motion motion = models::readMotion(motion_file, std::nullopt);
  engine::PipelineOptions opt;
  opt.run_static_optimization = run_so;
  nlohmann::json rows = nlohmann::json::array();
  double lo = 0, hi = 0;
  if (!json_out)
    std::printf("sinew bench id --frames: %s repeated back and forth, SO %s, median of %d rep(s), ms per frame\n",
                motion_file.c_str(), run_so ? "on" : "off (as --no-so)", reps);
  if (!json_out)
    std::printf("  %8s %10s %10s %10s %10s %10s %10s\n", "frames", "total", "kinematics", "paths", "id", "so",
                "reactions");
  for (const int n : frames) {
    const models::Storage long_motion = repeatMotion(motion.table, n);
    std::vector<double> total, kin, paths, id, so, reactions;
    for (int r = 0; r < reps; ++r) {
      const engine::PipelineResult res = engine::runPipeline(model, long_motion, motion.in_degrees, opt);
      const engine::PipelineTiming& t = res.timing;
      const double per = 1e3 / std::max(1, res.frames);
      total.push_back(t.total * per);
      kin.push_back(t.kinematics * per);
      paths.push_back(t.paths * per);
      id.push_back(t.inverse_dynamics * per);
      so.push_back(t.static_optimization * per);
      reactions.push_back(t.reactions * per);
    }
    const double m = median(total);
    lo = rows.empty() ? m : std::min(lo, m);
    hi = rows.empty() ? m : std::max(hi, m);
    rows.push_back({{"frames", n},
                    {"ms_per_frame",
                     {{"total", m},
                      {"kinematics", median(kin)},
                      {"paths", median(paths)},
                      {"inverse_dynamics", median(id)},
                      {"static_optimization", median(so)},
                      {"reactions", median(reactions)}}}});
    if (!json_out)
      std::printf("  %8d %10.4f %10.4f %10.4f %10.4f %10.4f %10.4f\n", n, m, median(kin), median(paths), median(id),
                  median(so), median(reactions));
  }
  const double ratio = lo > 0 ? hi / lo : 0;
  if (json_out) {
    nlohmann::json j{{"suite", "id"}, {"mode", "scaling"},       {"motion", motion_file},
                     {"reps", reps},  {"static_optimization", run_so}, {"sizes", rows},
                     {"max_over_min_ms_per_frame", ratio}, {"target_max_over_min", 1.5}};
    std::cout << j.dump(2) << "\n";
  } else {
    std::printf("  max/min total ms per frame over the sizes: %.2f (target <= 1.5)\n", ratio);
  }
  return 0;
}

}  // namespace sinew::bench
