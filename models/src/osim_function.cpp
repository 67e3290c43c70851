// Reading OpenSim <Function> elements (see osim_function.hpp). Property names
// and defaults are OpenSim 4's (OpenSim/Common: Constant, LinearFunction,
// PolynomialFunction, PiecewiseLinearFunction, SimmSpline, GCVSpline,
// MultiplierFunction; RegisterTypes_osimCommon.cpp renames NaturalCubicSpline
// and natCubicSpline to SimmSpline).
#include "osim_function.hpp"

#include <cctype>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sinew::models::detail {
namespace {

constexpr const char* kSupported =
    "Constant, LinearFunction, PolynomialFunction, PiecewiseLinearFunction, SimmSpline, NaturalCubicSpline, "
    "GCVSpline, MultiplierFunction";

// All numbers of a list property (<x> 0 0.5 1</x>), any count.
std::vector<double> numberList(const XmlContext& ctx, const pugi::xml_node& el) {
  std::istringstream ss(el.text().get());
  size_t count = 0;
  for (std::string tok; ss >> tok;) ++count;
  if (count == 0) return {};
  return ctx.toDoubles(el, count);
}

std::vector<double> requiredList(const XmlContext& ctx, const pugi::xml_node& el, const char* name) {
  const pugi::xml_node child = el.child(name);
  if (!child) ctx.fail(el, std::string("expected a <") + name + "> list of numbers");
  return numberList(ctx, child);
}

// Builds the function, turning the factories' std::invalid_argument into a
// ParseError at `el`.
template <class Make>
FunctionPtr build(const XmlContext& ctx, const pugi::xml_node& el, Make&& make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    ctx.fail(el, e.what());
  }
}

// x/y functions: SimmSpline, NaturalCubicSpline, PiecewiseLinearFunction.
template <class Factory>
FunctionPtr readXY(const XmlContext& ctx, const pugi::xml_node& el, Factory factory) {
  std::vector<double> x = requiredList(ctx, el, "x");
  std::vector<double> y = requiredList(ctx, el, "y");
  if (x.size() != y.size()) {
    ctx.fail(el, "x and y have " + std::to_string(x.size()) + " and " + std::to_string(y.size()) +
                     " values (expected the same number)");
  }
  return build(ctx, el, [&] { return factory(std::move(x), std::move(y)); });
}

bool isWrapper(const pugi::xml_node& n) { return std::strcmp(n.name(), "function") == 0; }

}  // namespace

pugi::xml_node functionChild(const pugi::xml_node& holder) {
  for (pugi::xml_node c = holder.first_child(); c; c = c.next_sibling()) {
    if (c.type() != pugi::node_element) continue;
    if (isWrapper(c)) {
      // Pre-4.0 layout <function><SimmSpline>…</SimmSpline></function>.
      for (pugi::xml_node f = c.first_child(); f; f = f.next_sibling()) {
        if (f.type() == pugi::node_element) return f;
      }
      continue;  // an empty <function/>
    }
    // OpenSim properties (coordinates, axis, scale, motion_type, ...) are
    // lower-case; objects, and so function elements, are named by their
    // class (SimmSpline, LinearFunction, StepFunction, ...).
    if (std::isupper(static_cast<unsigned char>(c.name()[0]))) return c;
  }
  return {};
}

namespace {
// MultiplierFunctions nest; deeper than this is no model (and would recurse
// off the stack when read and evaluated).
constexpr int kMaxFunctionDepth = 16;
FunctionPtr readFunctionAt(const XmlContext& ctx, const pugi::xml_node& el, int depth);
}  // namespace

FunctionPtr readFunction(const XmlContext& ctx, const pugi::xml_node& el) { return readFunctionAt(ctx, el, 0); }

