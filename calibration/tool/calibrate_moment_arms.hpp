// OUT/moment_arms.csv of `sinew calibrate`: the per-configuration moment arms
// behind the Eq. (17) validation numbers, for the report page's "moment arm vs
// joint angle" charts (sinew/report/calibration_report.hpp) and for other tools.
#pragma once

#include <sinew/calibration/osim_output.hpp>
#include <sinew/models/model.hpp>

#include "calibrate_io.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace sinew::calibration::tool {

/// Writes <out_dir>/moment_arms.csv (temp file + rename) and returns its path.
/// One row per muscle, crossed coordinate, set (calibration | validation) and
/// configuration (0-based row of the motion):
///   muscle,coordinate,set,configuration,<q1>_deg|_m,...,target_mm,model_mm,engine_mm,model_smooth_mm
/// - the coordinate values of the configuration (rotational in degrees, others in m);
/// - target_mm: what was fitted / validated against. Calibration rows carry the same
///   noise as the calibration (makeProblem with noise seed `seed * 977 + i`, i = index
///   of the muscle in `muscles`, as cmd_calibrate); validation rows are noise-free;
/// - model_mm: the non-smooth obstacle-set model at the calibrated p (the model of
///   Chen2025 Eq. 17, calibration::validate);
/// - engine_mm: NGV moment arm of the written `calibrated_osim` in the engine (empty
///   when `calibrated_osim` is empty or the muscle's path did not converge there);
/// - model_smooth_mm: the smoothed obstacle set at p (what J of Chen2025 Eq. 1 was
///   minimized on: sum over a muscle's calibration rows of (target - smooth)^2 = J).
/// Muscles with a null path are skipped.
std::string writeMomentArmsCsv(const std::string& out_dir, const models::Model& model, const calibration::Chain& chain,
                               const std::vector<calibration::CalibratedMuscle>& muscles, const TargetSet& calibration,
                               const TargetSet* validation, double noise_rel, double noise_abs_mm, std::uint64_t seed,
                               const std::string& calibrated_osim, bool inside_anchor_unwraps = false);

}  // namespace sinew::calibration::tool
