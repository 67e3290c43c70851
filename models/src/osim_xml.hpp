// Private helpers for the .osim readers: typed access to pugixml elements with
// errors that name the file, line and XML element path, and a warning sink.
#pragma once

#include <pugixml.hpp>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "sinew/models/model.hpp"

namespace sinew::models::detail {

// Parsing context of one XML document: where errors point to, and the
// warnings collected while reading (deduplicated, in first-seen order).
class XmlContext {
 public:
  XmlContext(std::string source, const std::string& text);

  const std::string& source() const { return source_; }

  // "/OpenSimDocument/Model/ForceSet/objects/Thelen2003Muscle[@name='TRIlong']".
  static std::string elementPath(const pugi::xml_node& node);
  // "<source>:<line>: <element path>: <what>".
  std::string where(const pugi::xml_node& node) const;
  [[noreturn]] void fail(const pugi::xml_node& node, const std::string& what) const;

  // Identical messages are merged and reported once with a count ("... (x6)").
  void warn(const std::string& message);
  std::vector<std::string> takeWarnings();

  // Typed reads of an element's text. `fail` on malformed text.
  double toDouble(const pugi::xml_node& el, bool allow_infinite = false) const;
  std::vector<double> toDoubles(const pugi::xml_node& el, size_t count, bool allow_infinite = false) const;
  Vec3 toVec3(const pugi::xml_node& el) const;
  bool toBool(const pugi::xml_node& el) const;
  int toInt(const pugi::xml_node& el) const;
  std::string toText(const pugi::xml_node& el) const;  // trimmed

  // Child-element reads with a default when the child is absent.
  double childDouble(const pugi::xml_node& parent, const char* name, double fallback, bool allow_infinite = false) const;
  Vec3 childVec3(const pugi::xml_node& parent, const char* name, const Vec3& fallback) const;
  bool childBool(const pugi::xml_node& parent, const char* name, bool fallback) const;
  std::string childText(const pugi::xml_node& parent, const char* name, const std::string& fallback = "") const;
  // Required child element; `fail` naming the parent if absent.
  pugi::xml_node require(const pugi::xml_node& parent, const char* name) const;

 private:
  int lineOf(const pugi::xml_node& node) const;

  std::string source_;
  std::vector<size_t> line_starts_;  // character offset of each line start
  std::vector<std::string> warnings_;  // first-seen order
  std::map<std::string, int> warning_counts_;
};

// The <objects> children of a Set element (e.g. <BodySet><objects>...), or the
// set's own element children for sets written without <objects>.
std::vector<pugi::xml_node> setObjects(const pugi::xml_node& set);

// The first element child with one of `names`, or a null node.
pugi::xml_node firstChildOf(const pugi::xml_node& parent, std::initializer_list<const char*> names);

std::string trimCopy(const std::string& s);
std::string lowerCopy(std::string s);

// Element names that never carry physics (visualisation, bookkeeping).
bool isCosmeticElement(const std::string& name);

// Warns about element children of `el` that are neither in `handled` nor
// cosmetic: "<where>: ignored <tag> (unsupported)".
void warnUnhandledChildren(XmlContext& ctx, const pugi::xml_node& el, const std::set<std::string>& handled,
                           const std::string& owner_description);

}  // namespace sinew::models::detail
