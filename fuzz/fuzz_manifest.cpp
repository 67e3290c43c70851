// libFuzzer target: `sinew batch` manifest CSV (batch::readManifest).
#include "fuzz_common.hpp"

#include <sinew/batch/records.hpp>

#include <set>

using namespace sinew;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string path = fuzz::writeTemp(data, size, ".csv");
  std::vector<batch::BatchTrial> trials;
  if (!fuzz::expectTypedError<batch::BatchError>(path, [&] { trials = batch::readManifest(path); })) return 0;
  std::set<std::string> ids;
  for (const auto& t : trials) {
    fuzz::require(!t.id.empty() && t.id[0] != '.' && t.id.find('/') == std::string::npos, "bad trial id accepted: " + t.id);
    fuzz::require(ids.insert(t.id).second, "duplicate id accepted: " + t.id);
    fuzz::require(!t.model.empty() && !t.motion.empty(), "empty model/motion accepted");
    fuzz::require(t.exponent >= 1 && std::isfinite(t.exponent), "bad exponent accepted");
    if (t.lowpass_hz) fuzz::require(*t.lowpass_hz > 0 && std::isfinite(*t.lowpass_hz), "bad lowpass accepted");
  }
  return 0;
}
