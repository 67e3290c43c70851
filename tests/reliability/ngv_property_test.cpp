// NGV property test with a fixed seed list (the libFuzzer twin is
// fuzz/fuzz_ngv.cpp): random obstacles, then a warm start perturbed by large
// angles; see ngv_property.hpp for the properties checked.
#include "ngv_property.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <vector>

namespace {

TEST(NgvProperty, RandomScenesAndBadWarmStarts) {
  constexpr int kCases = 400;
  sinew::reliability::NgvStats stats;
  for (int seed = 1; seed <= kCases; ++seed) {
    sinew::reliability::Bytes b(nullptr, 0, uint64_t(seed));
    const std::string why = sinew::reliability::runNgvCase(b, &stats);
    EXPECT_TRUE(why.empty()) << "seed " << seed << ": " << why;
  }
  // The property must not hold vacuously: most random scenes are solvable.
  EXPECT_GT(stats.converged, kCases / 2) << stats.converged << " of " << kCases << " cold solves converged";
  RecordProperty("cold_converged", stats.converged);
  // fuzz_ngv findings 2 and 3 (docs/reliability.md): converged paths through an
  // obstacle (seeds 2, 175, 354 from a bad warm start; seed 184 cold, out of path
  // order). solvePath now post-checks every converged path: a bad warm start is
  // solved again cold, and a path it cannot repair is reported as Failed.
  RecordProperty("warm_penetrations", stats.warm_penetrations);
  EXPECT_EQ(stats.warm_penetrations, 0) << stats.last_penetration;
  EXPECT_EQ(stats.cold_penetrations, 0) << stats.last_penetration;
}

}  // namespace

// fuzz_ngv finding 6 (docs/reliability.md): from this input's perturbed warm
// start, solvePath returned Converged with a length (5.88 m) below the straight
// line (7.30 m). Fixed: solvePath's post-check rejects such a path and solves
// again from a cold start.
TEST(NgvProperty, FuzzFindingWarmStartShorterThanStraightLine) {
  std::ifstream f(SINEW_SOURCE_DIR "/tests/reliability/ngv_findings/warm_start_shorter_than_straight_line",
                  std::ios::binary);
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(bytes.empty());
  sinew::reliability::Bytes b(bytes.data(), bytes.size(), bytes.size());
  sinew::reliability::NgvStats stats;
  EXPECT_EQ(sinew::reliability::runNgvCase(b, &stats), "");
}
