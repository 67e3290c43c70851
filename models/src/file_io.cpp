// File helpers: whole-file read, atomic write (temp file + rename), exact
// double formatting.
#include "file_io.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "sinew/models/errors.hpp"

namespace sinew::models::detail {

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw ParseError(path + ": cannot open file for reading (" + std::strerror(errno) + ")");
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw ParseError(path + ": read error");
  return ss.str();
}

void writeFileAtomically(const std::string& path, const std::function<void(std::FILE*)>& fill) {
  const std::string tmp = path + ".tmp-" + std::to_string(static_cast<long>(::getpid()));
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) {
    throw WriteError(path + ": cannot create temporary file " + tmp + " (" + std::strerror(errno) + ")");
  }
  try {
    fill(f);
  } catch (...) {
    std::fclose(f);
    std::remove(tmp.c_str());
    throw;
  }
  const bool stream_ok = std::ferror(f) == 0;
  const bool close_ok = std::fclose(f) == 0;
  if (!stream_ok || !close_ok) {
    std::remove(tmp.c_str());
    throw WriteError(path + ": error while writing (disk full?)");
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw WriteError(path + ": cannot rename temporary file into place (" + why + ")");
  }
}

std::string formatDouble(double v) {
  // Try 15, 16, then 17 digits; the first that round-trips is the shortest
  // readable form (17 always does for IEEE doubles).
  char buf[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

}  // namespace sinew::models::detail
