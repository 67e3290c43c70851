// `sinew bench batch`: trials per second of `sinew batch` with 1 and 2 worker
// processes on the shipped arm26 batch (data/arm26/batch/manifest.csv), --force
// each time, alternating 1 / 2 workers per repetition (so both see the same
// machine load), medians over the repetitions; CPU time of the workers per
// trial (getrusage of the reaped children); and, for comparison, the wall time
// of single `sinew id` runs (a fresh process each) on the first trials.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <sinew/batch/batch.hpp>

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <sinew/bench/bench.hpp>
#include <sinew/data_path.hpp>

namespace {

namespace fs = std::filesystem;

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double childrenCpuSeconds() {
  rusage ru{};
  ::getrusage(RUSAGE_CHILDREN, &ru);
  return static_cast<double>(ru.ru_utime.tv_sec + ru.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(ru.ru_utime.tv_usec + ru.ru_stime.tv_usec);
}

std::string quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Wall time [s] of one `sinew id` process on trial t (same options as the batch).
double timeSinewId(const sinew::batch::BatchTrial& t, const fs::path& out) {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  std::string cmd = quote(exe.string()) + " id --model " + quote(t.model) + " --motion " + quote(t.motion) +
                    " --out " + quote(out.string()) + " --exponent " + std::to_string(t.exponent) + " --criterion " +
                    (t.physiological ? "physiological" : "nonphysiological") + " --lowpass " +
                    (t.lowpass_hz ? std::to_string(*t.lowpass_hz) : std::string("none"));
  if (!t.reserves.empty()) cmd += " --reserves " + quote(t.reserves);
  if (t.start) cmd += " --start " + std::to_string(*t.start);
  if (t.end) cmd += " --end " + std::to_string(*t.end);
  cmd += " > /dev/null";
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system(cmd.c_str());
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rc == 0 ? s : -1;
}

int run(int argc, char** argv) {
  CLI::App app("trials/s of sinew batch with 1 and 2 worker processes on the shipped arm26 batch", argv[0]);
  std::string manifest = sinew::dataPath("arm26/batch/manifest.csv");
  int trials = 0, reps = 3, id_runs = 3;
  bool as_json = false;
  app.add_option("--manifest", manifest, "manifest CSV")->capture_default_str();
  app.add_option("--trials", trials, "use only the first N trials (0 = all)");
  app.add_option("--reps", reps, "repetitions of each worker count (medians reported)")->capture_default_str();
  app.add_option("--id-runs", id_runs, "single `sinew id` runs for the per-trial comparison (0 = none)")
      ->capture_default_str();
  app.add_flag("--json", as_json,
               "JSON on stdout: trials, reps, jobs1/jobs2 {trials_per_s, wall_s, cpu_s_per_trial} (medians), "
               "speedup, sinew_id_wall_s (median), batch_wall_s_per_trial_1job, failed");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  reps = std::max(1, reps);
  auto list = sinew::batch::readManifest(manifest);
  if (trials > 0 && static_cast<size_t>(trials) < list.size()) list.resize(trials);
  const double n = static_cast<double>(list.size());
  const fs::path out = fs::temp_directory_path() / ("sinew_bench_batch_" + std::to_string(::getpid()));
  std::vector<double> rate[2], wall[2], cpu[2];
  int failed = 0;
  for (int r = 0; r < reps; ++r)
    for (int jobs = 1; jobs <= 2; ++jobs) {
      sinew::batch::BatchOptions o;
      o.out_dir = out.string();
      o.jobs = jobs;
      o.force = true;
      o.report = false;
      const double c0 = childrenCpuSeconds();
      const auto s = sinew::batch::runBatch(list, o);
      failed += s.failed;
      rate[jobs - 1].push_back(s.wall_s > 0 ? n / s.wall_s : 0);
      wall[jobs - 1].push_back(s.wall_s);
      cpu[jobs - 1].push_back((childrenCpuSeconds() - c0) / n);
    }
  std::vector<double> id_wall;
  for (int k = 0; k < id_runs && static_cast<size_t>(k) < list.size(); ++k) {
    const double s = timeSinewId(list[static_cast<size_t>(k)], out / "id");
    if (s < 0) ++failed;
    else id_wall.push_back(s);
  }
  std::error_code ec;
  fs::remove_all(out, ec);
  const double r1 = median(rate[0]), r2 = median(rate[1]);
  const double speedup = r1 > 0 ? r2 / r1 : 0;
  const double per_trial_1 = r1 > 0 ? 1 / r1 : 0;
  if (as_json) {
    auto entry = [&](int k) {
      return nlohmann::json{{"trials_per_s", median(rate[k])},
                            {"wall_s", median(wall[k])},
                            {"cpu_s_per_trial", median(cpu[k])},
                            {"trials_per_s_all", rate[k]}};
    };
    nlohmann::json j{{"trials", list.size()},        {"reps", reps},
                     {"jobs1", entry(0)},            {"jobs2", entry(1)},
                     {"speedup", speedup},           {"sinew_id_wall_s", median(id_wall)},
                     {"batch_wall_s_per_trial_1job", per_trial_1}, {"failed", failed}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("sinew bench batch: %zu trials (%s), %d reps, medians\n", list.size(), manifest.c_str(), reps);
    std::printf("  1 worker : %.2f trials/s (%.2f s per batch, %.1f ms CPU per trial)\n", r1, median(wall[0]),
                1e3 * median(cpu[0]));
    std::printf("  2 workers: %.2f trials/s (%.2f s per batch, %.1f ms CPU per trial)  speed-up %.2fx\n", r2,
                median(wall[1]), 1e3 * median(cpu[1]), speedup);
    if (!id_wall.empty())
      std::printf("  per trial: batch (1 worker) %.1f ms, single `sinew id` process %.1f ms (median of %zu)\n",
                  1e3 * per_trial_1, 1e3 * median(id_wall), id_wall.size());
    if (failed) std::printf("  %d trial run(s) failed\n", failed);
  }
  return failed ? 2 : 0;
}

}  // namespace

namespace sinew::bench {
BenchSuite batchSuite() { return {"batch", "sinew batch trials/s with 1 and 2 worker processes", &run}; }
}  // namespace sinew::bench
