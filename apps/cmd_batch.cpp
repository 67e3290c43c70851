// `sinew batch`: the `sinew id` pipeline over many trials, in parallel, resumable.
// Engine side: sinew/batch/batch.hpp. Documentation: docs/batch.md.
#include <CLI/CLI.hpp>

#include <sinew/batch/batch.hpp>
#include <sinew/engine/errors.hpp>
#include <sinew/models/output_lock.hpp>

#include <glob.h>
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "cli_common.hpp"
#ifdef SINEW_WITH_MPI
#include <sinew/batch/batch_mpi.hpp>
#endif
#include "command.hpp"

namespace {

using sinew::app::parseLowpass;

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

volatile std::sig_atomic_t g_stop = 0;  // signal number of SIGINT/SIGTERM

void onBatchStopSignal(int sig) {
  if (g_stop == 0) g_stop = sig;
}

// SIGINT/SIGTERM stop the batch cleanly (runBatch polls g_stop); no SA_RESTART,
// so a waiting poll() returns at once.
void installStopHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onBatchStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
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
  CLI::App app("Run the `sinew id` pipeline (ID, SO, joint reactions) over many trials in worker processes.\n"
               "Writes OUT/<trial>/ (the sinew id files + batch_metrics.json + input_hash.txt), "
               "OUT/summary.csv, OUT/summary.json and OUT/report.html. Completed trials with unchanged inputs are "
               "skipped unless --force. Exit status 2 if any trial failed; SIGINT/SIGTERM keep finished trials, "
               "discard running ones and exit 128+signal.",
               argv[0]);
  std::string manifest, model, motions, reserves, out, lowpass = "6", criterion = "physiological";
  std::optional<double> start, end;
  double exponent = 2;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool force = false, quiet = false, in_process = false, no_report = false;
  app.add_option("--manifest", manifest, "manifest CSV (trial,model,motion,reserves,start,end,lowpass,criterion,exponent)");
  app.add_option("model,--model", model, "model (.osim) for --motions, positional or --model");
  app.add_option("--motions", motions, "glob of motion files, e.g. 'dir/*.mot' (quote it)");
  app.add_option("--reserves", reserves, "reserve actuators for --motions");
  app.add_option("--start", start, "first time [s] (--motions)");
  app.add_option("--end", end, "last time [s] (--motions)");
  app.add_option("--lowpass", lowpass, "cutoff [Hz] or 'none' (--motions)")->capture_default_str();
  app.add_option("--criterion", criterion, "physiological|nonphysiological (--motions)")
      ->check(CLI::IsMember({"physiological", "nonphysiological"}));
  app.add_option("--exponent", exponent, "SO activation exponent (--motions)")->capture_default_str();
  app.add_option("--out", out, "output directory")->required()->check(sinew::app::checkOutputPath);
  app.add_option("--jobs,-j", jobs, "worker processes")->capture_default_str();
  app.add_flag("--in-process", in_process, "run the trials one after another in this process (no workers)");
  app.add_flag("--no-report", no_report, "do not write OUT/report.html");
  app.add_flag("--force", force, "rerun trials even if their outputs are complete and inputs unchanged");
  app.add_flag("--quiet,-q", quiet, "no progress on stderr");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sinew::app::parseFailure(app, e);
  }
  if (manifest.empty() == (model.empty() || motions.empty()))
    throw sinew::app::UsageError("give either --manifest M.csv or both --model M and --motions 'glob'");
  if (jobs < 1) throw sinew::app::UsageError("--jobs: expected >= 1");

  std::vector<sinew::batch::BatchTrial> trials;
  if (!manifest.empty()) {
    trials = sinew::batch::readManifest(manifest);
  } else {
    sinew::batch::BatchTrial o;
    o.reserves = reserves;
    o.start = start;
    o.end = end;
    o.lowpass_hz = parseLowpass(lowpass);
    o.physiological = criterion == "physiological";
    if (!(exponent >= 1)) throw sinew::app::UsageError("--exponent: expected p >= 1");
    o.exponent = exponent;
    trials = sinew::batch::trialsFromMotions(model, expandGlob(motions), o);
  }

  sinew::batch::BatchOptions opt;
  opt.out_dir = out;
  opt.jobs = jobs;
  opt.force = force;
  opt.in_process = in_process;
  opt.report = !no_report;
  opt.stop = &g_stop;
  // One writer per output folder: a second `sinew batch` on the same --out used
  // to delete the first one's running trials as leftovers (issue 24). Under
  // mpirun every rank runs this command, so the folder is not locked there.
  std::optional<sinew::models::OutputDirLock> lock;
