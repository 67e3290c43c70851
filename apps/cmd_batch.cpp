// `sinew batch`: the `sinew id` pipeline over many trials, in parallel, resumable.
// Engine side: sinew/engine/batch.hpp. Documentation: docs/batch.md.
#include <CLI/CLI.hpp>

#include <sinew/engine/batch.hpp>
#include <sinew/engine/errors.hpp>

#include <glob.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "command.hpp"

namespace {

std::vector<std::string> expandGlob(const std::string& pattern) {
  glob_t g{};
  const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
  std::vector<std::string> out;
  if (rc == 0)
    for (size_t i = 0; i < g.gl_pathc; ++i) out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  if (out.empty()) throw sinew::engine::InputError("--motions: no file matches '" + pattern + "'");
  return out;  // glob() sorts
}

std::optional<double> parseLowpass(const std::string& s) {
  if (s == "none" || s == "off") return std::nullopt;
  try {
    size_t pos = 0;
    const double v = std::stod(s, &pos);
    if (pos == s.size() && v > 0 && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument("--lowpass: expected a cutoff in Hz (> 0) or 'none', got '" + s + "'");
}

std::string formatSeconds(double s) {
  char b[32];
  if (s < 60)
    std::snprintf(b, sizeof b, "%.0f s", s);
  else
    std::snprintf(b, sizeof b, "%d min %02d s", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return b;
}

int run(int argc, char** argv) {
  CLI::App app("Run the `sinew id` pipeline (ID, SO, joint reactions) over many trials on a thread pool.\n"
               "Writes OUT/<trial>/ (the sinew id files + batch_metrics.json + input_hash.txt), "
               "OUT/summary.csv and OUT/summary.json. Completed trials with unchanged inputs are skipped "
               "unless --force. Exit status 2 if any trial failed.",
               argv[0]);
  std::string manifest, model, motions, reserves, out, lowpass = "6", criterion = "physiological";
  std::optional<double> start, end;
  double exponent = 2;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool force = false, quiet = false;
  app.add_option("--manifest", manifest, "manifest CSV (trial,model,motion,reserves,start,end,lowpass,criterion,exponent)");
  app.add_option("--model", model, "model (.osim) for --motions");
  app.add_option("--motions", motions, "glob of motion files, e.g. 'dir/*.mot' (quote it)");
  app.add_option("--reserves", reserves, "reserve actuators for --motions");
  app.add_option("--start", start, "first time [s] (--motions)");
  app.add_option("--end", end, "last time [s] (--motions)");
  app.add_option("--lowpass", lowpass, "cutoff [Hz] or 'none' (--motions)")->capture_default_str();
  app.add_option("--criterion", criterion, "physiological|nonphysiological (--motions)")
      ->check(CLI::IsMember({"physiological", "nonphysiological"}));
  app.add_option("--exponent", exponent, "SO activation exponent (--motions)")->capture_default_str();
  app.add_option("--out", out, "output directory")->required();
  app.add_option("--jobs,-j", jobs, "worker threads")->capture_default_str();
  app.add_flag("--force", force, "rerun trials even if their outputs are complete and inputs unchanged");
  app.add_flag("--quiet,-q", quiet, "no progress on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (manifest.empty() == (model.empty() || motions.empty()))
    throw std::invalid_argument("give either --manifest M.csv or both --model M and --motions 'glob'");
  if (jobs < 1) throw std::invalid_argument("--jobs: expected >= 1");

  std::vector<sinew::engine::BatchTrial> trials;
  if (!manifest.empty()) {
    trials = sinew::engine::readManifest(manifest);
  } else {
    sinew::engine::BatchTrial o;
    o.reserves = reserves;
    o.start = start;
    o.end = end;
    o.lowpass_hz = parseLowpass(lowpass);
    o.physiological = criterion == "physiological";
    if (!(exponent >= 1)) throw std::invalid_argument("--exponent: expected p >= 1");
    o.exponent = exponent;
    trials = sinew::engine::trialsFromMotions(model, expandGlob(motions), o);
  }

  sinew::engine::BatchOptions opt;
  opt.out_dir = out;
  opt.jobs = jobs;
  opt.force = force;
  const bool tty = ::isatty(2);
  if (!quiet)
    opt.progress = [tty](int done, int total, int failed, int skipped, double elapsed) {
      const double eta = done > 0 ? elapsed / done * (total - done) : 0;
      std::fprintf(stderr, "%s[batch] %d/%d done, %d failed, %d skipped, %s elapsed, ETA %s%s", tty ? "\r" : "",
                   done, total, failed, skipped, formatSeconds(elapsed).c_str(), formatSeconds(eta).c_str(),
                   tty ? (done == total ? "\n" : "   ") : "\n");
      std::fflush(stderr);
    };
  const auto s = sinew::engine::runBatch(trials, opt);

  int flagged = 0;
  for (const auto& t : s.trials)
    for (const auto& j : t.joints) flagged += j.reserve_flag ? 1 : 0;
  std::printf("sinew batch: %zu trials (%d ok, %d skipped, %d failed) with %d job(s) in %.2f s -> %s\n",
              s.trials.size(), static_cast<int>(s.trials.size()) - s.failed - s.skipped, s.skipped, s.failed, jobs,
              s.wall_s, out.c_str());
  if (flagged) std::printf("  %d trial-joint(s) with max |reserve| > 10%% of the peak joint moment\n", flagged);
  for (const auto& t : s.trials)
    if (t.status == sinew::engine::TrialResult::Status::Failed)
      std::printf("  FAILED %s: %s\n", t.trial.id.c_str(), t.error.c_str());
  std::printf("  summary: %s/summary.csv, %s/summary.json\n", out.c_str(), out.c_str());
  return s.failed ? 2 : 0;
}

const bool registered = sinew::app::registerCommand(
    {"batch", "run the id pipeline over many trials (manifest or motion glob), parallel and resumable", &run});

}  // namespace
