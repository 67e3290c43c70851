// Internals of batch.cpp / batch_metrics.cpp (not installed).
#pragma once

#include <sinew/engine/batch.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/model.hpp>

#include <string>

namespace sinew::engine::batch_detail {

/// Fills res.frames, so/path failure counts and res.joints from a pipeline result.
void computeMetrics(const models::Model& model, const PipelineOptions& opt, const PipelineResult& r,
                    TrialResult& res);
/// The per-trial summary.json (the `sinew id` keys, without timings).
std::string trialSummaryJson(const TrialResult& res, bool in_degrees, const PipelineResult& r);
/// batch_metrics.json: frames, failure counts and JointMetrics (full precision).
std::string metricsJson(const TrialResult& res);
/// Reads batch_metrics.json back into res (for a skipped trial). Throws InputError.
void readMetrics(const std::string& path, TrialResult& res);

}  // namespace sinew::engine::batch_detail
