// Bounded JSON parsing and value descriptions for messages (json_read.hpp).
#include <sinew/models/json_read.hpp>

#include "sinew/models/errors.hpp"
#include "sinew/models/io.hpp"

namespace sinew::models {

namespace {

// Appends `v` to `out` while `out` is shorter than `limit`; false when it
// stopped early. Descends only while there is room, so never deeper than
// `limit` levels whatever the value's depth.
bool appendPrefix(const nlohmann::json& v, std::string& out, std::size_t limit) {
  if (out.size() >= limit) return false;
  if (!v.is_array() && !v.is_object()) {
    out += v.dump();  // a scalar: only a string can be long, cut by the caller
    return out.size() <= limit;
  }
  out += v.is_array() ? '[' : '{';
  bool first = true;
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (!first) out += ',';
    first = false;
    if (v.is_object()) out += nlohmann::json(it.key()).dump() + ':';
    if (!appendPrefix(*it, out, limit)) return false;
  }
  out += v.is_array() ? ']' : '}';
  return out.size() <= limit;
}

}  // namespace

nlohmann::json parseJsonText(const std::string& text, const std::string& source) {
  bool too_deep = false;
  // The callback sees the depth of every value as it is read; stopping at the
  // first one below the limit means no deeper value is ever built.
  const nlohmann::json::parser_callback_t limit = [&too_deep](int depth, nlohmann::json::parse_event_t event,
                                                              nlohmann::json&) {
    if ((event == nlohmann::json::parse_event_t::object_start ||
         event == nlohmann::json::parse_event_t::array_start) &&
        depth >= kMaxJsonDepth) {
      too_deep = true;
      throw ParseError("too deep");  // caught below; parse() has no other way to stop early
    }
    return true;
  };
  try {
    return nlohmann::json::parse(text, limit);
  } catch (const ParseError&) {
    if (!too_deep) throw;
  } catch (const nlohmann::json::exception& e) {  // parse_error, or out_of_range for 1e99999
    throw ParseError(source + ": invalid JSON: " + e.what());
  }
  throw ParseError(source + ": invalid JSON: nesting deeper than " + std::to_string(kMaxJsonDepth) +
                   " levels of arrays/objects");
}

nlohmann::json readJsonFile(const std::string& path) { return parseJsonText(readTextFile(path), path); }

std::string describeJson(const nlohmann::json& v, std::size_t max_chars) {
  std::string prefix;
  if (!appendPrefix(v, prefix, max_chars)) {
    if (prefix.size() > max_chars) prefix.resize(max_chars);
    prefix += "...";
  }
  return std::string(v.type_name()) + " " + prefix;
}

}  // namespace sinew::models
