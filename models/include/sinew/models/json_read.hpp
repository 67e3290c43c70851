// JSON input every reader shares (scenes, batch manifests' summaries, reports):
// a parse with bounded nesting depth, and a short description of a value for
// error messages (its type and a bounded prefix, never the whole value).
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace sinew::models {

/// Deepest nesting of arrays/objects a Sinew JSON input may have. Scenes,
/// summaries and reports need fewer than 10 levels; the bound keeps every later
/// recursive walk (dump, copy, compare) far from the stack limit (issue 24).
constexpr int kMaxJsonDepth = 64;

/// Parses `text` read from `source`. Throws ParseError
/// "<source>: invalid JSON: ..." on a syntax error or an out-of-range number,
/// and "<source>: invalid JSON: nesting deeper than 64 levels" (checked while
/// parsing, before any deep value exists).
nlohmann::json parseJsonText(const std::string& text, const std::string& source);

/// readTextFile(path) (regular files only) parsed with parseJsonText.
nlohmann::json readJsonFile(const std::string& path);

/// "<type> <prefix>" for messages: e.g. `array [[[[[[[[…` or `string "abc"`;
/// at most `max_chars` characters of the value, whatever its size or depth.
std::string describeJson(const nlohmann::json& v, std::size_t max_chars = 40);

}  // namespace sinew::models
