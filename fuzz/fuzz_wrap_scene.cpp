// libFuzzer target: wrapping-scene JSON of `sinew wrap` (apps/wrap_scene.*),
// through the same steps as readWrapSceneFile, with every registered shape.
#include "fuzz_common.hpp"

#include <sinew/forward/wrap_scene.hpp>

#include <cmath>

using namespace sinew;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = fuzz::writeTemp(data, size, ".json");
  wrapping::PathProblem p;
  if (!fuzz::expectTypedError<forward::SceneError>(path, [&] { p = forward::readWrapSceneFile(path); })) return 0;
  fuzz::require(p.origin_G.allFinite() && p.insertion_G.allFinite(), "non-finite end point accepted");
  for (const auto& o : p.obstacles) {
    fuzz::require(o.surface != nullptr, "obstacle without surface");
    fuzz::require(o.X_GS.matrix().allFinite(), "non-finite obstacle pose accepted");
  }
  return 0;
}
