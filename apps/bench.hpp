// Registry for `sinew bench <name>` suites. A suite file (apps/bench_<name>.cpp)
// defines
//   static const bool registered = sinew::app::registerBench({"name", "summary", &run});
// run(argc, argv) gets argv[0] == "sinew bench <name>"; with --json it prints
// machine-readable figures (documented in the README) on stdout.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace sinew::app {

struct BenchSuite {
  std::string name;
  std::string summary;
  std::function<int(int, char**)> run;
};

bool registerBench(BenchSuite suite);
const std::vector<BenchSuite>& benchSuites();

}  // namespace sinew::app
