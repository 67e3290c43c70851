// XML access helpers for the .osim readers (see osim_xml.hpp).
#include "osim_xml.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "sinew/models/errors.hpp"

namespace sinew::models::detail {

std::string trimCopy(const std::string& s) {
  const char* ws = " \t\r\n\f\v";
  const size_t b = s.find_first_not_of(ws);
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(ws) - b + 1);
}

std::string lowerCopy(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

XmlContext::XmlContext(std::string source, const std::string& text) : source_(std::move(source)) {
  line_starts_.push_back(0);
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') line_starts_.push_back(i + 1);
  }
}

int XmlContext::lineOf(const pugi::xml_node& node) const {
  const ptrdiff_t off = node.offset_debug();
  if (off < 0) return 0;
  const auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), static_cast<size_t>(off));
  return static_cast<int>(it - line_starts_.begin());
}

std::string XmlContext::elementPath(const pugi::xml_node& node) {
  std::vector<std::string> parts;
  for (pugi::xml_node n = node; n && n.type() == pugi::node_element; n = n.parent()) {
    std::string part = n.name();
    const char* name = n.attribute("name").value();
    if (name && *name) part += std::string("[@name='") + name + "']";
    parts.push_back(part);
  }
  std::string out;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) out += "/" + *it;
  return out.empty() ? "/" : out;
}

std::string XmlContext::where(const pugi::xml_node& node) const {
  const int line = lineOf(node);
  return source_ + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + elementPath(node);
}

void XmlContext::fail(const pugi::xml_node& node, const std::string& what) const {
  throw ParseError(where(node) + ": " + what);
}

void XmlContext::warn(const std::string& message) {
  if (warning_counts_[message]++ == 0) warnings_.push_back(message);
}

std::vector<std::string> XmlContext::takeWarnings() {
  std::vector<std::string> out;
  for (const auto& w : warnings_) {
    const int n = warning_counts_[w];
    out.push_back(n > 1 ? w + " (x" + std::to_string(n) + ")" : w);
  }
  warnings_.clear();
  warning_counts_.clear();
  return out;
}

std::string XmlContext::toText(const pugi::xml_node& el) const { return trimCopy(el.text().get()); }

namespace {
// Parses one number token; OpenSim writes unbounded limits as "infinity".
bool parseNumber(const std::string& tok, bool allow_infinite, double* out) {
  const std::string t = lowerCopy(tok);
  if (allow_infinite) {
    if (t == "inf" || t == "infinity" || t == "+inf" || t == "+infinity") {
      *out = std::numeric_limits<double>::infinity();
      return true;
    }
    if (t == "-inf" || t == "-infinity") {
      *out = -std::numeric_limits<double>::infinity();
      return true;
    }
  }
  char* end = nullptr;
  const double v = std::strtod(tok.c_str(), &end);
  if (end == tok.c_str() || *end != '\0' || !std::isfinite(v)) return false;
  *out = v;
  return true;
}
}  // namespace

std::vector<double> XmlContext::toDoubles(const pugi::xml_node& el, size_t count, bool allow_infinite) const {
  std::istringstream ss(el.text().get());
  std::vector<double> out;
  std::string tok;
  while (ss >> tok) {
    double v = 0;
    if (!parseNumber(tok, allow_infinite, &v)) {
      fail(el, std::string("expected ") + (allow_infinite ? "a number or infinity" : "a finite number") + ", got '" +
                   tok + "'");
    }
    out.push_back(v);
  }
  if (out.size() != count) {
    fail(el, "expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") + ", got " +
                 std::to_string(out.size()) + " ('" + toText(el) + "')");
  }
  return out;
}

double XmlContext::toDouble(const pugi::xml_node& el, bool allow_infinite) const {
  return toDoubles(el, 1, allow_infinite)[0];
}

Vec3 XmlContext::toVec3(const pugi::xml_node& el) const {
  const std::vector<double> v = toDoubles(el, 3);
  return {v[0], v[1], v[2]};
}

bool XmlContext::toBool(const pugi::xml_node& el) const {
  const std::string t = lowerCopy(toText(el));
  if (t == "true" || t == "1") return true;
  if (t == "false" || t == "0") return false;
  fail(el, "expected true or false, got '" + toText(el) + "'");
}

int XmlContext::toInt(const pugi::xml_node& el) const {
  const std::string t = toText(el);
  char* end = nullptr;
  errno = 0;
  const long v = std::strtol(t.c_str(), &end, 10);
  if (t.empty() || *end != '\0' || errno != 0 || v < std::numeric_limits<int>::min() ||
      v > std::numeric_limits<int>::max()) {
    fail(el, "expected an integer, got '" + t + "'");
  }
  return static_cast<int>(v);
}

double XmlContext::childDouble(const pugi::xml_node& parent, const char* name, double fallback,
                               bool allow_infinite) const {
  const pugi::xml_node el = parent.child(name);
  return el ? toDouble(el, allow_infinite) : fallback;
}

Vec3 XmlContext::childVec3(const pugi::xml_node& parent, const char* name, const Vec3& fallback) const {
  const pugi::xml_node el = parent.child(name);
  return el ? toVec3(el) : fallback;
}

bool XmlContext::childBool(const pugi::xml_node& parent, const char* name, bool fallback) const {
  const pugi::xml_node el = parent.child(name);
  return el ? toBool(el) : fallback;
}

std::string XmlContext::childText(const pugi::xml_node& parent, const char* name, const std::string& fallback) const {
  const pugi::xml_node el = parent.child(name);
  return el ? toText(el) : fallback;
}

pugi::xml_node XmlContext::require(const pugi::xml_node& parent, const char* name) const {
  const pugi::xml_node el = parent.child(name);
  if (!el) fail(parent, std::string("expected a <") + name + "> element, found none");
  return el;
}

std::vector<pugi::xml_node> setObjects(const pugi::xml_node& set) {
  std::vector<pugi::xml_node> out;
  if (!set) return out;
  const pugi::xml_node objects = set.child("objects");
  const pugi::xml_node holder = objects ? objects : set;
  for (pugi::xml_node c = holder.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    const std::string n = c.name();
    if (!objects && (n == "groups" || n == "defaults")) continue;
    out.push_back(c);
  }
  return out;
}

pugi::xml_node firstChildOf(const pugi::xml_node& parent, std::initializer_list<const char*> names) {
  for (const char* n : names) {
    if (pugi::xml_node c = parent.child(n)) return c;
  }
  return pugi::xml_node();
}

bool isCosmeticElement(const std::string& name) {
  static const std::set<std::string> kCosmetic = {
      "VisibleObject", "VisibleProperties", "Appearance", "FrameGeometry", "attached_geometry", "display_preference",
      "geometry_file", "geometry_files", "GeometrySet", "DisplayGeometry", "color", "opacity", "scale_factors",
      "texture_file", "show_axes", "show_normals", "material_name", "transform", "groups", "ObjectGroup", "credits",
      "publications", "output_paths", "socket_frame", "representation"};
  return kCosmetic.count(name) > 0;
}

void warnUnhandledChildren(XmlContext& ctx, const pugi::xml_node& el, const std::set<std::string>& handled,
                           const std::string& owner_description) {
  for (pugi::xml_node c = el.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    const std::string n = c.name();
    if (handled.count(n) || isCosmeticElement(n)) continue;
    ctx.warn(owner_description + ": ignored <" + n + "> (not supported by sinew)");
  }
}

}  // namespace sinew::models::detail
