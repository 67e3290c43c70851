// File helpers every module shares: the one atomic write (temp file + rename),
// whole-file reads, exact double formatting, and reading a motion with the
// degrees rule.
#pragma once

#include <sinew/models/storage.hpp>

#include <cstdio>
#include <functional>
#include <optional>
#include <string>

namespace sinew::models {

/// Writes `path` through `fill` into "<path>.tmp-<pid>" in the same directory,
/// then renames it over `path`. On any failure (fill throws, stream error,
/// rename error) the temporary file is removed and WriteError is thrown, so
/// `path` is either the old file or the complete new one.
void writeFileAtomically(const std::string& path, const std::function<void(std::FILE*)>& fill);

/// writeFileAtomically with `text` as the whole content.
void writeTextFileAtomically(const std::string& path, const std::string& text);

/// Moves a finished file or directory `from` (written beside `to`, on the same
/// file system) onto `to` in one rename. Throws WriteError naming both.
void renameIntoPlace(const std::string& from, const std::string& to);

/// Whole file as a string; throws ParseError "<path>: cannot open ...".
std::string readTextFile(const std::string& path);

/// Shortest text that reads back to exactly `v` (17 significant digits at most).
std::string formatDouble(double v);

/// A motion (.mot / .sto) and the unit of its angles.
struct Motion {
  Storage table;
  bool in_degrees = true;
  /// Set when neither the caller nor the header decided the unit and the file
  /// extension did: "<file> has no inDegrees header; reading angles as ...",
  /// and when the table has notices (Storage::notices, e.g. an OpenSim 4 table
  /// whose nColumns disagrees with its label row): all in one line, "; "-joined,
  /// the table's first.
  std::optional<std::string> notice;
};

/// Reads a motion and decides its angle unit as the `sinew` commands do:
/// `in_degrees_override` (--in-degrees yes|no) if given, else the header's
/// inDegrees flag, else the extension: .sto = radians, anything else (.mot) =
/// degrees. Throws ParseError naming file and line.
Motion readMotion(const std::string& path, std::optional<bool> in_degrees_override = std::nullopt);

/// The same rule for a table already read from `path`.
Motion motionFromStorage(Storage table, const std::string& path, std::optional<bool> in_degrees_override = std::nullopt);

}  // namespace sinew::models
