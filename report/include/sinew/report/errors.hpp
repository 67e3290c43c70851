// Errors of the report module.
#pragma once

#include <sinew/error.hpp>

namespace sinew::report {

/// A result folder the report cannot be drawn from: summary.json or
/// calibration.json missing or malformed, a malformed CSV row (file:line).
class ReportError : public Error {
 public:
  using Error::Error;
};

}  // namespace sinew::report
