// Private helpers shared by the readers and writers of sinew_models.
#pragma once

#include <functional>
#include <string>

namespace sinew::models::detail {

// Whole file as a string; throws ParseError "<path>: cannot open ...".
std::string readTextFile(const std::string& path);

// Writes through `fill` into "<path>.tmp-<pid>" in the same directory, then
// renames it over `path`. On any failure (fill throws, stream error, rename
// error) the temporary file is removed and WriteError is thrown, so `path` is
// either the old file or the complete new one.
void writeFileAtomically(const std::string& path, const std::function<void(std::FILE*)>& fill);

// Shortest text that reads back to exactly `v` (17 significant digits at most).
std::string formatDouble(double v);

}  // namespace sinew::models::detail
