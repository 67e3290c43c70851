// OUT/report.html of `sinew calibrate` (and `sinew report OUT` when OUT holds
// calibration.json): a self-contained page (inline CSS, SVG charts from
// sinew/report/svg_chart.hpp, one small script, no network) drawn only from the
// files in OUT, so regenerating it gives the same bytes:
//   calibration.json   Table-I summary, per-muscle table, gradient comparison,
//                      Eq. (17) validation errors (obstacle-set model and engine);
//   cost_history.csv   J vs iteration and vs function evaluations (log y), the
//                      best run and the --compare-gradients runs (Chen2025 Figs. 2-4);
//                      falls back to calibration.json's "history" when absent;
//   moment_arms.csv    (optional, calibrate_moment_arms.hpp) moment arm vs joint angle
//                      at the validation configurations and the max |error| per
//                      moment arm; without it the red box uses the Eq. (17) means.
// Works for --method obstacle-set and ngv ("method" in calibration.json; absent
// means obstacle-set). The page ends with <pre id="sinew-check"> (JSON counts of
// what was drawn) for scripts/check_page.py.
#pragma once

#include <string>

namespace sinew::report {

/// Moment arms whose validation max |error| exceeds this are listed in the red box [mm].
constexpr double kReportFlagMm = 1.0;

/// The page text. Throws ReportError naming the file (and line) when
/// calibration.json is missing or unreadable or a CSV row is malformed.
std::string renderCalibrationReport(const std::string& out_dir);

/// Writes <out_dir>/report.html atomically (temp file + rename); returns its path.
std::string writeCalibrationReport(const std::string& out_dir);

}  // namespace sinew::report
