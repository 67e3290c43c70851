// The scaling mode of `sinew bench id` (--frames): bench_id_scaling.cpp.
#pragma once

#include <string>
#include <vector>

#include "sinew/models/model.hpp"
#include "sinew/models/storage.hpp"

namespace sinew::bench {

/// `base` repeated back and forth to `frames` rows (0 .. n-1, n-2 .. 0, 1 ..),
/// times continuing at its first step; the header's key=value lines dropped.
models::Storage repeatMotion(const models::Storage& base, int frames);

/// engine::runPipeline on `motion_file` repeated to each of `frames` rows;
/// prints ms per frame per stage (medians of `reps`) and the max/min ratio.
int runIdScaling(const models::Model& model, const std::string& motion_file, const std::vector<int>& frames,
                 int reps, bool run_so, bool json_out);

}  // namespace sinew::bench
