// Errors of the calibration module.
#pragma once

#include <sinew/error.hpp>

namespace sinew::calibration {

/// Bad calibration input or a failed calibration step: unknown structure kind,
/// inconsistent sizes, a target file that does not match the model, an .osim
/// that cannot be edited. The message names the muscle, file or option.
class CalibrationError : public Error {
 public:
  using Error::Error;
};

}  // namespace sinew::calibration