namespace {
FunctionPtr readFunctionAt(const XmlContext& ctx, const pugi::xml_node& el, int depth) {
  if (depth > kMaxFunctionDepth) {
    ctx.fail(el, "functions nested more than " + std::to_string(kMaxFunctionDepth) + " deep (expected a few MultiplierFunctions at most)");
  }
  const std::string type = el.name();
  if (type == "Constant") {
    // Constant: <value>, default 0.
    const double v = ctx.childDouble(el, "value", 0.0);
    return makeConstant(v);
  }
  if (type == "LinearFunction") {
    // LinearFunction: <coefficients>slope intercept</coefficients>, default 1 0.
    const pugi::xml_node c = el.child("coefficients");
    if (!c) return makeLinear(1.0, 0.0);
    const std::vector<double> v = numberList(ctx, c);
    if (v.size() != 2) {
      ctx.fail(c, "expected 2 coefficients (slope intercept), got " + std::to_string(v.size()));
    }
    return makeLinear(v[0], v[1]);
  }
  if (type == "PolynomialFunction") {
    // PolynomialFunction: <coefficients> highest power first, default {1}.
    const pugi::xml_node c = el.child("coefficients");
    if (!c) return makePolynomial({1.0});
    std::vector<double> v = numberList(ctx, c);
    if (v.empty()) ctx.fail(c, "expected at least 1 coefficient (highest power first)");
    return build(ctx, el, [&] { return makePolynomial(std::move(v)); });
  }
  if (type == "SimmSpline" || type == "natCubicSpline") {
    return readXY(ctx, el, [](std::vector<double> x, std::vector<double> y) {
      return makeSimmSpline(std::move(x), std::move(y));
    });
  }
  if (type == "NaturalCubicSpline") {
    return readXY(ctx, el, [](std::vector<double> x, std::vector<double> y) {
      return makeNaturalCubicSpline(std::move(x), std::move(y));
    });
  }
  if (type == "PiecewiseLinearFunction") {
    return readXY(ctx, el, [](std::vector<double> x, std::vector<double> y) {
      return makePiecewiseLinear(std::move(x), std::move(y));
    });
  }
  if (type == "GCVSpline") {
    // GCVSpline: <half_order> (degree 2*half_order-1), <error_variance>
    // (default 0), <x>, <y>; OpenSim 4 refits from these and ignores
    // <weights> and <coefficients>.
    const pugi::xml_node ho = el.child("half_order");
    if (!ho) ctx.fail(el, "expected <half_order> (1..4: degree 1, 3, 5 or 7)");
    const int half_order = ctx.toInt(ho);
    if (half_order < 1 || half_order > 4) {
      ctx.fail(ho, "expected half_order 1..4 (degree 1, 3, 5 or 7), got " + std::to_string(half_order));
    }
    const pugi::xml_node ev = el.child("error_variance");
    const double error_variance = ev ? ctx.toDouble(ev) : 0.0;
    if (error_variance != 0.0) {
      ctx.fail(ev, "error_variance " + ctx.toText(ev) +
                       " asks for a smoothing spline; only error_variance 0 (the interpolating spline) is supported");
    }
    std::vector<double> x = requiredList(ctx, el, "x");
    std::vector<double> y = requiredList(ctx, el, "y");
    if (x.size() != y.size()) {
      ctx.fail(el, "x and y have " + std::to_string(x.size()) + " and " + std::to_string(y.size()) +
                       " values (expected the same number)");
    }
    return build(ctx, el, [&] { return makeGcvSpline(2 * half_order - 1, std::move(x), y); });
  }
  if (type == "MultiplierFunction") {
    // MultiplierFunction: <function><Inner/></function> (or the inner element
    // directly) and <scale> (default 1).
    const pugi::xml_node inner = functionChild(el);
    if (!inner) {
      ctx.fail(el, "expected an inner function (<function><SimmSpline>...</SimmSpline></function> or a function element)");
    }
    FunctionPtr f = readFunctionAt(ctx, inner, depth + 1);
    const double scale = ctx.childDouble(el, "scale", 1.0);
    return build(ctx, el, [&] { return makeMultiplier(std::move(f), scale); });
  }
  ctx.fail(el, "unsupported function <" + type + "> (supported: " + kSupported + ")");
  return nullptr;  // not reached: fail() throws
}
}  // namespace

}  // namespace sinew::models::detail
