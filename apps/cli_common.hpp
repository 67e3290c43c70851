// Small helpers shared by several `sinew` subcommands.
#pragma once

#include <sinew/error.hpp>

#include <CLI/CLI.hpp>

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

/// Exit statuses of every command (docs/commands.md).
enum ExitStatus : int { kExitOk = 0, kExitInputError = 1, kExitUsage = 2, kExitSolverFailure = 3 };

/// A CLI11 parse failure in the project's error format: --help / --version as
/// CLI11 prints them (status 0); anything else "<sinew cmd>: error: <what>" on
/// stderr, a "did you mean `--motion`?" for a mistyped option, status 2.
int parseFailure(const CLI::App& app, const CLI::ParseError& e);

/// The closest long option name of `app` to `word` ("--moton" -> "--motion"),
/// or "" when none is within edit distance 2 (1 for names of up to 4 letters).
std::string suggestOption(const CLI::App& app, const std::string& word);

}  // namespace sinew::app
