// ForwardTool: muscle-driven forward simulation from an OpenSim setup (controls
// from a ControlSet, initial states file, integrator tolerance), writing
// <tool>_states.sto as OpenSim's ForwardTool does.
#include <sinew/engine/engine.hpp>
#include <sinew/forward/simulate_muscles.hpp>
#include <sinew/models/errors.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>
#include <sinew/tools/run_tool.hpp>

#include "tool_detail.hpp"

#include <sstream>

namespace sinew::tools::detail {

RunToolResult runForwardTool(const ToolSetup& s, const std::string& dir,
                             const std::function<void(const std::string&)>& note) {
  const models::Model model = models::readOsim(s.model_file);
  note("model: " + s.model_file + " (" + std::to_string(model.muscles.size()) + " muscles)");
  for (const auto& w : model.warnings) note("warning: " + w);
  if (!s.force_set_files.empty() || !s.external_loads_file.empty())
    throw models::ParseError(s.setup_file + ": ForwardTool with force_set_files or external_loads_file is not "
                             "supported yet (expected the model's muscles driven by controls only)");
  engine::Engine eng(model);
  const forward::MuscleSignals controls = forward::MuscleSignals::fromFile(s.controls_file, eng.muscleNames());
  note("controls: " + s.controls_file);
  forward::MuscleForwardOptions opt;
  opt.start_time = s.initial_time.value_or(0.0);
  opt.end_time = s.final_time.value_or(1.0);
  if (!(opt.end_time > opt.start_time))
    throw models::ParseError(s.setup_file + ": final_time must be after initial_time");
  if (s.integrator_error_tolerance) opt.accuracy = *s.integrator_error_tolerance;
  std::ostringstream acc;
  acc << opt.accuracy;
  note("integrator: Dormand-Prince 5(4), integrator_error_tolerance " + acc.str() +
       " (maximum/minimum step sizes and step counts are not used)");
  Eigen::VectorXd q(eng.numCoordinates()), u = Eigen::VectorXd::Zero(eng.numCoordinates()), a(eng.numMuscles());
  for (int j = 0; j < eng.numCoordinates(); ++j) q[j] = eng.assembly().coordinates()[size_t(j)].default_value;
  for (int i = 0; i < eng.numMuscles(); ++i) a[i] = model.muscles[size_t(i)].params.default_activation;
  if (!s.states_file.empty()) {
    // solve_for_equilibrium_for_auxiliary_states = false (OpenSim's default): the
    // file's fibre lengths and activations as they are; true: fibres at
    // tendon-fibre equilibrium.
    forward::initialStateFromStorage(eng, models::readStorage(s.states_file), opt.start_time, q, u, a,
                                     s.solve_for_equilibrium ? nullptr : &opt.initial_fiber_lengths);
    note("states_file: " + s.states_file + (s.solve_for_equilibrium
                                                 ? " (q, u, activations; fibre lengths at tendon-fibre equilibrium: "
                                                   "solve_for_equilibrium_for_auxiliary_states = true)"
                                                 : " (q, u, activations and fibre lengths as they are: "
                                                   "solve_for_equilibrium_for_auxiliary_states = false)"));
  } else {
    note("no states_file: the model's default coordinates and activations, fibres at equilibrium");
  }
  const forward::MuscleForwardResult r = forward::simulateMuscleDriven(eng, controls, q, u, a, opt);
  if (r.interrupted) throw models::WriteError(s.setup_file + ": simulation interrupted; nothing written");

  const std::string name = (s.name.empty() ? std::string() : s.name + "_") + "states.sto";
  RunToolResult res;
  res.results_directory = dir;
  res.files = writeTables(dir, {{name, r.states}});
  res.frames = static_cast<int>(r.states.rows());
  note("simulated " + std::to_string(opt.end_time - opt.start_time) + " s: " + std::to_string(r.steps) +
       " steps, " + std::to_string(r.rejected) + " rejected");
  return res;
}

}  // namespace sinew::tools::detail
