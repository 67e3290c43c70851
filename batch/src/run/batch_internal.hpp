// Internals of batch.cpp / batch_metrics.cpp (not installed).
#pragma once

#include <sinew/batch/batch.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/model.hpp>

#include <string>

namespace sinew::batch::detail {

/// Fills res.frames, so/path failure counts and res.joints from a pipeline result.
void computeMetrics(const models::Model& model, const engine::PipelineOptions& opt, const engine::PipelineResult& r,
                    TrialResult& res);
/// OUT/summary.csv, OUT/summary.json and (if `report`) OUT/report.html, all
/// three or none (issue 24: a full disk used to leave a new summary.csv beside
/// the old summary.json).
void writeBatchOutputs(const BatchSummary& s, const std::string& out_dir, bool report);
/// The per-trial summary.json (the `sinew id` keys, without timings).
std::string trialSummaryJson(const TrialResult& res, bool in_degrees, const engine::PipelineResult& r);

}  // namespace sinew::batch::detail
