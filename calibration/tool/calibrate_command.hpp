// `sinew calibrate` as library functions (apps/cmd_calibrate.cpp parses the
// options and calls these): --make-targets, and the obstacle-set method
// (Chen et al., IEEE TBME 2025): smoothed obstacle-set paths, exact Jacobian,
// Ceres, multi-start, validation with the non-smooth method (Eq. 17) and with
// the engine on the written .osim. The NGV method: calibrate_ngv.hpp.
#pragma once

#include <sinew/models/model.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace sinew::calibration::tool {

/// Options of the obstacle-set method. The command layer has checked usage:
/// motion and moment-arm files given, noise parsed into noise_rel / noise_abs_mm.
struct CalibrateCommandOptions {
  std::string model_file, motion_file;
  std::vector<std::string> arm_files, validate;  ///< validate: motion, then its moment-arm files
  std::string muscles = "all";                   ///< name, comma list or "all"
  std::string structure = "original";            ///< original|modified|single-cylinder|double-cylinder
  std::string noise;                             ///< "REL,ABS_MM" as given, or empty
  double noise_rel = 0, noise_abs_mm = 0;        ///< parsed from `noise`
  int starts = 0, jobs = 2, compare = 0, stall_batches = 0;
  double threshold = 0.01;                       ///< k [mm^2]
  std::string algorithm = "dogleg", gradient = "analytic";
  std::uint64_t seed = 1;
  // Default unwrap (not Chen2025's push): the written .osim must be one OpenSim
  // and the engine reproduce (docs/calibration.md, "Anchors inside cylinders").
  std::string inside_anchors = "unwrap";         ///< push|unwrap|keep-out
  double clearance_mm = 1.0, clearance_weight = 10.0;  ///< keep-out residual w max(0, R + c - rho)
  std::string idle_obstacles = "drop";           ///< drop|keep (original structure)
  std::string out_dir = "sinew_calibrate_results";
};

/// --make-targets N,M: writes N calibration (seed) and M validation (seed + 7919)
/// configurations with the engine's moment arms of `model` to `out_dir`, printing
/// each file written and the counts; returns the process exit code (0).
int runMakeTargetsCommand(const models::Model& model, int n, int m, std::uint64_t seed, const std::string& out_dir);

/// Runs the whole obstacle-set calibration: per muscle multi-start fit,
/// validation, gradient comparison; then the calibrated .osim, its engine
/// validation, calibration.json, summary.md, cost_history.csv, moment_arms.csv and
/// report.html in opt.out_dir. Returns the process exit code (0). Throws
/// CalibrationError naming the file or muscle on bad input.
int runCalibrateCommand(const CalibrateCommandOptions& opt, const models::Model& model);

}  // namespace sinew::calibration::tool
