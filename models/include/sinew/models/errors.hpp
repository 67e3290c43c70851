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

// A file could not be written (cannot create, disk full, rename failed) or the
// data to write is invalid (non-finite value, ragged rows). No partial file is
// left behind.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace sinew::models
