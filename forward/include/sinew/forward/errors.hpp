// Errors of the forward module.
#pragma once

#include <sinew/error.hpp>

namespace sinew::forward {

/// Bad scene input (`sinew wrap` and `sinew simulate` scenes): the message names
/// the file and the JSON path of the field, e.g. "scene.json: obstacles[2].radius".
class SceneError : public Error {
 public:
  using Error::Error;
};

}  // namespace sinew::forward
