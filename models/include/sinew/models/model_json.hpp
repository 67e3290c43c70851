// JSON description of a Model (what `sinew model --json` prints), so scripts
// and tests can check what was read. Units as in model.hpp (SI, rad).
#pragma once

#include <nlohmann/json.hpp>

#include "sinew/models/model.hpp"

namespace sinew::models {

// Object with "name", "source_file", "format_version", "gravity", "ground",
// and lists "bodies", "joints", "coordinates", "muscles", "wrap_objects",
// "actuators", "markers", "warnings". Every list entry has a "name".
nlohmann::json toJson(const Model& model);

}  // namespace sinew::models
