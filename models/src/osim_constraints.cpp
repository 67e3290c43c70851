// .osim <ConstraintSet>: CoordinateCouplerConstraint (q_dependent =
// scale_factor * f(q_independent)), the constraint of the gait models'
// patellofemoral joints. Other constraint types are rejected, naming them.
#include <sstream>

#include "osim_function.hpp"
#include "osim_reader.hpp"

namespace sinew::models::detail {

namespace {

const Coordinate* findCoordinate(const Model& model, const std::string& name) {
  for (const Coordinate* c : model.coordinates())
    if (c->name == name) return c;
  return nullptr;
}

std::string coordinateList(const Model& model) {
  std::string out;
  for (const Coordinate* c : model.coordinates()) out += (out.empty() ? "" : ", ") + c->name;
  return out.empty() ? "(none)" : out;
}

}  // namespace

void readConstraintSet(XmlContext& ctx, const pugi::xml_node& set, Model& model) {
  for (const pugi::xml_node& el : setObjects(set)) {
    const std::string type = el.name();
    if (type != "CoordinateCouplerConstraint") {
      ctx.fail(el, "unsupported constraint type <" + type + "> (supported: CoordinateCouplerConstraint)");
    }
    CoordinateCoupler c;
    c.name = el.attribute("name").value();
    // OpenSim 4 <isEnforced>; before 4.0 <isDisabled> meant the opposite.
    const bool enforced = el.child("isEnforced") ? ctx.childBool(el, "isEnforced", true)
                                                 : !ctx.childBool(el, "isDisabled", false);
    if (!enforced) {
      ctx.warn("CoordinateCouplerConstraint '" + c.name + "' is not enforced: ignored");
      continue;
    }
    std::istringstream ind(ctx.childText(el, "independent_coordinate_names"));
    std::vector<std::string> names;
    for (std::string w; ind >> w;) names.push_back(w);
    if (names.size() != 1) {
      ctx.fail(el.child("independent_coordinate_names"),
               "expected exactly one independent coordinate (OpenSim's function types are of one variable), got " +
                   std::to_string(names.size()));
    }
    c.independent = names[0];
    c.dependent = ctx.childText(el, "dependent_coordinate_name");
    for (const std::string& n : {c.independent, c.dependent}) {
      if (!findCoordinate(model, n)) {
        ctx.fail(el, "unknown coordinate '" + n + "' (model coordinates: " + coordinateList(model) + ")");
      }
    }
    if (c.independent == c.dependent) ctx.fail(el, "a coordinate cannot be coupled to itself ('" + c.dependent + "')");
    for (const CoordinateCoupler& o : model.couplers) {
      if (o.dependent == c.dependent) ctx.fail(el, "coordinate '" + c.dependent + "' is already the dependent coordinate of '" + o.name + "'");
      if (o.dependent == c.independent || o.independent == c.dependent) {
        ctx.fail(el, "chained coordinate couplers ('" + o.name + "' and '" + c.name + "') are unsupported");
      }
    }
    const pugi::xml_node holder = ctx.require(el, "coupled_coordinates_function");
    const pugi::xml_node fn = functionChild(holder);
    if (!fn) ctx.fail(holder, "expected a function element (e.g. <LinearFunction>, <SimmSpline>)");
    FunctionPtr f = readFunction(ctx, fn);
    const double scale = ctx.childDouble(el, "scale_factor", 1.0);
    c.function = scale == 1.0 ? f : makeMultiplier(f, scale);
    model.couplers.push_back(std::move(c));
  }
}

}  // namespace sinew::models::detail
