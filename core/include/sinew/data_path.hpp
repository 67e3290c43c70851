// Where the bundled data (data/ of the source tree) is, for defaults of the
// command line and the benchmark suites.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

namespace sinew {

/// Bundled data file: $SINEW_DATA_DIR/rel, ./data/rel, or data/rel in a folder
/// above the executable (build tree); falls back to data/rel.
inline std::string dataPath(const std::string& rel) {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("SINEW_DATA_DIR")) return (fs::path(env) / rel).string();
  if (fs::exists(fs::path("data") / rel)) return (fs::path("data") / rel).string();
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (fs::path p = exe.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
      if (fs::exists(p / "data" / rel)) return (p / "data" / rel).string();
  return (fs::path("data") / rel).string();
}

}  // namespace sinew
