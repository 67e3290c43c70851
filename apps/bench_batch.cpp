// `sinew bench batch`: trials per second of `sinew batch` with 1 and 2 workers
// on the shipped arm26 batch (data/arm26/batch/manifest.csv), --force each time.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <sinew/engine/batch.hpp>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench.hpp"

namespace {

namespace fs = std::filesystem;

std::string defaultManifest() {
  const std::string rel = "arm26/batch/manifest.csv";
  if (const char* env = std::getenv("SINEW_DATA_DIR")) return (fs::path(env) / rel).string();
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (fs::path p = exe.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
      if (fs::exists(p / "data" / rel)) return (p / "data" / rel).string();
  return (fs::path("data") / rel).string();
}

int run(int argc, char** argv) {
  CLI::App app("trials/s of sinew batch with 1 and 2 workers on the shipped arm26 batch", argv[0]);
  std::string manifest = defaultManifest();
  int trials = 0;
  bool as_json = false;
  app.add_option("--manifest", manifest, "manifest CSV")->capture_default_str();
  app.add_option("--trials", trials, "use only the first N trials (0 = all)");
  app.add_flag("--json", as_json, "JSON on stdout: {trials, jobs1_trials_per_s, jobs2_trials_per_s, speedup}");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  auto list = sinew::engine::readManifest(manifest);
  if (trials > 0 && static_cast<size_t>(trials) < list.size()) list.resize(trials);
  const fs::path out = fs::temp_directory_path() / ("sinew_bench_batch_" + std::to_string(::getpid()));
  double rate[2] = {0, 0};
  int failed = 0;
  for (int jobs = 1; jobs <= 2; ++jobs) {
    sinew::engine::BatchOptions o;
    o.out_dir = out.string();
    o.jobs = jobs;
    o.force = true;
    const auto s = sinew::engine::runBatch(list, o);
    failed += s.failed;
    rate[jobs - 1] = s.wall_s > 0 ? static_cast<double>(list.size()) / s.wall_s : 0;
  }
  std::error_code ec;
  fs::remove_all(out, ec);
  const double speedup = rate[0] > 0 ? rate[1] / rate[0] : 0;
  if (as_json) {
    nlohmann::json j{{"trials", list.size()},           {"jobs1_trials_per_s", rate[0]},
                     {"jobs2_trials_per_s", rate[1]},  {"speedup", speedup},
                     {"failed", failed}};
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("sinew bench batch: %zu trials (%s)\n  1 job : %.3f trials/s\n  2 jobs: %.3f trials/s "
                "(speed-up %.2fx)\n",
                list.size(), manifest.c_str(), rate[0], rate[1], speedup);
    if (failed) std::printf("  %d trial run(s) failed\n", failed);
  }
  return failed ? 2 : 0;
}

const bool registered = sinew::app::registerBench({"batch", "sinew batch trials/s with 1 and 2 workers", &run});

}  // namespace
