// The list of `sinew bench` suites (bench.hpp).
#include <sinew/bench/bench.hpp>

#include <algorithm>

namespace sinew::bench {

const std::vector<BenchSuite>& benchSuites() {
  static const std::vector<BenchSuite> suites = [] {
    std::vector<BenchSuite> s{batchSuite(), calibrateSuite(), complexSuite(), idSuite(), simulateSuite(), wrappingSuite()};
    std::sort(s.begin(), s.end(), [](const BenchSuite& a, const BenchSuite& b) { return a.name < b.name; });
    return s;
  }();
  return suites;
}

}  // namespace sinew::bench
