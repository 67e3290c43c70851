// The `sinew bench <name>` suites. Each suite's run(argc, argv) gets
// argv[0] == "sinew bench <name>"; with --json it prints machine-readable
// figures (docs/benchmarks.md) on stdout. The Google Benchmark targets in
// tests/ reuse the same scene builders (bench_wrapping_*.hpp).
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace sinew::bench {

struct BenchSuite {
  std::string name;
  std::string summary;
  std::function<int(int, char**)> run;
};

/// Every suite, sorted by name.
const std::vector<BenchSuite>& benchSuites();

// One per suite file (bench_<name>.cpp).
BenchSuite batchSuite();
BenchSuite calibrateSuite();
BenchSuite complexSuite();
BenchSuite idSuite();
BenchSuite simulateSuite();
BenchSuite wrappingSuite();

}  // namespace sinew::bench
