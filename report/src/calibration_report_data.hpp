// Readers of the `sinew calibrate` output files for the report page
// (calibrate_report.hpp): cost_history.csv and moment_arms.csv, by header name,
// so extra columns (e.g. from --method ngv) are ignored.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sinew::report::calib_detail {

/// One optimizer run of cost_history.csv: rows with the same muscle, run,
/// algorithm, gradient and start (a new run also starts where the iteration
/// number goes back).
struct HistoryRun {
  std::string muscle, run, algorithm, gradient, start;
  std::vector<double> iteration, cost_mm2, fevals, time_s;
};

/// Runs in file order. An absent file gives {} (`*present` = false).
std::vector<HistoryRun> readCostHistory(const std::filesystem::path& file, bool* present);

/// One row of moment_arms.csv; NaN for empty cells.
struct MomentArmRow {
  std::string muscle, coordinate, set;
  int configuration = 0;
  std::vector<double> q;  ///< in MomentArmTable::q_names order
  double target_mm = 0, model_mm = 0, engine_mm = 0;
};

struct MomentArmTable {
  bool present = false;
  std::vector<std::string> q_names;  ///< e.g. "r_elbow_flex_deg"
  std::vector<MomentArmRow> rows;
  /// Index of the q column for coordinate `c` ("<c>_deg" or "<c>_m"), -1 if none.
  int qColumn(const std::string& c) const;
  /// Unit of q column i: "deg" or "m".
  std::string qUnit(int i) const;
};

MomentArmTable readMomentArms(const std::filesystem::path& file);

/// Splits one CSV line (no quoting: sinew writes none).
std::vector<std::string> splitCsv(const std::string& line);

}  // namespace sinew::report::calib_detail
