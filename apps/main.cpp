// sinew: command-line front end. Dispatches to registered subcommands and turns
// any escaping exception into a clear message and a non-zero exit status.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

#include <sinew/error.hpp>

#include "command.hpp"

namespace sinew::app {

static std::vector<Command>& registry() {
  static std::vector<Command> r;
  return r;
}

bool registerCommand(Command cmd) {
  registry().push_back(std::move(cmd));
  return true;
}

const std::vector<Command>& commands() {
  auto& r = registry();
  std::sort(r.begin(), r.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
  return r;
}

}  // namespace sinew::app

static void printUsage() {
  std::printf("sinew — musculoskeletal multibody engine (NGV wrapping, Hill muscles, Simbody)\n\n");
  std::printf("usage: sinew <command> [options]   (sinew <command> --help for details)\n\ncommands:\n");
  for (const auto& c : sinew::app::commands()) std::printf("  %-12s %s\n", c.name.c_str(), c.summary.c_str());
}

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    printUsage();
    return argc < 2 ? 2 : 0;
  }
  const std::string name = argv[1];
  for (const auto& c : sinew::app::commands()) {
    if (c.name != name) continue;
    std::string prog = std::string("sinew ") + name;
    std::vector<char*> args;
    args.push_back(prog.data());
    for (int i = 2; i < argc; ++i) args.push_back(argv[i]);
    try {
      return c.run(static_cast<int>(args.size()), args.data());
    } catch (const sinew::Error& e) {  // every module's errors: the message names file, element or option
      std::fprintf(stderr, "sinew %s: error: %s\n", name.c_str(), e.what());
      return 1;
    } catch (const std::exception& e) {  // from the standard library or a dependency (filesystem, JSON, ...)
      std::fprintf(stderr, "sinew %s: error: %s\n", name.c_str(), e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "sinew: unknown command '%s'\n\n", name.c_str());
  printUsage();
  return 2;
}
