// Running an OpenSim tool setup with Sinew's engine (see run_tool.hpp).
#include <sinew/engine/engine.hpp>
#include <sinew/engine/errors.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/engine/reactions_tool.hpp>
#include <sinew/models/errors.hpp>
#include <sinew/models/external_loads.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/result_set.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>
#include <sinew/tools/run_tool.hpp>

#include "tool_detail.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

namespace sinew::tools {

namespace fs = std::filesystem;
using Note = std::function<void(const std::string&)>;

namespace detail {

std::vector<std::string> writeTables(const std::string& dir,
                                     const std::vector<std::pair<std::string, models::Storage>>& tables) {
  try {
    models::StagedFiles set(dir);
    for (const auto& [name, t] : tables) models::writeStorage(t, set.path(name));
    return set.commit();
  } catch (const fs::filesystem_error& e) {
    throw models::WriteError("writing results to '" + dir + "': " + e.what());
  }
}

}  // namespace detail

namespace {

using detail::writeTables;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// The rows OpenSim writes for an analysis from a table of this run's frames
// (`all`, matched by time): AnalyzeTool::run's stepping on the frames' storage
// rows (the first and last frame always, between them the rows with
// row % step_interval == 0; engine::analysisFrameIndices). The analysis's own
// start_time / end_time are not used, as in OpenSim 4 (no analysis reads them).
models::Storage window(const models::Storage& s, const engine::FrameKinematics& all, const AnalysisSetup& a) {
  std::vector<int> rows;
  size_t k = 0;
  for (double t : s.time) {
    while (k < all.time.size() && all.time[k] < t - 1e-9) ++k;
    const bool found = k < all.time.size() && std::abs(all.time[k] - t) <= 1e-9 && k < all.row.size();
    rows.push_back(found ? all.row[k] : static_cast<int>(rows.size()));
  }
  models::Storage out = s;
  out.time.clear();
  out.data.clear();
  for (size_t r : engine::analysisFrameIndices(s.time, rows, std::nullopt, std::nullopt, a.step_interval)) {
    out.time.push_back(s.time[r]);
    out.data.push_back(s.data[r]);
  }
  return out;
}

// The model with the setup's force sets (OpenSim: replace_force_set replaces the
// model's whole ForceSet, muscles included; else the files' forces are appended).
models::Model loadModel(const ToolSetup& s, engine::PipelineOptions& opt, const Note& note) {
  models::Model model = models::readOsim(s.model_file);
  note("model: " + s.model_file + " (" + std::to_string(model.muscles.size()) + " muscles)");
  for (const auto& w : model.warnings) note("warning: " + w);
  if (s.replace_force_set) {
    model.muscles.clear();
    model.actuators.clear();
    model.body_actuators.clear();
    note("replace_force_set = true: the model's forces (muscles included) are replaced by force_set_files");
  }
  for (const auto& f : s.force_set_files) {
    models::ActuatorFile af = models::readActuatorFile(f, model);
    note("force_set_files: " + f + " (" + std::to_string(af.coordinate.size()) + " coordinate, " +
         std::to_string(af.body.size()) + " body actuators)");
    opt.reserves.insert(opt.reserves.end(), af.coordinate.begin(), af.coordinate.end());
    model.body_actuators.insert(model.body_actuators.end(), af.body.begin(), af.body.end());
  }
  if (!s.external_loads_file.empty()) {
    opt.external_loads = models::readExternalLoads(s.external_loads_file);
    models::checkExternalLoads(*opt.external_loads, model);
    note("external_loads_file: " + s.external_loads_file + " (" + std::to_string(opt.external_loads->forces.size()) +
         " forces)");
  }
  return model;
}

// Coordinates (filtered as the setup says) or a states file (as it is).
models::Motion loadKinematics(const ToolSetup& s, engine::PipelineOptions& opt, const Note& note) {
  if (!s.speeds_file.empty()) note("speeds_file ignored: speeds are the derivative of the spline of q");
  if (!s.coordinates_file.empty()) {
    models::Motion m = models::readMotion(s.coordinates_file);
    opt.lowpass_hz = s.lowpass_hz;
    note("coordinates_file: " + s.coordinates_file + (m.in_degrees ? " (degrees)" : " (radians)") +
         ", low-pass " + (s.lowpass_hz ? fmt(*s.lowpass_hz) + " Hz" : std::string("none")));
    if (m.notice) note("notice: " + *m.notice);
    return m;
  }
  models::Motion m = models::readMotion(s.states_file);
  opt.lowpass_hz.reset();
  note("states_file: " + s.states_file + " (used as it is: lowpass_cutoff_frequency_for_coordinates applies to a "
       "coordinates_file only)");
  return m;
}

// OpenSim's tools analyse the part of [initial_time, final_time] the kinematics
// cover (InverseDynamicsTool::run compares with the first and last rows).
void clampToData(const ToolSetup& s, const models::Storage& kin, engine::PipelineOptions& opt, const Note& note) {
  opt.start_time = s.initial_time;
  opt.end_time = s.final_time;
  if (kin.time.empty()) return;
  const double t0 = kin.time.front(), t1 = kin.time.back();
  if (opt.start_time && *opt.start_time < t0) {
    note("initial time " + fmt(*opt.start_time) + " s is before the kinematics' first row: starts at " + fmt(t0) +
         " s, as OpenSim");
    opt.start_time = t0;
  }
  if (opt.end_time && *opt.end_time > t1) {
    note("final time " + fmt(*opt.end_time) + " s is after the kinematics' last row: ends at " + fmt(t1) +
         " s, as OpenSim");
    opt.end_time = t1;
  }
}

void printIgnored(const ToolSetup& s, const Note& note) {
  for (const auto& i : s.ignored) note("ignored: " + i);
  if (!s.unknown.empty()) {
    std::string u;
    for (const auto& n : s.unknown) u += (u.empty() ? "" : ", ") + n;
    note("warning: properties Sinew does not know (not used): " + u);
  }
}

RunToolResult runInverseDynamicsTool(const ToolSetup& s, const std::string& dir, const Note& note) {
  engine::PipelineOptions opt;
  const models::Model model = loadModel(s, opt, note);
  const models::Motion m = loadKinematics(s, opt, note);
  bool excludes_muscles = false;
  for (const auto& f : s.forces_to_exclude) excludes_muscles |= lower(f) == "muscles";
  if (!excludes_muscles)
    note("forces_to_exclude does not name Muscles: Sinew's inverse dynamics never includes muscle forces "
         "(OpenSim would include the muscles' passive forces)");
  clampToData(s, m.table, opt, note);
  opt.run_static_optimization = false;
  opt.reactions.clear();
  const engine::PipelineResult r = engine::runPipeline(model, m.table, m.in_degrees, opt);
  RunToolResult out;
  out.results_directory = dir;
  out.frames = r.frames;
  out.path_failed_frames = static_cast<int>(r.path_failure_times.size());
  out.files = writeTables(dir, {{s.output_gen_force_file, r.inverse_dynamics}});
  return out;
}

// One JointReaction analysis, as OpenSim's AnalyzeTool runs it: q, u from the
// spline of q (or the states as they are), the frames AnalyzeTool::run records
// (step_interval on the row number, first and last always), accelerations by
// forward dynamics with gravity, external loads and the forces_file's actuator
// forces, or without one the muscles' own forces at the model's default states
// (a static optimization in the same setup works on its own copy of the model:
// its forces never reach the JointReaction).
models::Storage runJointReaction(const ToolSetup& s, const AnalysisSetup& a, const models::Model& model,
                                 engine::Engine& e, const engine::PipelineOptions& opt,
                                 const engine::FrameKinematics& all, bool with_so, const Note& note) {
  auto join = [](const std::vector<std::string>& v) {
    std::string r;
    for (const auto& x : v) r += (r.empty() ? "" : ",") + x;
    return r;
  };
  const auto requests = engine::parseReactionRequests(e, join(a.joint_names), join(a.apply_on_bodies),
                                                      join(a.express_in_frame));
  const auto reactions = engine::resolveReactions(e, requests);
  // The frames OpenSim records over [initial_time, final_time].
  const engine::FrameKinematics kin = engine::selectAnalysisFrames(all, opt.start_time, opt.end_time, a.step_interval);
  if (kin.time.empty())
    throw engine::InputError(s.setup_file + ": " + a.name + ": no kinematics rows inside its time range");
  engine::ActuatorForces forces;
  // JointReaction::loadForcesFromFile: a file without a column for every actuator
  // of the model (muscles, force_set_files' actuators included) is not used.
  std::vector<std::string> lacking;
  if (!a.forces_file.empty()) {
    const models::Storage table = models::readStorage(a.forces_file);
    auto need = [&](const std::string& name) {
      if (table.columnIndex(name) < 0) lacking.push_back(name);
    };
    for (const auto& x : model.muscles) need(x.name);
    for (const auto& x : model.actuators) need(x.name);
    for (const auto& x : opt.reserves) need(x.name);
    for (const auto& x : model.body_actuators) need(x.name);
    if (lacking.empty()) {
      forces = engine::ActuatorForces(e, table, opt.reserves);
      note(a.name + ": forces_file " + a.forces_file);
    } else {
      note("warning: " + a.name + ": forces_file " + a.forces_file + " has no column for " +
           std::to_string(lacking.size()) + " actuator(s) (" + join(lacking) +
           "): not used, as OpenSim, which then builds the actuator forces from the states");
    }
  }
  if (forces.empty()) {
    const std::string why = a.name + (lacking.empty() ? ": no forces_file: " : ": forces_file not used: ");
    const bool file_fibers = !kin.fiber_length.empty();
    if (model.muscles.empty())
      note(why + "the model has no muscles; actuators zero (gravity, external loads), as OpenSim");
    else
      note(why + "muscle forces = the tendon forces at the " +
           (file_fibers ? std::string("states file's fibre lengths (the model's default where a column is missing)")
                        : std::string("model's default fibre lengths (default_fiber_length)")) +
           ", actuators zero, as OpenSim" +
           (with_so ? " (this setup's static optimization forces are not used, as in OpenSim: name its _force.sto "
                      "in forces_file for those)"
                    : ""));
    const auto missing = engine::musclesWithoutStateForce(model);
    if (!missing.empty()) note("warning: " + a.name + ": no state force for " + join(missing) + ": zero force used");
  }
  return engine::runReactions(e, kin, forces, reactions, engine::MuscleForces::States).reactions;
}

RunToolResult runAnalyzeTool(const ToolSetup& s, const std::string& dir, const Note& note) {
  engine::PipelineOptions opt;
  models::Model model = loadModel(s, opt, note);
  const models::Motion m = loadKinematics(s, opt, note);
  const AnalysisSetup* so = nullptr;
  bool need_pipeline = false;
  for (const auto& a : s.analyses) {
    if (!a.on) {
      note(a.name + ": off");
      continue;
    }
    if (a.type == "StaticOptimization") {
      if (so) throw models::ParseError(s.setup_file + ": more than one StaticOptimization analysis");
      so = &a;
    }
    if (a.type != "JointReaction") need_pipeline = true;
  }
  if (so) {
    if (!so->use_model_force_set)
      throw models::ParseError(s.setup_file + ": " + so->name +
                               ".use_model_force_set = false is not supported (expected true: SO over the model's "
                               "muscles and actuators)");
    opt.physiological = so->use_muscle_physiology;
    opt.exponent = so->activation_exponent;
    if (so->convergence_criterion || so->max_iterations)
      note(so->name + ": optimizer_convergence_criterion / optimizer_max_iterations ignored (Sinew's solver "
           "tolerances are fixed)");
    note(so->name + ": activation_exponent " + fmt(opt.exponent) + ", use_muscle_physiology " +
         (opt.physiological ? "true" : "false"));
  }
  opt.run_static_optimization = so != nullptr;
  clampToData(s, m.table, opt, note);
  opt.reactions.clear();

  RunToolResult out;
  out.results_directory = dir;
  std::vector<std::pair<std::string, models::Storage>> tables;
  // This run's frames with their rows in OpenSim's states storage (q, u for JR;
  // a states file's rows are its own, no Engine needed for them).
  const bool any_jr = std::any_of(s.analyses.begin(), s.analyses.end(),
                                  [](const AnalysisSetup& a) { return a.on && a.type == "JointReaction"; });
  std::unique_ptr<engine::Engine> e;
  engine::FrameKinematics all;
  if (any_jr || !s.coordinates_file.empty()) {
    e = std::make_unique<engine::Engine>(model);
    if (opt.external_loads) e->setExternalLoads(*opt.external_loads);
    all = s.coordinates_file.empty() ? engine::kinematicsFromStates(*e, m.table)
                                     : engine::kinematicsFromMotion(*e, m.table, m.in_degrees, opt.lowpass_hz);
  } else {
    all.time = m.table.time;
    for (size_t i = 0; i < all.time.size(); ++i) all.row.push_back(static_cast<int>(i));
  }
  std::optional<engine::PipelineResult> r;
  if (need_pipeline) {
    r = engine::runPipeline(model, m.table, m.in_degrees, opt);
    out.frames = r->frames;
    out.so_failed_frames = static_cast<int>(r->so_failure_times.size());
    out.path_failed_frames = static_cast<int>(r->path_failure_times.size());
    for (const auto& w : r->warnings) note("warning: " + w);
  }
  const std::string pre = s.name.empty() ? "" : s.name + "_";
  for (const auto& a : s.analyses) {
    if (!a.on) continue;
    if (a.start_time || a.end_time)
      note(a.name + ": start_time / end_time not used (as OpenSim's AnalyzeTool: its rows span initial_time .. "
                    "final_time, every step_interval-th row plus the first and last)");
    auto add = [&](const std::string& suffix, const models::Storage& t) {
      tables.push_back({pre + a.name + "_" + suffix + ".sto", window(t, all, a)});
    };
    if (a.type == "StaticOptimization") {
      add("activation", r->so_activation);
      add("force", r->so_force);
    } else if (a.type == "MuscleAnalysis") {
      add("Length", r->length);
      add("LengtheningSpeed", r->lengthening_speed);
      add("FiberLength", r->fiber_length);
      add("PennationAngle", r->pennation_angle);
      for (const auto& ma : r->moment_arms) add(ma.name, ma);
    } else if (a.type == "InverseDynamics") {
      tables.push_back({pre + a.name + ".sto", window(r->inverse_dynamics, all, a)});
    } else if (a.type == "JointReaction") {
      const models::Storage jr = runJointReaction(s, a, model, *e, opt, all, so != nullptr, note);
      tables.push_back({pre + a.name + "_ReactionLoads.sto", jr});
    }
  }
  if (tables.empty()) note("no analysis is on: nothing to write");
  else out.files = writeTables(dir, tables);
  if (!out.frames && !tables.empty()) out.frames = static_cast<int>(tables.front().second.rows());
  return out;
}

}  // namespace

RunToolResult runTool(const ToolSetup& s, const RunToolOptions& options, const Note& note) {
  const std::string dir = options.results_directory ? *options.results_directory : s.results_directory;
  if (dir.empty()) throw models::ParseError(s.setup_file + ": results_directory is empty");
  note(s.element + " '" + s.name + "' from " + s.setup_file + " -> " + dir);
  printIgnored(s, note);
  switch (s.kind) {
    case ToolKind::InverseDynamics:
      return runInverseDynamicsTool(s, dir, note);
    case ToolKind::Analyze:
      return runAnalyzeTool(s, dir, note);
    case ToolKind::Forward:
      break;
  }
  return detail::runForwardTool(s, dir, note);
}

}  // namespace sinew::tools
