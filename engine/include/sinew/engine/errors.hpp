// Typed errors of the engine module.
#pragma once
#include <stdexcept>
#include <string>

namespace sinew::engine {

/// The model cannot be assembled as described: unknown body or wrap object,
/// unsupported joint or wrap shape, malformed path. The message names the
/// model file and the offending joint / body / muscle / wrap object.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Bad analysis input: motion columns that do not match the model, a time
/// range outside the motion, a reserve naming an unknown coordinate, wrong
/// vector sizes. The message names the file or item and what was expected.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sinew::engine
