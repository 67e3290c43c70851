// libFuzzer target: actuator / reserve XML (models::readActuators), alone and
// checked against the arm26 model (what `sinew id --reserves` does).
#include "fuzz_common.hpp"

#include <sinew/models/errors.hpp>
#include <sinew/models/model.hpp>

using namespace sinew;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const models::Model arm26 = models::readOsim(SINEW_DATA_DIR "/arm26/arm26.osim");
  const std::string path = fuzz::writeTemp(data, size, ".xml");
  fuzz::expectTypedError<models::ParseError>(path, [&] { models::readActuators(path); });
  fuzz::expectTypedError<models::ParseError>(path, [&] { models::readActuators(path, arm26); });
  return 0;
}
