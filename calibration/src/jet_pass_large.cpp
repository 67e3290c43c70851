// Jet passes for whole paths of more than 18 parameters (Smoothing::segment_jets
// off), at the default inlining limits.
#include "jet_pass.hpp"

namespace sinew::calibration::detail {
SINEW_JET_PASS(24);
SINEW_JET_PASS(30);
SINEW_JET_PASS(36);
SINEW_JET_PASS(48);
SINEW_JET_PASS(64);
}  // namespace sinew::calibration::detail
