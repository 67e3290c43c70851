// .osim <ConstraintSet>: CoordinateCouplerConstraint (q_dependent =
// scale_factor * f(q_independent_1, ..., q_independent_n)), the constraint of the
// gait models' patellofemoral joints; f of one variable (any function type) or,
// with several independent coordinates, a MultivariatePolynomialFunction (as
// OpenSim, whose SimTK::Constraint::CoordinateCoupler needs f's argument count
// to equal the number of independent coordinates). Other constraint types are rejected, naming them.
#include <memory>
#include <sstream>
#include <stdexcept>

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
    if (names.empty()) {
      ctx.fail(el.child("independent_coordinate_names") ? el.child("independent_coordinate_names") : el,
               "expected at least one independent coordinate name");
    }
    c.independent = names[0];
    c.independents = names;
    c.dependent = ctx.childText(el, "dependent_coordinate_name");
    std::vector<std::string> all = names;
    all.push_back(c.dependent);
    for (const std::string& n : all) {
      if (!findCoordinate(model, n)) {
        ctx.fail(el, "unknown coordinate '" + n + "' (model coordinates: " + coordinateList(model) + ")");
      }
    }
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == c.dependent) ctx.fail(el, "a coordinate cannot be coupled to itself ('" + c.dependent + "')");
      for (size_t j = 0; j < i; ++j)
        if (names[j] == names[i]) ctx.fail(el, "independent coordinate '" + names[i] + "' is listed twice");
    }
    for (const CoordinateCoupler& o : model.couplers) {
      if (o.dependent == c.dependent) ctx.fail(el, "coordinate '" + c.dependent + "' is already the dependent coordinate of '" + o.name + "'");
      bool chained = false;
      for (const std::string& n : names) chained |= (n == o.dependent);
      for (const std::string& n : o.independentNames()) chained |= (n == c.dependent);
      if (chained) ctx.fail(el, "chained coordinate couplers ('" + o.name + "' and '" + c.name + "') are unsupported");
    }
    const pugi::xml_node holder = ctx.require(el, "coupled_coordinates_function");
    const pugi::xml_node fn = functionChild(holder);
    if (!fn) ctx.fail(holder, "expected a function element (e.g. <LinearFunction>, <SimmSpline>)");
    const double scale = ctx.childDouble(el, "scale_factor", 1.0);
    if (std::string(fn.name()) == "MultivariatePolynomialFunction") {
      // OpenSim's function of several variables: <coefficients>, <dimension>, <order>.
      const pugi::xml_node dn = ctx.require(fn, "dimension"), on = ctx.require(fn, "order");
      const int dim = ctx.toInt(dn), order = ctx.toInt(on);
      if (dim != static_cast<int>(names.size())) {
        ctx.fail(dn, "dimension " + std::to_string(dim) + " does not match the " + std::to_string(names.size()) +
                         " independent coordinate(s) of '" + c.name + "'");
      }
      std::vector<double> coef;
      std::istringstream cs(ctx.childText(fn, "coefficients"));
      for (std::string w; cs >> w;) {
        try {
          coef.push_back(std::stod(w));
        } catch (const std::exception&) {
          ctx.fail(fn.child("coefficients"), "expected numbers, got '" + w + "'");
        }
      }
      try {
        c.multivariate = std::make_shared<const MultivariatePolynomial>(MultivariatePolynomial(dim, order, coef).scaled(scale));
      } catch (const std::invalid_argument& e) {
        ctx.fail(fn, e.what());
      }
    } else {
      if (names.size() != 1) {
        ctx.fail(fn, "<" + std::string(fn.name()) + "> is a function of one variable, but '" + c.name + "' has " +
                         std::to_string(names.size()) +
                         " independent coordinates (expected a MultivariatePolynomialFunction of that dimension)");
      }
      FunctionPtr f = readFunction(ctx, fn);
      c.function = scale == 1.0 ? f : makeMultiplier(f, scale);
    }
    model.couplers.push_back(std::move(c));
  }
}

}  // namespace sinew::models::detail
