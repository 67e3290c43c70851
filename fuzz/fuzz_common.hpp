// Shared checks of the libFuzzer harnesses (docs/reliability.md).
//
// A parser may accept an input or reject it with its typed error whose message
// names the source (file name); anything else - another exception type, a
// typed error that does not say which file, a sanitizer report - is a finding
// and aborts so libFuzzer saves the input.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>
#include <typeinfo>
#include <unistd.h>

namespace sinew::fuzz {

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "FUZZ FINDING: %s\n", what.c_str());
  std::abort();
}

inline void require(bool ok, const std::string& what) {
  if (!ok) finding(what);
}

/// Runs `parse`; accepts success or a TypedError naming `source`.
template <class TypedError, class F>
bool expectTypedError(const std::string& source, F&& parse) {
  try {
    parse();
    return true;
  } catch (const TypedError& e) {
    const std::string msg = e.what();
    require(msg.find(source) != std::string::npos, "typed error does not name '" + source + "': " + msg);
  } catch (const std::exception& e) {
    finding(std::string("untyped exception ") + typeid(e).name() + ": " + e.what());
  }
  return false;
}

/// Input bytes -> a private temp file (for the readers that take a path).
inline std::string writeTemp(const uint8_t* data, size_t size, const char* ext) {
  static const std::string path = "/tmp/sinew-fuzz-" + std::to_string(::getpid()) + ext;
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  f.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace sinew::fuzz
