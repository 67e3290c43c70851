// `sinew run-tool SETUP.xml [--out DIR]`: runs an OpenSim tool setup file
// (InverseDynamicsTool, AnalyzeTool) as `opensim-cmd run-tool` does, writing
// OpenSim's result files into its results_directory (docs/run_tool.md).
#include <CLI/CLI.hpp>

#include <sinew/tools/run_tool.hpp>
#include <sinew/tools/setup.hpp>

#include <cstdio>

#include "cli_common.hpp"
#include "command.hpp"

namespace {

int run(int argc, char** argv) {
  CLI::App app("Runs an OpenSim tool setup file as `opensim-cmd run-tool` does: InverseDynamicsTool; AnalyzeTool "
               "with StaticOptimization, JointReaction, MuscleAnalysis, InverseDynamics; ForwardTool. Paths resolve against the "
               "setup's folder; result files are named and placed as OpenSim writes them "
               "(<results_directory>/<tool>_<analysis>_*.sto). What is used and what is ignored is printed.",
               argv[0]);
  std::string setup_file, out_dir;
  app.add_option("setup", setup_file, "OpenSim setup file (.xml)")->required();
  app.add_option("--out", out_dir, "results folder (default: the setup's results_directory)")
      ->check(sinew::app::checkOutputPath);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sinew::app::parseFailure(app, e);
  }
  const sinew::tools::ToolSetup setup = sinew::tools::readSetup(setup_file);
  sinew::tools::RunToolOptions opt;
  if (app.count("--out")) opt.results_directory = out_dir;
  const auto r = sinew::tools::runTool(setup, opt, [](const std::string& s) { std::printf("  %s\n", s.c_str()); });
  std::printf("sinew run-tool: %d frame(s); %d with a failed static optimization, %d with a non-converged path\n",
              r.frames, r.so_failed_frames, r.path_failed_frames);
  for (const auto& f : r.files) std::printf("  wrote %s/%s\n", r.results_directory.c_str(), f.c_str());
  return r.so_failed_frames || r.path_failed_frames ? 3 : 0;
}

const bool registered = sinew::app::registerCommand(
    {"run-tool", "run an OpenSim setup file (InverseDynamicsTool, AnalyzeTool: SO, JR, MuscleAnalysis; ForwardTool)", &run});

}  // namespace
