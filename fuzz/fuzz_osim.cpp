// libFuzzer target: .osim reader (models::readOsimString + toJson, what
// `sinew model` does).
#include "fuzz_common.hpp"

#include <sinew/models/errors.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/model_json.hpp>

using namespace sinew;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string xml(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.osim";
  models::Model m;
  if (!fuzz::expectTypedError<models::ParseError>(source, [&] { m = models::readOsimString(xml, source); }))
    return 0;
  const std::string dumped = models::toJson(m).dump();  // must not throw (e.g. invalid UTF-8 names)
  fuzz::require(!dumped.empty(), "empty JSON dump");
  return 0;
}
