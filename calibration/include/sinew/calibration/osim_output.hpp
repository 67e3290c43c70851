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

struct CalibratedMuscle {
  const MusclePath* path = nullptr;
  Eigen::VectorXd p;  ///< optimizer units (mm, rad)
};

/// Cylinder length written for OpenSim (the engine's NGV cylinders are infinite) [m].
constexpr double kWrittenCylinderLength = 0.1;

/// Reads `in_osim`, applies the calibrated paths and writes `out_osim`
/// atomically (temp file + rename). Throws std::runtime_error naming the file and
/// element when the layout is not the OpenSim 4 one (BodySet/ForceSet objects).
void writeCalibratedOsim(const std::string& in_osim, const std::vector<CalibratedMuscle>& muscles,
                         const std::vector<std::string>& chain_body_names, const std::string& out_osim);

}  // namespace sinew::calibration
