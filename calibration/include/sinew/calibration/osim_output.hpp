// Writes a calibrated copy of an OpenSim 4 .osim file: path points and one
// WrapCylinder per calibrated cylinder (named <source>_<muscle> or cyl<i>_<muscle>,
// so muscles that shared a wrap object in the model get their own), PathWraps
// pinned to their segment by `range`. Modified structures drop the via points.
#pragma once

#include <sinew/calibration/path_structure.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace sinew::calibration {

/// How a calibrated obstacle-set cylinder is written as an OpenSim WrapCylinder.
/// The obstacle set wraps counter-clockwise about +z only (Chen2025 Eqs. 9, 12:
/// wraps where s > 0); OpenSim's nearest equivalent is a quadrant: the frame is
/// turned about z by `gamma` and the quadrant is "x" (one-sided, see
/// wrapping/opensim_cylinder.hpp). gamma is the turn (every 5 degrees, or the
/// mean middle of the wrap arcs) at which OpenSim's rule decides as the obstacle
/// set does at the most calibration configurations; of equals, the one nearest
/// that mean middle. `wraps` = 0 (never wraps there):
/// quadrant "all", gamma 0.
struct WrittenCylinder {
  double gamma = 0;   ///< [rad], third body-fixed XYZ angle
  int wraps = 0;      ///< calibration configurations where the non-smooth method wraps
  double length = 0;  ///< [m]: covers every wrap arc of those configurations
  /// Written with quadrant "x" (one-sided) when it wraps somewhere; false: "all"
  /// (two-sided). The caller may pick per muscle which the engine reproduces better.
  bool one_sided = true;
  /// Calibration configurations where OpenSim's one-sided rule with this gamma
  /// decides as the obstacle set does (wrap or not, and the side), out of
  /// `configurations` (those where the cylinder is on the path's segments).
  int quadrant_agrees = 0;
  int configurations = 0;
};

struct CalibratedMuscle {
  const MusclePath* path = nullptr;
  Eigen::VectorXd p;  ///< optimizer units (mm, rad)
  /// Per cylinder of `path` (writtenCylinders); empty: quadrant "all", gamma 0,
  /// kWrittenCylinderLength.
  std::vector<WrittenCylinder> cylinders;
  /// Smoothing::step_gain of the solve that gave p (SolveResult::step_gain; 0:
  /// the default), for the report's smoothed values.
  double step_gain = 0;
};

/// Least cylinder length written for OpenSim [m].
constexpr double kWrittenCylinderLength = 0.1;

struct MuscleProblem;
/// Side and extent of each cylinder's wraps over prob's configurations at p (the
/// non-smooth method, Chen2025 Fig. 1 middle).
std::vector<WrittenCylinder> writtenCylinders(const MuscleProblem& prob, const Eigen::VectorXd& p);

/// Reads `in_osim`, applies the calibrated paths and writes `out_osim`
/// atomically (temp file + rename). Throws CalibrationError naming the file and
/// element when the layout is not the OpenSim 4 one (BodySet/ForceSet objects).
void writeCalibratedOsim(const std::string& in_osim, const std::vector<CalibratedMuscle>& muscles,
                         const std::vector<std::string>& chain_body_names, const std::string& out_osim);

}  // namespace sinew::calibration
