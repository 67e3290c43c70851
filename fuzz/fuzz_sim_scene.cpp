// libFuzzer target: `sinew simulate` scene JSON (forward::readSimSceneFile with
// the `sinew wrap` shape registry), parsing only (no Simbody system is built).
#include "fuzz_common.hpp"

#include <sinew/forward/wrap_scene.hpp>

#include <sinew/forward/simulate.hpp>

using namespace sinew;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = fuzz::writeTemp(data, size, ".json");
  forward::SimSceneSpec spec;
  if (!fuzz::expectTypedError<forward::SceneError>(path, [&] {
        spec = forward::readSimSceneFile(path, &forward::makeWrapShape);
      }))
    return 0;
  fuzz::require(spec.end_time > spec.start_time && spec.output_interval > 0, "bad time range accepted");
  for (const auto& s : spec.surfaces) fuzz::require(s.surface != nullptr, "surface without geometry: " + s.name);
  return 0;
}
