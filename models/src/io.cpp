// File helpers: whole-file read, atomic write (temp file + rename), exact
// double formatting, the degrees rule of motions.
#include <sinew/models/io.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sinew/models/errors.hpp"

namespace sinew::models {

namespace {

// The one rename of the project: 0 on success, else errno.
int tryRename(const std::string& from, const std::string& to) {
  return std::rename(from.c_str(), to.c_str()) == 0 ? 0 : errno;
}

}  // namespace

std::string readTextFile(const std::string& path) {
  // Checked before opening: opening a FIFO would block until a writer appears.
  struct ::stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    const char* kind = S_ISDIR(st.st_mode) ? "a directory" : S_ISFIFO(st.st_mode) ? "a FIFO" : "a device or socket";
    throw ParseError(path + ": is " + std::string(kind) + ", expected a regular file");
  }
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
  if (const int e = tryRename(tmp, path)) {
    std::remove(tmp.c_str());
    throw WriteError(path + ": cannot rename temporary file into place (" + std::strerror(e) + ")");
  }
}

void writeTextFileAtomically(const std::string& path, const std::string& text) {
  writeFileAtomically(path, [&](std::FILE* f) { std::fwrite(text.data(), 1, text.size(), f); });
}

void renameIntoPlace(const std::string& from, const std::string& to) {
  if (const int e = tryRename(from, to)) {
    throw WriteError(to + ": cannot rename " + from + " into place (" + std::strerror(e) + ")");
  }
}

Motion motionFromStorage(Storage table, const std::string& path, std::optional<bool> in_degrees_override) {
  Motion m;
  if (in_degrees_override) {
    m.in_degrees = *in_degrees_override;
  } else if (table.in_degrees) {
    m.in_degrees = *table.in_degrees;
  } else {
    m.in_degrees = std::filesystem::path(path).extension() != ".sto";
    m.notice = path + " has no inDegrees header; reading angles as " +
               (m.in_degrees ? "degrees (.mot)" : "radians (.sto)") + " (override with --in-degrees yes|no)";
  }
  // The reader's notices (e.g. an OpenSim 4 table whose nColumns disagrees
  // with its label row) come first, then the degrees one; one line for all.
  if (!table.notices.empty()) {
    std::string all;
    for (const auto& n : table.notices) all += (all.empty() ? "" : "; ") + n;
    m.notice = m.notice ? all + "; " + *m.notice : all;
  }
  m.table = std::move(table);
  return m;
}

Motion readMotion(const std::string& path, std::optional<bool> in_degrees_override) {
  return motionFromStorage(readStorage(path), path, in_degrees_override);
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

}  // namespace sinew::models
