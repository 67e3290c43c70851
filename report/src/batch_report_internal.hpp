// Internals of the batch report (batch_report_data.cpp, batch_report.cpp).
#pragma once

#include <sinew/batch/records.hpp>
#include <sinew/models/storage.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace sinew::report {

using batch::TrialResult;

namespace detail {

/// One trial as the report sees it: summary.json entry + the tables in OUT/<trial>/.
struct ReportTrial {
  TrialResult result;               ///< status, error, wall_s, metrics (batch_metrics.json)
  bool has_data = false;            ///< reaction table read
  models::Storage reactions;        ///< JointReaction_ReactionLoads
  models::Storage activation;       ///< *StaticOptimization_activation (empty if SO did not run)
  std::vector<std::string> muscles; ///< muscle names (MuscleAnalysis_Length labels)
  std::vector<models::Storage> moment_arms;  ///< *MuscleAnalysis_MomentArm_<coord>, name = <coord>
  models::Storage motion;           ///< the trial's motion file (coordinate values for moment arms)
  bool motion_in_degrees = true;
  std::vector<std::string> notes;   ///< what could not be read
};

/// Reads OUT/summary.json and, for every trial that ran, its tables.
/// Throws ReportError if summary.json is missing or malformed.
std::vector<ReportTrial> readReportTrials(const std::filesystem::path& out, const std::filesystem::path& summary_json);

/// The whole HTML page: header, trial key, summary table, `charts` (SVG
/// sections), notes and the sinew-check script (batch_report_page.cpp).
std::string renderPage(const std::vector<ReportTrial>& trials, const std::string& charts);

/// Value of column `c` of `s` at time t, linear interpolation; NaN outside [t0, t1].
double sampleAt(const models::Storage& s, int c, double t);

}  // namespace detail
}  // namespace sinew::report
