// Jet passes for the segment sizes of single- and double-cylinder structures
// (6, 12, 18 parameters), compiled with raised inlining limits
// (calibration/CMakeLists.txt): at GCC's defaults much of the Jet arithmetic
// stays out of line.
#include "jet_pass.hpp"

namespace sinew::calibration::detail {
SINEW_JET_PASS(6);
SINEW_JET_PASS(12);
SINEW_JET_PASS(18);
}  // namespace sinew::calibration::detail
