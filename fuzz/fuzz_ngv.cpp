// libFuzzer target: NGV property fuzz (tests/reliability/ngv_property.hpp) -
// scene and warm-start perturbation are drawn from the input bytes.
#include "fuzz_common.hpp"

#include "../tests/reliability/ngv_property.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  sinew::reliability::Bytes b(data, size, size);
  // Converged paths through an obstacle are known findings (docs/reliability.md,
  // findings 2-3): counted, not fatal, so the fuzzer keeps looking for the rest.
  sinew::reliability::NgvStats stats;
  const std::string why = sinew::reliability::runNgvCase(b, &stats);
  if (!why.empty()) sinew::fuzz::finding("NGV property: " + why);
  return 0;
}
