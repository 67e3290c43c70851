// Small helpers shared by several `sinew` subcommands.
#pragma once

#include <optional>
#include <string>

namespace sinew::app {

/// Bundled data file: $SINEW_DATA_DIR/rel, ./data/rel, or data/rel in a folder
/// above the executable (build tree); falls back to data/rel.
std::string dataPath(const std::string& rel);

/// --lowpass value: a cutoff [Hz] > 0, or "none"/"off" (nullopt).
/// Throws std::invalid_argument naming --lowpass and the value otherwise.
std::optional<double> parseLowpass(const std::string& s);

}  // namespace sinew::app
