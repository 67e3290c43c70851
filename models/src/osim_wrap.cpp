// .osim wrap objects: WrapCylinder, WrapSphere, WrapEllipsoid, WrapTorus under
// a body's <WrapObjectSet> (same layout in every format version).
#include <cmath>
#include <set>

#include "osim_reader.hpp"

namespace sinew::models::detail {
namespace {

// OpenSim quadrant names; "+x" is written as "x".
std::string readQuadrant(const XmlContext& ctx, const pugi::xml_node& wrap_el) {
  const pugi::xml_node el = wrap_el.child("quadrant");
  if (!el) return "all";
  std::string q = lowerCopy(ctx.toText(el));
  if (q.size() == 2 && q[0] == '+') q = q.substr(1);
  static const std::set<std::string> kValid = {"all", "x", "-x", "y", "-y", "z", "-z"};
  if (!kValid.count(q)) {
    ctx.fail(el, "expected a quadrant (all, x, +x, -x, y, +y, -y, z, +z, -z), got '" + ctx.toText(el) + "'");
  }
  return q;
}

double requiredSize(const XmlContext& ctx, const pugi::xml_node& wrap_el, const char* name, bool strictly_positive) {
  const pugi::xml_node el = ctx.require(wrap_el, name);
  const double v = ctx.toDouble(el);
  requireNonNegative(ctx, el, v, strictly_positive, name);
  return v;
}

}  // namespace

void readWrapObjectSet(XmlContext& ctx, const pugi::xml_node& set, const std::string& body, Model& model) {
  for (const pugi::xml_node& el : setObjects(set)) {
    WrapObject w;
    w.name = el.attribute("name").value();
    w.body = body;
    const std::string type = el.name();
    if (w.name.empty()) ctx.fail(el, "expected a name attribute on the wrap object");
    if (model.findWrapObject(w.name)) ctx.fail(el, "duplicate wrap object name '" + w.name + "'");
    w.translation = ctx.childVec3(el, "translation", {0, 0, 0});
    w.xyz_body_rotation = ctx.childVec3(el, "xyz_body_rotation", {0, 0, 0});
    w.active = ctx.childBool(el, "active", true);
    w.quadrant = readQuadrant(ctx, el);
    std::set<std::string> handled = {"translation", "xyz_body_rotation", "active", "quadrant"};
    if (type == "WrapCylinder") {
      w.shape = WrapShape::Cylinder;
      w.radius = requiredSize(ctx, el, "radius", true);
      w.length = requiredSize(ctx, el, "length", false);
      handled.insert({"radius", "length"});
    } else if (type == "WrapSphere") {
      w.shape = WrapShape::Sphere;
      w.radius = requiredSize(ctx, el, "radius", true);
      handled.insert("radius");
    } else if (type == "WrapEllipsoid") {
      w.shape = WrapShape::Ellipsoid;
      const pugi::xml_node dim = ctx.require(el, "dimensions");
      w.dimensions = ctx.toVec3(dim);
      for (double d : w.dimensions) requireNonNegative(ctx, dim, d, true, "ellipsoid radius");
      handled.insert("dimensions");
    } else if (type == "WrapTorus") {
      w.shape = WrapShape::Torus;
      w.inner_radius = requiredSize(ctx, el, "inner_radius", true);
      w.outer_radius = requiredSize(ctx, el, "outer_radius", true);
      handled.insert({"inner_radius", "outer_radius"});
    } else {
      ctx.fail(el, "unsupported wrap object type <" + type +
                       "> (supported: WrapCylinder, WrapSphere, WrapEllipsoid, WrapTorus)");
    }
    // Old files nest an empty <objects/> display list in wrap objects.
    handled.insert("objects");
    warnUnhandledChildren(ctx, el, handled, type);
    model.wrap_objects.push_back(std::move(w));
  }
}

}  // namespace sinew::models::detail
