// The records of a `sinew batch` run and their files, without Simbody: the
// trial list (manifest CSV), per-trial results and metrics (batch_metrics.json),
// the batch summary (summary.csv / summary.json). The batch runner (batch.hpp)
// writes them; the report (sinew/report/batch_report.hpp) reads them back.
#pragma once

#include <sinew/error.hpp>
#include <sinew/models/result_set.hpp>

#include <optional>
#include <string>
#include <vector>

namespace sinew::batch {

/// Bad batch input or unusable output: a malformed manifest row (file, line,
/// column), duplicate or invalid trial ids, unreadable metrics, a write that failed.
class BatchError : public Error {
 public:
  using Error::Error;
};

struct BatchTrial {
  std::string id;                       ///< output sub-directory name ([A-Za-z0-9._-]+)
  std::string model, motion, reserves;  ///< file paths (reserves optional: empty)
  std::string external_loads;           ///< OpenSim ExternalLoads XML (optional: empty)
  std::optional<double> start, end;     ///< time range [s]
  std::optional<double> lowpass_hz = 6.0;  ///< nullopt = no filter
  bool physiological = true;            ///< criterion physiological|nonphysiological
  double exponent = 2;
};

/// Reads a manifest CSV: header `trial,model,motion,reserves,external_loads,start,end,
/// lowpass,criterion,exponent` (columns in any order; trial, model, motion required),
/// one trial per line, no quoting; empty cells take the defaults of BatchTrial
/// (lowpass: Hz or `none`). Relative paths are relative to the manifest's
/// directory. '#' lines and blank lines are skipped. Throws BatchError naming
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

struct BatchSummary {
  std::vector<TrialResult> trials;    ///< in input order
  int failed = 0, skipped = 0;
  double wall_s = 0;
  int interrupted = 0;                ///< *stop when stopped early (then unfinished trials are Failed)
  /// Trials that ran (Ok or Skipped = resumed) with failed SO frames or non-converged
  /// paths: status "solver-failures" in the summary files.
  int solverFailures() const {
    int n = 0;
    for (const auto& t : trials) n += t.status != TrialResult::Status::Failed && (t.so_failures || t.path_failures);
    return n;
  }
};

/// Reads OUT/<r.trial.id>/batch_metrics.json into r (frames, failure counts,
/// joints), e.g. for a trial another process ran. Throws BatchError.
void readTrialMetrics(const std::string& out_dir, TrialResult& r);

/// batch_metrics.json of a trial: frames, failure counts and JointMetrics (full precision).
std::string metricsJson(const TrialResult& res);
/// Reads a batch_metrics.json file into res (frames, failure counts, joints). Throws BatchError.
void readMetrics(const std::string& path, TrialResult& res);

/// Stages summary.csv / summary.json of `s` in `set` (committed by the caller
/// together with the report).
void writeBatchSummary(const BatchSummary& s, models::StagedFiles& set);

}  // namespace sinew::batch
