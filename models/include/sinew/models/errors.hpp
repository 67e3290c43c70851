#pragma once
#include <sinew/error.hpp>

namespace sinew::models {

// Bad user input in a file: the message names the file and line or XML
// element path, and what was expected.
class ParseError : public Error {
 public:
  using Error::Error;
};

// A file could not be written (cannot create, disk full, rename failed) or the
// data to write is invalid (non-finite value, ragged rows). No partial file is
// left behind.
class WriteError : public Error {
 public:
  using Error::Error;
};

}  // namespace sinew::models