#ifdef SINEW_WITH_MPI
  if (!sinew::batch::launchedByMpirun()) lock.emplace(out);
#else
  lock.emplace(out);
#endif
  if (lock && lock->notice()) std::fprintf(stderr, "notice: %s\n", lock->notice()->c_str());
  const bool tty = ::isatty(2);
  if (!quiet)
    opt.progress = [tty](int done, int total, int failed, int skipped, double elapsed) {
      // ETA from the trials that ran: resumed (skipped) trials finish at once and
      // used to make the ETA near 0 s with most of the work left (issue 23).
      const int ran = done - skipped;
      const std::string eta = done == total ? "0 s"
                              : ran > 0     ? formatSeconds(elapsed / ran * (total - done))
                                            : std::string("unknown until a trial finishes");
      std::fprintf(stderr, "%s[batch] %d/%d done, %d failed, %d skipped, %s elapsed, ETA %s%s", tty ? "\r" : "",
                   done, total, failed, skipped, formatSeconds(elapsed).c_str(), eta.c_str(),
                   tty ? (done == total ? "\n" : "   ") : "\n");
      std::fflush(stderr);
    };
#ifdef SINEW_WITH_MPI
  int rank = 0, ranks = 1;
  const bool mpi = sinew::batch::launchedByMpirun();
  if (!mpi) installStopHandlers();  // under mpirun, mpirun handles signals
  const auto s = mpi ? sinew::batch::runBatchMpi(trials, opt, rank, ranks) : sinew::batch::runBatch(trials, opt);
  if (rank != 0) return s.failed ? 2 : 0;  // rank 0 reports for all
  const std::string workers = mpi ? std::to_string(ranks) + " MPI rank(s)" : std::to_string(jobs) + " job(s)";
#else
  installStopHandlers();
  const auto s = sinew::batch::runBatch(trials, opt);
  const std::string workers = std::to_string(opt.in_process ? 1 : jobs) + " job(s)";
#endif
  if (s.interrupted) {
    int finished = 0;
    for (const auto& t : s.trials)
      finished += t.status != sinew::batch::TrialResult::Status::Failed ? 1 : 0;
    std::fprintf(stderr,
                 "\nsinew batch: interrupted by %s: %d of %zu trials complete in %s (kept), running trials "
                 "discarded; summary and report not updated. Rerun the same command to resume.\n",
                 s.interrupted == SIGINT ? "SIGINT" : s.interrupted == SIGTERM ? "SIGTERM" : "a signal", finished,
                 s.trials.size(), out.c_str());
    return 128 + s.interrupted;
  }

  int flagged = 0;
  for (const auto& t : s.trials)
    for (const auto& j : t.joints) flagged += j.reserve_flag ? 1 : 0;
  const int solver = s.solverFailures();
  int solver_ran = 0;  // of them, trials that ran now (not resumed)
  for (const auto& t : s.trials)
    solver_ran += t.status == sinew::batch::TrialResult::Status::Ok && (t.so_failures || t.path_failures);
  std::printf("sinew batch: %zu trials (%d ok, %d solver-failures, %d skipped, %d failed) with %s in %.2f s -> %s\n",
              s.trials.size(), static_cast<int>(s.trials.size()) - s.failed - s.skipped - solver_ran, solver,
              s.skipped, s.failed, workers.c_str(), s.wall_s, out.c_str());
  if (flagged) std::printf("  %d trial-joint(s) with max |reserve| > 10%% of the peak joint moment\n", flagged);
  for (const auto& t : s.trials)
    if (t.status == sinew::batch::TrialResult::Status::Failed)
      std::printf("  FAILED %s: %s\n", t.trial.id.c_str(), t.error.c_str());
    else if (t.so_failures || t.path_failures)
      std::printf("  SOLVER FAILURES %s: %d static-optimization frame(s), %d frame(s) with a non-converged path\n",
                  t.trial.id.c_str(), t.so_failures, t.path_failures);
  std::printf("  summary: %s/summary.csv, %s/summary.json%s\n", out.c_str(), out.c_str(),
              no_report ? "" : (", report: " + out + "/report.html").c_str());
  // As sinew id: 3 when a trial ran but some of its frames failed to solve.
  return s.failed ? 2 : solver ? 3 : 0;
}

const bool registered = sinew::app::registerCommand(
    {"batch", "run the id pipeline over many trials (manifest or motion glob), parallel and resumable", &run});

}  // namespace
