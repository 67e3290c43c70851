// `sinew run-tool SETUP.xml`: runs an OpenSim tool setup with Sinew's engine, as
// `opensim-cmd run-tool` would, and writes the result files OpenSim writes,
// named as OpenSim names them, into the setup's results_directory:
//   InverseDynamicsTool -> <output_gen_force_file>
//   AnalyzeTool         -> <tool>_StaticOptimization_{activation,force}.sto,
//                          <tool>_JointReaction_ReactionLoads.sto,
//                          <tool>_MuscleAnalysis_{Length,LengtheningSpeed,FiberLength,
//                            PennationAngle,MomentArm_<coord>}.sto,
//                          <tool>_InverseDynamics.sto
//   ForwardTool         -> <tool>_states.sto
// The mapping of every property to Sinew's behaviour is in docs/run_tool.md.
#pragma once

#include <sinew/tools/setup.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace sinew::tools {

struct RunToolOptions {
  std::optional<std::string> results_directory;  ///< --out: overrides the setup's
};

struct RunToolResult {
  std::string results_directory;
  std::vector<std::string> files;  ///< written, names within results_directory
  int frames = 0;
  int so_failed_frames = 0, path_failed_frames = 0;
};

/// Runs `setup`. `note` receives one line per decision (what is used, what is
/// ignored and why). Throws sinew::Error naming the setup and property on bad
/// input; writes nothing then. Every file is written to a temporary folder and
/// renamed into place.
RunToolResult runTool(const ToolSetup& setup, const RunToolOptions& options,
                      const std::function<void(const std::string&)>& note);

}  // namespace sinew::tools
