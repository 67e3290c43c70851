// sinew: command-line front end. Dispatches to registered subcommands and turns
// any escaping exception into a clear message and a non-zero exit status.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <string>
#include <vector>

#include <sinew/error.hpp>

#include "cli_common.hpp"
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
  std::vector<char*> argv_v(argv, argv + argc);
  if (argc >= 2 && (!std::strcmp(argv[1], "--version") || !std::strcmp(argv[1], "-V"))) argv_v[1] = const_cast<char*>("version");
  // `sinew help <command>` = `sinew <command> --help`
  std::string help_flag = "--help";
  if (argc == 3 && !std::strcmp(argv[1], "help")) {
    argv_v = {argv[0], argv[2], help_flag.data()};
    argc = 3;
  }
  argv = argv_v.data();
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
      !std::strcmp(argv[1], "help")) {
    printUsage();
    return argc < 2 ? sinew::app::kExitUsage : 0;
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
    } catch (const sinew::app::UsageError& e) {  // a bad option value: the message names the option
      std::fprintf(stderr, "sinew %s: error: %s (see 'sinew %s --help')\n", name.c_str(), e.what(), name.c_str());
      return sinew::app::kExitUsage;
    } catch (const sinew::Error& e) {  // every module's errors: the message names file, element or option
      std::fprintf(stderr, "sinew %s: error: %s\n", name.c_str(), e.what());
      return 1;
    } catch (const std::exception& e) {  // from the standard library or a dependency (filesystem, JSON, ...)
      std::fprintf(stderr, "sinew %s: error: %s\n", name.c_str(), e.what());
      return 1;
    }
  }
  std::string near;
  for (const auto& c : sinew::app::commands()) {
    size_t common = 0;  // a near miss: same first letters or one inside the other
    while (common < name.size() && common < c.name.size() && name[common] == c.name[common]) ++common;
    if (common >= 2 || (name.size() > 2 && c.name.find(name) != std::string::npos)) near = c.name;
  }
  std::fprintf(stderr, "sinew: error: unknown command '%s'%s\n\n", name.c_str(),
               near.empty() ? "" : ("; did you mean `" + near + "`?").c_str());
  printUsage();
  return sinew::app::kExitUsage;
}
