// Private: reading OpenSim <Function> elements of an .osim file into
// sinew::models::Function (models/function.hpp).
#pragma once

#include <pugixml.hpp>

#include <cstddef>
#include <vector>

#include "osim_xml.hpp"
#include "sinew/models/function.hpp"

namespace sinew::models::detail {

// Reads the function element `el` itself (<SimmSpline>, <LinearFunction>,
// <Constant>, <MultiplierFunction>, <PolynomialFunction>, <NaturalCubicSpline>,
// <GCVSpline>, <PiecewiseLinearFunction>). Unsupported types and bad data
// `fail` at the element (file, line, element path, what was expected).
FunctionPtr readFunction(const XmlContext& ctx, const pugi::xml_node& el);

// The function child of a property holder: 4.0 writes <x_location><SimmSpline>…
// or <LinearFunction name="function">; older files wrap it in <function>.
// Returns an empty node if `holder` has no element child that is a function.
pugi::xml_node functionChild(const pugi::xml_node& holder);

// Helpers shared by function.cpp and function_splines.cpp.

// OpenSim's EQUAL_WITHIN_ERROR tolerance (SimmMacros.h ROUNDOFF_ERROR): an x
// this close to an end knot evaluates as that knot.
constexpr double kRoundoff = 2e-13;
// Throws std::invalid_argument unless order is 1 or 2.
void checkDerivativeOrder(int order, const char* type);
// Throws std::invalid_argument ("<type>: x and y have 7 and 6 values", "x must
// be strictly increasing ...", too few points, non-finite values).
void checkKnots(const std::vector<double>& x, const std::vector<double>& y, size_t min_points, const char* type);
// k with x[k] <= t <= x[k+1] for x[0] < t < x.back() (bisection, O(log n)).
size_t knotInterval(const std::vector<double>& x, double t);

}  // namespace sinew::models::detail
