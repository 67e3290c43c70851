// Small helpers shared by several `sinew` subcommands (see cli_common.hpp).
#include "cli_common.hpp"

#include <cmath>
#include <stdexcept>

namespace sinew::app {

std::optional<double> parseLowpass(const std::string& s) {
  if (s == "none" || s == "off") return std::nullopt;
  try {
    size_t pos = 0;
    const double v = std::stod(s, &pos);
    if (pos == s.size() && v > 0 && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  throw UsageError("--lowpass: expected a cutoff in Hz (> 0) or 'none', got '" + s + "'");
}

std::string checkOutputPath(const std::string& path) {
  if (path.find_first_not_of(" \t") == std::string::npos)
    return "expected a non-empty output path (an empty one would write into the current directory)";
  return "";
}

}  // namespace sinew::app
