// libFuzzer target: .sto/.mot reader (models::readStorageString) and the
// degrees conversion every `sinew` command applies after reading a motion.
#include "fuzz_common.hpp"

#include <sinew/models/errors.hpp>
#include <sinew/models/storage.hpp>

using namespace sinew;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.sto";
  models::Storage s;
  if (!fuzz::expectTypedError<models::ParseError>(source, [&] { s = models::readStorageString(text, source); }))
    return 0;
  // Documented invariants of an accepted storage (storage.hpp).
  fuzz::require(s.data.size() == s.time.size(), "rows of data != rows of time");
  for (size_t r = 0; r < s.rows(); ++r) {
    fuzz::require(s.data[r].size() == s.labels.size(), "ragged row " + std::to_string(r));
    if (r > 0) fuzz::require(s.time[r] > s.time[r - 1], "time not strictly increasing at row " + std::to_string(r));
  }
  for (size_t c = 0; c < s.labels.size(); ++c)
    fuzz::require(s.columnIndex(s.labels[c]) >= 0, "label not found by columnIndex: " + s.labels[c]);
  std::vector<std::string> rot(s.labels.begin(), s.labels.end());
  fuzz::expectTypedError<models::ParseError>(source, [&] { models::convertToRadiansIfInDegrees(s, rot, true); });
  return 0;
}
