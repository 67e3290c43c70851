// OpenSim tool setup files (InverseDynamicsTool, AnalyzeTool, ForwardTool) read
// into plain structs, as `opensim-cmd run-tool` reads them. Every path is
// resolved against the setup file's folder (Windows '\' separators accepted);
// property names are OpenSim's. Reading checks that the files named exist and
// collects the properties Sinew reads but ignores (`ignored`) and the ones it
// does not know (`unknown`), so the caller can print them.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace sinew::tools {

enum class ToolKind { InverseDynamics, Analyze, Forward };

/// One analysis of an AnalyzeTool's AnalysisSet.
struct AnalysisSetup {
  std::string type;  ///< StaticOptimization, JointReaction, MuscleAnalysis, InverseDynamics
  std::string name;  ///< its name attribute (file stem part: <tool>_<name>_...)
  bool on = true;
  std::optional<double> start_time, end_time;
  int step_interval = 1;
  // StaticOptimization
  bool use_model_force_set = true;
  double activation_exponent = 2;
  bool use_muscle_physiology = true;
  std::optional<double> convergence_criterion;
  std::optional<int> max_iterations;
  // JointReaction
  std::vector<std::string> joint_names{"all"}, apply_on_bodies{"child"}, express_in_frame{"ground"};
  std::string forces_file;  ///< resolved; empty = none
};

struct ToolSetup {
  ToolKind kind = ToolKind::InverseDynamics;
  std::string element;      ///< the tool's XML element name
  std::string name;         ///< the tool's name attribute (result file prefix)
  std::string setup_file;   ///< as given
  std::string model_file;   ///< resolved path
  std::string results_directory = "Results";  ///< resolved
  std::vector<std::string> force_set_files;   ///< resolved
  bool replace_force_set = false;
  std::optional<double> initial_time, final_time;
  std::string coordinates_file, states_file, speeds_file, external_loads_file;  ///< resolved; empty = none
  std::optional<double> lowpass_hz;  ///< lowpass_cutoff_frequency_for_coordinates (negative = none)
  // InverseDynamicsTool
  std::string output_gen_force_file = "inverse_dynamics.sto";
  std::vector<std::string> forces_to_exclude;
  // AnalyzeTool
  std::vector<AnalysisSetup> analyses;
  // ForwardTool
  std::string controls_file;
  bool solve_for_equilibrium = false;  ///< solve_for_equilibrium_for_auxiliary_states
  std::optional<double> integrator_error_tolerance, max_step_size, min_step_size;
  std::optional<int> max_steps;

  std::vector<std::string> ignored;  ///< properties read but without effect in Sinew (named, with the reason)
  std::vector<std::string> unknown;  ///< element names Sinew does not know
};

/// Reads `path`. Throws sinew::models::ParseError naming the setup file and the
/// property: unknown tool element (the supported ones listed), a CMC setup
/// ("ComputedMuscleControl is not supported (yet)"), a missing file named by a
/// property (setup, property, resolved path), a malformed number.
ToolSetup readSetup(const std::string& path);

/// `p` (as written in a setup) resolved against the folder of `setup_file`.
std::string resolveSetupPath(const std::string& setup_file, const std::string& p);

}  // namespace sinew::tools
