// Errors of the wrapping module.
#pragma once

#include <sinew/error.hpp>

namespace sinew::wrapping {

/// An invalid wrapping problem or argument: a surface size out of range, an end
/// point inside an obstacle, a missing surface, inconsistent sizes. The message
/// names the function or surface and what was expected.
class WrappingError : public Error {
 public:
  using Error::Error;
};

/// Thrown by numeric geodesic shooting when the integrator cannot be set up or
/// fails, or the input is degenerate; the message names the surface type and
/// the reason.
class GeodesicShootingError : public Error {
 public:
  using Error::Error;
};

}  // namespace sinew::wrapping
