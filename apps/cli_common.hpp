// Small helpers shared by several `sinew` subcommands.
#pragma once

#include <sinew/error.hpp>

#include <optional>
#include <string>

namespace sinew::app {

/// A bad or missing command-line option; the message names the option.
class UsageError : public Error {
 public:
  using Error::Error;
};

/// --lowpass value: a cutoff [Hz] > 0, or "none"/"off" (nullopt).
/// Throws UsageError naming --lowpass and the value otherwise.
std::optional<double> parseLowpass(const std::string& s);

/// CLI11 check of an output path option (--out of every command): "" when
/// `path` is usable, else why not. An empty path would write into the current
/// directory (issue 24), so it is rejected.
std::string checkOutputPath(const std::string& path);

}  // namespace sinew::app
