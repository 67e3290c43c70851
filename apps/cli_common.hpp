// Small helpers shared by several `sinew` subcommands.
#pragma once

#include <optional>
#include <string>

namespace sinew::app {

/// --lowpass value: a cutoff [Hz] > 0, or "none"/"off" (nullopt).
/// Throws std::invalid_argument naming --lowpass and the value otherwise.
std::optional<double> parseLowpass(const std::string& s);

}  // namespace sinew::app
