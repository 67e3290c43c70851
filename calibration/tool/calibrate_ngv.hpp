// `sinew calibrate --method ngv`: calibrates the true NGV path of each muscle
// (points, wrap-object poses and sizes; sinew/calibration/ngv_fit.hpp), writes the
// calibrated .osim (one wrap object per muscle, pinned to its segment), reloads it
// in the engine and reports validation errors in the same OUT/ layout and
// calibration.json schema as the obstacle-set method (plus "method": "ngv").
#pragma once

#include <sinew/models/model.hpp>
#include <sinew/wrapping/muscle_sensitivity.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace sinew::calibration::tool {

struct NgvCommandOptions {
  std::string model_file, motion_file;
  std::vector<std::string> arm_files, validate;  ///< validate: motion, then its moment-arm files
  std::string muscles = "all";                   ///< name, comma list or "all"
  std::string structure = "original";            ///< only "original" (the model's own NGV structure)
  std::string noise;                             ///< "REL,ABS_MM" or empty
  int starts = 0, jobs = 2, compare = 0;
  double threshold = 0.01;                       ///< k [mm^2]
  std::string algorithm = "dogleg", gradient = "analytic";
  std::uint64_t seed = 1;
  bool include_initial = false;                  ///< also start at the model's own parameters
  std::string out_dir = "sinew_calibration";
};

/// Runs the whole NGV calibration; returns the process exit code (0). Throws
/// CalibrationError naming the file or muscle on bad input.
int runNgvCommand(const NgvCommandOptions& opt, const models::Model& model);

/// Copies `in_osim` to `out_osim` (atomically) with each muscle's path points
/// set and each of its wrap objects replaced by its own copy "<object>_<muscle>"
/// (same type and body, calibrated translation / xyz_body_rotation / sizes; the
/// muscle's PathWrap points to it, range pinned to the segment it was calibrated
/// on). OpenSim 4 layout only; throws CalibrationError naming file and element.
void writeNgvCalibratedOsim(const std::string& in_osim, const std::vector<wrapping::MuscleDescription>& muscles,
                            const std::string& out_osim);

}  // namespace sinew::calibration::tool
