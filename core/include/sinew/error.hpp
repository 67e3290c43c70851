// The one base class of every error Sinew throws for bad input or a failed
// operation. Each module derives its own types from it (wrapping::WrappingError,
// models::ParseError, engine::ModelError, ...); the `sinew` command line
// catches sinew::Error and prints `sinew <command>: error: <what()>`.
//
// what() names where the problem is — file and line, XML element, muscle, body
// or surface — and what was expected, e.g.
//   "arm26.osim: <CustomJoint name='r_elbow'>: unknown coordinate 'r_elbow_flx'".
#pragma once

#include <stdexcept>
#include <string>

namespace sinew {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sinew
