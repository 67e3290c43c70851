// Typed errors of the engine module.
#pragma once
#include <sinew/error.hpp>

namespace sinew::engine {

/// The model cannot be assembled as described: unknown body or wrap object,
/// unsupported joint or wrap shape, malformed path. The message names the
/// model file and the offending joint / body / muscle / wrap object.
class ModelError : public Error {
 public:
  using Error::Error;
};

/// Bad analysis input: motion columns that do not match the model, a time
/// range outside the motion, a reserve naming an unknown coordinate, wrong
/// vector sizes. The message names the file or item and what was expected.
class InputError : public Error {
 public:
  using Error::Error;
};

}  // namespace sinew::engine
