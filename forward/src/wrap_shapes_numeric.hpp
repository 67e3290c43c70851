// Internal: the numeric scene shapes (ellipsoid, tori, patch, implicit), added
// to the shape registry of wrap_scene.cpp on its first use.
#pragma once

#include <sinew/forward/wrap_scene.hpp>

#include <map>
#include <string>

namespace sinew::forward::detail {

void addNumericWrapShapes(std::map<std::string, WrapShapeFactory>& shapes);

}  // namespace sinew::forward::detail
