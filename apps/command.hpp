// Subcommand registry for the `sinew` executable. A subcommand file defines
//   static const bool registered = sinew::app::registerCommand({"name", "summary", &run});
// where run(argc, argv) receives argv[0] == "sinew <name>" and returns the exit status.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace sinew::app {

struct Command {
  std::string name;
  std::string summary;
  std::function<int(int, char**)> run;
};

bool registerCommand(Command cmd);
const std::vector<Command>& commands();

}  // namespace sinew::app
