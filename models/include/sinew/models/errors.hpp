#pragma once
#include <stdexcept>
#include <string>

namespace sinew::models {

// Bad user input in a file: the message names the file and line or XML
// element path, and what was expected.
class ParseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sinew::models
