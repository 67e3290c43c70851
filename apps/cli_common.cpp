// Small helpers shared by several `sinew` subcommands (see cli_common.hpp).
#include "cli_common.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace sinew::app {

namespace fs = std::filesystem;

std::string dataPath(const std::string& rel) {
  if (const char* env = std::getenv("SINEW_DATA_DIR")) return (fs::path(env) / rel).string();
  if (fs::exists(fs::path("data") / rel)) return (fs::path("data") / rel).string();
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (fs::path p = exe.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
      if (fs::exists(p / "data" / rel)) return (p / "data" / rel).string();
  return (fs::path("data") / rel).string();
}

std::optional<double> parseLowpass(const std::string& s) {
  if (s == "none" || s == "off") return std::nullopt;
  try {
    size_t pos = 0;
    const double v = std::stod(s, &pos);
    if (pos == s.size() && v > 0 && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw std::invalid_argument("--lowpass: expected a cutoff in Hz (> 0) or 'none', got '" + s + "'");
}

}  // namespace sinew::app
