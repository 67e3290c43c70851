// `sinew version`: prints the version and the libraries it was built with.
#include <cstdio>

#include "command.hpp"

namespace {
int run(int, char**) {
  std::printf("sinew 0.1.0 (C++17; Simbody 3.7, Eigen 3.4, SUNDIALS 6.4, Ipopt 3.11 from Debian 12)\n");
  return 0;
}
const bool registered = sinew::app::registerCommand({"version", "print version and dependencies", &run});
}  // namespace
