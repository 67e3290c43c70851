// `sinew bench <suite> [--json] ...`: dispatches to the registered benchmark suites.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>

#include <sinew/bench/bench.hpp>

#include "command.hpp"


namespace {

void usage() {
  std::printf("usage: sinew bench <suite> [--json] [suite options]\n\nsuites:\n");
  for (const auto& s : sinew::bench::benchSuites()) std::printf("  %-12s %s\n", s.name.c_str(), s.summary.c_str());
}

int run(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    usage();
    return argc < 2 ? 2 : 0;
  }
  for (const auto& s : sinew::bench::benchSuites()) {
    if (s.name != argv[1]) continue;
    std::string prog = std::string("sinew bench ") + argv[1];
    std::vector<char*> args{prog.data()};
    for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
    return s.run(static_cast<int>(args.size()), args.data());
  }
  std::fprintf(stderr, "sinew bench: unknown suite '%s'\n", argv[1]);
  usage();
  return 2;
}

const bool registered = sinew::app::registerCommand({"bench", "run a benchmark suite and print its figures", &run});

}  // namespace
