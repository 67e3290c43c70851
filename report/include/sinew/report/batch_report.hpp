// OUT/report.html of `sinew batch` and `sinew report`.
#pragma once

#include <string>

namespace sinew::report {

/// Writes OUT/report.html (self-contained: inline CSS/SVG, no network) from
/// OUT/summary.json and the per-trial tables in OUT/<trial>/: summary table with
/// flagged reserves, peak-force bars, reaction |F| and components vs time, SO
/// activations (all trials + mean ± SD), moment arms vs joint angle. Written
/// atomically; returns its path. Throws ReportError if summary.json is missing.
std::string writeBatchReport(const std::string& out_dir);

/// The page writeBatchReport writes, from the batch summary at `summary_json`
/// (a staged summary.json not yet in OUT; `sinew batch` commits the summary
/// files and the report together) and the trial tables in OUT/<trial>/.
std::string renderBatchReport(const std::string& out_dir, const std::string& summary_json);


}  // namespace sinew::report
