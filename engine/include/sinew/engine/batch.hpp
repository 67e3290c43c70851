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

#include <csignal>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sinew::engine {

struct BatchTrial {
  std::string id;                       ///< output sub-directory name ([A-Za-z0-9._-]+)
  std::string model, motion, reserves;  ///< file paths (reserves optional: empty)
  std::optional<double> start, end;     ///< time range [s]
  std::optional<double> lowpass_hz = 6.0;  ///< nullopt = no filter
  bool physiological = true;            ///< criterion physiological|nonphysiological
  double exponent = 2;
};

/// Reads a manifest CSV: header `trial,model,motion,reserves,start,end,lowpass,
/// criterion,exponent` (columns in any order; trial, model, motion required),
/// one trial per line, no quoting; empty cells take the defaults of BatchTrial
/// (lowpass: Hz or `none`). Relative paths are relative to the manifest's
/// directory. '#' lines and blank lines are skipped. Throws InputError naming
/// file, line and column on malformed rows, duplicate or invalid trial ids.
std::vector<BatchTrial> readManifest(const std::string& path);

/// One trial per motion file (id = file stem), all with the same options.
std::vector<BatchTrial> trialsFromMotions(const std::string& model, const std::vector<std::string>& motions,
                                          const BatchTrial& options);

/// Per joint reaction (label prefix of JointReaction_ReactionLoads).
struct JointMetrics {
  std::string reaction;               ///< e.g. r_elbow_on_r_ulna_radius_hand_in_ground
  std::string joint;                  ///< joint name (prefix before "_on_")
  double peak_force = 0;              ///< max_t |F| [N]
  double peak_force_time = 0;         ///< [s]
  double distal_weight = 0;           ///< weight of the joint's child body + descendants [N]
  double peak_force_bw = 0;           ///< peak_force / distal_weight (0 if weight is 0)
  double mean_force = 0;              ///< mean_t |F| [N]
  double peak_moment = 0;             ///< max_t |M| [N·m]
  std::string coordinate;             ///< joint coordinate ("" for a weld)
  double peak_joint_moment = 0;       ///< max_t |ID moment| of the coordinate [N·m]
  double max_reserve = 0;             ///< max_t |reserve generalized force| [N·m], 0 if none
  double reserve_share = 0;           ///< max_reserve / peak_joint_moment
  bool reserve_flag = false;          ///< reserve_share > 0.10 (OpenSim rule of thumb)
};

struct TrialResult {
  BatchTrial trial;
  enum class Status { Ok, Failed, Skipped } status = Status::Ok;
  std::string error;                  ///< what() of the failure
  int frames = 0;
  int so_failures = 0, path_failures = 0;
  std::vector<JointMetrics> joints;
  double wall_s = 0;                  ///< wall time of this trial (not in OUT/<trial>/)
  double cpu_s = 0;                   ///< CPU time of the worker process for this trial (0 in-process)
};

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

struct BatchSummary {
  std::vector<TrialResult> trials;    ///< in input order
  int failed = 0, skipped = 0;
  double wall_s = 0;
  int interrupted = 0;                ///< *stop when stopped early (then unfinished trials are Failed)
};

/// Runs all trials (jobs worker processes), writes OUT/<trial>/ per trial,
/// OUT/summary.csv + OUT/summary.json and OUT/report.html. Never throws for a failing trial (it is
/// recorded); throws InputError for duplicate trial ids or an unusable out_dir.
BatchSummary runBatch(const std::vector<BatchTrial>& trials, const BatchOptions& options);

/// Hash (hex FNV-1a 64) of a trial's input bytes (model, motion, reserves) and options.
std::string trialInputHash(const BatchTrial& t);

/// Reads OUT/<r.trial.id>/batch_metrics.json into r (frames, failure counts,
/// joints), e.g. for a trial another process ran. Throws InputError.
void readTrialMetrics(const std::string& out_dir, TrialResult& r);

/// Writes summary.csv / summary.json of `s` into dir (atomically).
void writeBatchSummary(const BatchSummary& s, const std::string& dir);

/// Writes OUT/report.html (self-contained: inline CSS/SVG, no network) from
/// OUT/summary.json and the per-trial tables in OUT/<trial>/: summary table with
/// flagged reserves, peak-force bars, reaction |F| and components vs time, SO
/// activations (all trials + mean ± SD), moment arms vs joint angle. Written
/// atomically; returns its path. Throws InputError if summary.json is missing.
std::string writeBatchReport(const std::string& out_dir);

}  // namespace sinew::engine
