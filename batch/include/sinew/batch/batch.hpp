// `sinew batch`: the `sinew id` pipeline over many trials in worker processes.
//
// Trials come from a manifest CSV (one row per trial; see readManifest) or
// from a model + list of motions. Each distinct model file is read once, then
// `jobs` worker processes are forked (once each) and share the description
// copy-on-write; trial indices go to them over pipes. Processes, not threads,
// because Ipopt's MUMPS (Debian libmumps-seq) is not thread-safe. Every trial
// runs runPipeline(), which builds its own Engine (Simbody system + state + NGV
// workspace); the model itself is safe to evaluate from several threads.
//
// Per trial, OUT/<trial>/ holds the files `sinew id` writes (summary.json
// without timings), batch_metrics.json (per-joint peaks, see JointMetrics) and
// input_hash.txt. They are written into OUT/.<trial>.tmp-<pid> and renamed
// into place, so an interrupted batch leaves no half trial. A trial whose
// directory has an input_hash.txt matching the current inputs (model, motion,
// reserves bytes + options) is skipped unless `force`. Nothing in OUT/<trial>/
// depends on timing or on the number of workers.
#pragma once

#include <sinew/batch/records.hpp>

#include <csignal>
#include <functional>
#include <string>
#include <vector>

namespace sinew::batch {

struct BatchOptions {
  std::string out_dir;
  int jobs = 1;                       ///< worker processes (forked once each, see batch_workers.hpp)
  bool in_process = false;            ///< run trials sequentially in this process instead (no fork)
  bool force = false;
  bool remove_leftovers = true;       ///< remove OUT/.<trial>.tmp-* of an interrupted run at start
  bool write_summary = true;          ///< write OUT/summary.csv/json (false: e.g. an MPI rank's share)
  bool report = true;                 ///< also write OUT/report.html (needs write_summary)
  /// If set and non-zero (e.g. from a SIGINT handler: the signal number), the
  /// batch stops: finished trials are kept, running ones killed and their
  /// temporary dirs removed, summary and report are not rewritten.
  const volatile std::sig_atomic_t* stop = nullptr;
  /// Called (under a lock) after each trial: done, total, failures, elapsed [s].
  std::function<void(int done, int total, int failed, int skipped, double elapsed)> progress;
};

/// Runs all trials (jobs worker processes), writes OUT/<trial>/ per trial,
/// OUT/summary.csv + OUT/summary.json and OUT/report.html. Never throws for a failing trial (it is
/// recorded); throws BatchError for duplicate trial ids or an unusable out_dir.
BatchSummary runBatch(const std::vector<BatchTrial>& trials, const BatchOptions& options);

/// Hash (hex FNV-1a 64) of a trial's input bytes (model, motion, reserves) and options.
std::string trialInputHash(const BatchTrial& t);

}  // namespace sinew::batch
