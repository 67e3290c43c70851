// sinew.wrap, sinew.simulate and sinew.batch: thin wrappers over the library
// functions `sinew wrap`, `sinew simulate` and `sinew batch` call
// (apps/cmd_wrap.cpp, apps/cmd_simulate.cpp, apps/cmd_batch.cpp), with the
// CLI's options as keyword arguments and the results as dicts.
#include "py_common.hpp"

#include <sinew/batch/batch.hpp>
#include <sinew/engine/engine.hpp>
#include <sinew/engine/errors.hpp>
#include <sinew/forward/simulate.hpp>
#include <sinew/forward/simulate_muscles.hpp>
#include <sinew/forward/wrap_scene.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>
#include <sinew/tools/run_tool.hpp>
#include <sinew/tools/setup.hpp>

#include <signal.h>

#include <csignal>
#include <cstring>
#include <filesystem>
#include <mutex>

namespace sinew::python {

namespace {

using nlohmann::json;

// ---------------------------------------------------------------------------
// Ctrl-C during a long run
// ---------------------------------------------------------------------------

// While a simulation or batch runs (GIL released) Python cannot act on SIGINT;
// this handler asks the run to stop after its current step / trial instead, as
// the CLI does, and the wrapper then raises KeyboardInterrupt. Installed only
// when called from the main thread (where Python handles signals).
volatile std::sig_atomic_t g_batch_stop = 0;
extern "C" void onSimulateSigint(int sig) { forward::requestSimulationStop(sig); }
extern "C" void onBatchSigint(int sig) {
  if (g_batch_stop == 0) g_batch_stop = sig;
}

class SigintGuard {
 public:
  explicit SigintGuard(void (*handler)(int)) {
    const py::module_ threading = py::module_::import("threading");
    active_ = threading.attr("current_thread")().is(threading.attr("main_thread")());
    if (!active_) return;
    struct sigaction sa {};
    sa.sa_handler = handler;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_);
  }
  ~SigintGuard() {
    if (active_) sigaction(SIGINT, &old_, nullptr);
  }
  SigintGuard(const SigintGuard&) = delete;
  SigintGuard& operator=(const SigintGuard&) = delete;

 private:
  bool active_ = false;
  struct sigaction old_ {};
};

// ---------------------------------------------------------------------------
// wrap
// ---------------------------------------------------------------------------

py::object wrap(const py::object& scene) {
  wrapping::PathProblem pb;
  if (py::isinstance<py::dict>(scene)) {
    const json j = pythonToJson(scene, "wrap(scene)");
    pb = forward::parseWrapScene(j, "<scene>");
  } else {
    const std::string path = pathArg(scene, "wrap(scene)");
    pb = forward::readWrapSceneFile(path);
  }
  json out;
  {
    py::gil_scoped_release nogil;
    wrapping::WarmStart warm;
    const wrapping::PathSolution sol = wrapping::solvePath(pb, warm, {});
    out = forward::wrapResultToJson(sol);
    // As apps/cmd_wrap.cpp: which rule chose the wrap sides of the cold start.
    out["cold_start_rule"] = wrapping::toString(sol.cold_start_rule);
    for (std::size_t i = 0; i < sol.obstacles.size(); ++i)
      out["obstacles"][i]["cold_start_rule"] = wrapping::toString(sol.obstacles[i].cold_start_rule);
  }
  return jsonToPython(out);
}

// ---------------------------------------------------------------------------
// simulate
// ---------------------------------------------------------------------------

py::tuple storageTuple(const models::Storage& s) {
  const long rows = static_cast<long>(s.rows()), cols = static_cast<long>(s.labels.size());
  py::array_t<double> data = newArray({rows, cols});
  for (long k = 0; k < rows; ++k)
    if (cols) std::memcpy(data.mutable_data() + k * cols, s.data[size_t(k)].data(), sizeof(double) * size_t(cols));
  return py::make_tuple(s.name, s.labels, toArray(s.time), data);
}

// `sinew simulate SCENE --out DIR [--end --accuracy --integrator]`.
py::dict simulateScene(const py::object& scene, const py::object& out_obj, const py::object& end,
                       const py::object& accuracy, const py::object& integrator) {
  const std::string out = pathArg(out_obj, "out");
  forward::SimSceneSpec spec;
  if (py::isinstance<py::dict>(scene)) {
    spec = forward::parseSimScene(pythonToJson(scene, "simulate(scene)"), "<scene>", &forward::makeWrapShape);
  } else {
    const std::string path = pathArg(scene, "simulate(scene)");
    py::gil_scoped_release nogil;
    spec = forward::readSimSceneFile(path, &forward::makeWrapShape);
  }
  if (!end.is_none()) {
    const double e = end.cast<double>();
    if (!(e > spec.start_time)) throw forward::SceneError("end: must be after the start time");
    spec.end_time = e;
  }
  if (!accuracy.is_none()) {
    const double a = accuracy.cast<double>();
    if (!(a > 0)) throw ArgumentError("accuracy: expected > 0");
    spec.integrator.accuracy = a;
  }
  if (!integrator.is_none()) {
    const std::string i = integrator.cast<std::string>();
    if (i != "rkm" && i != "rkf" && i != "rk3" && i != "verlet")
      throw forward::SceneError("integrator: unknown integrator '" + i + "' (rkm, rkf, rk3, verlet)");
    spec.integrator.type = i;
  }
  forward::SimRunStats st;
  {
    SigintGuard stop(&onSimulateSigint);
    py::gil_scoped_release nogil;
    forward::clearSimulationStop();
    forward::SceneSystem sys(spec);
    st = forward::runSceneToFiles(sys, out);
  }
  py::dict d;
  d["out"] = out;
  d["sim_time"] = st.sim_time;
  d["wall_seconds"] = st.wall_seconds;
  d["real_time_factor"] = st.realTimeFactor();
  d["steps_taken"] = st.steps_taken;
  d["steps_attempted"] = st.steps_attempted;
  d["error_test_failures"] = st.error_test_failures;
  d["realizations"] = st.realizations;
  d["output_frames"] = st.output_frames;
  d["interrupted"] = st.interrupted;
  py::dict w;
  w["solves"] = st.wrap.solves;
  w["failures"] = st.wrap.failures;
  w["newton_iterations"] = st.wrap.newton_iterations;
  w["accepted"] = st.wrap.accepted;
  w["accepted_unconverged"] = st.wrap.accepted_unconverged;
  w["lift_offs"] = st.wrap.lift_offs;
  w["touch_downs"] = st.wrap.touch_downs;
  w["seconds"] = st.wrap.seconds;
  d["wrap"] = w;
  d["files"] = std::vector<std::string>{"states.sto", "cables.sto", "paths.json", "summary.json"};
  return d;
}

// `sinew simulate --model M --controls C ...` (apps/cmd_simulate.cpp runModel).
py::dict simulateModel(const py::object& model_obj, const py::object& controls_obj, const py::object& initial_obj,
                       double start, const py::object& end_obj, const std::string& tendon, bool activations,
                       bool so_force_model, bool so_passive, bool fiber_lengths_from_states,
                       const py::object& reserve_forces_obj, const py::object& reserves_obj,
                       const py::object& accuracy_obj, const py::object& out_obj) {
  const std::string model_file = pathArg(model_obj, "model");
  const std::string controls_file = pathArg(controls_obj, "controls");
  const std::optional<std::string> initial_file = optionalPathArg(initial_obj, "initial_states");
  const std::optional<std::string> reserve_forces = optionalPathArg(reserve_forces_obj, "reserve_forces");
  const std::optional<std::string> reserves_file = optionalPathArg(reserves_obj, "reserves");
  const std::optional<std::string> out = optionalPathArg(out_obj, "out");
  const double end = end_obj.is_none() ? start + 1.0 : end_obj.cast<double>();
  if (!(end > start)) throw ArgumentError("end: expected a time after start [s]");
  if (!tendon.empty() && tendon != "rigid" && tendon != "elastic")
    throw engine::InputError("tendon: expected rigid or elastic, got '" + tendon + "'");
  if (reserve_forces.has_value() != reserves_file.has_value())
    throw engine::InputError("reserve_forces and reserves go together (the forces table and the actuators)");
  const double accuracy = accuracy_obj.is_none() ? 0.0 : accuracy_obj.cast<double>();

  forward::MuscleForwardResult r;
  int nc = 0, nm = 0;
  {
    SigintGuard stop(&onSimulateSigint);
    py::gil_scoped_release nogil;
    forward::clearSimulationStop();
    const models::Model model = models::readOsim(model_file);
    engine::Engine eng(model);
    nc = eng.numCoordinates();
    nm = eng.numMuscles();
    const forward::MuscleSignals controls = forward::MuscleSignals::fromFile(controls_file, eng.muscleNames());
    forward::MuscleForwardOptions opt;
    opt.start_time = start;
    opt.end_time = end;
    opt.activation_dynamics = !activations;
    opt.so_force_model = so_force_model;
    opt.tendon = tendon == "rigid"     ? forward::TendonModel::Rigid
                 : tendon == "elastic" ? forward::TendonModel::Elastic
                                       : forward::TendonModel::AsModel;
    opt.so_passive = so_passive;
    if (accuracy > 0) opt.accuracy = accuracy;
    if (reserve_forces)
      opt.generalized_forces = forward::reserveForcesFromStorage(eng, models::readStorage(*reserve_forces),
                                                                models::readActuators(*reserves_file, model));
    Eigen::VectorXd q(nc), u = Eigen::VectorXd::Zero(nc), a(nm);
    for (int j = 0; j < nc; ++j) q[j] = eng.assembly().coordinates()[std::size_t(j)].default_value;
    for (int i = 0; i < nm; ++i) a[i] = model.muscles[std::size_t(i)].params.default_activation;
    if (initial_file)
      forward::initialStateFromStorage(eng, models::readStorage(*initial_file), start, q, u, a,
                                      fiber_lengths_from_states ? &opt.initial_fiber_lengths : nullptr);
    if (activations) a = controls.at(start);
    r = forward::simulateMuscleDriven(eng, controls, q, u, a, opt);
    if (out) {
      std::error_code ec;
      std::filesystem::create_directories(*out, ec);
      if (ec) throw engine::InputError(*out + ": cannot create the output directory: " + ec.message());
      models::writeStorage(r.states, (std::filesystem::path(*out) / "states.sto").string());
    }
  }
  py::dict d;
  d["states"] = storageTuple(r.states);
  d["out"] = out ? py::cast(*out) : py::none();
  d["coordinates"] = nc;
  d["muscles"] = nm;
  d["elastic_muscles"] = r.elastic_muscles;
  d["steps"] = r.steps;
  d["rejected"] = r.rejected;
  d["evaluations"] = r.evaluations;
  d["wall_seconds"] = r.wall_seconds;
  d["paths_seconds"] = r.paths_seconds;
  d["work"] = r.work;
  d["energy_change"] = r.energy_change;
  d["fiber_work"] = r.fiber_work;
  d["tendon_energy_change"] = r.tendon_energy_change;
  d["interrupted"] = r.interrupted;
  d["end_time"] = r.end_time;
  return d;
}

// ---------------------------------------------------------------------------
// run_tool
// ---------------------------------------------------------------------------

// `sinew run-tool SETUP [--out DIR]` (apps/cmd_run_tool.cpp); the notes it prints are returned.
py::dict runTool(const py::object& setup_obj, const py::object& out_obj) {
  const std::string setup_file = pathArg(setup_obj, "run_tool(setup)");
  const std::optional<std::string> out = optionalPathArg(out_obj, "out");
  std::vector<std::string> notes;
  tools::RunToolResult r;
  {
    py::gil_scoped_release nogil;
    const tools::ToolSetup setup = tools::readSetup(setup_file);
    tools::RunToolOptions opt;
    opt.results_directory = out;
    std::lock_guard<std::mutex> lock(pipelineMutex());
    r = tools::runTool(setup, opt, [&notes](const std::string& n) { notes.push_back(n); });
  }
  py::dict d;
  d["results_directory"] = r.results_directory;
  d["files"] = r.files;
  d["frames"] = r.frames;
  d["so_failed_frames"] = r.so_failed_frames;
  d["path_failed_frames"] = r.path_failed_frames;
  d["notes"] = notes;
  return d;
}

// ---------------------------------------------------------------------------
// batch
// ---------------------------------------------------------------------------

const char* statusName(batch::TrialResult::Status s) {
  switch (s) {
    case batch::TrialResult::Status::Ok: return "ok";
    case batch::TrialResult::Status::Failed: return "failed";
    case batch::TrialResult::Status::Skipped: return "skipped";
  }
  return "?";
}

py::dict runBatch(const py::object& manifest, const py::object& model, const py::object& motions,
                  const py::object& reserves, const py::object& start, const py::object& end,
                  const py::object& lowpass, const std::string& criterion, double exponent, const py::object& out,
                  int jobs, bool force, bool in_process, bool report) {
  const std::optional<std::string> manifest_file = optionalPathArg(manifest, "manifest");
  const std::string out_dir = pathArg(out, "out");
  if (manifest_file.has_value() == !(model.is_none() || motions.is_none()))
    throw ArgumentError("give either manifest= or both model= and motions= (a list of motion files)");
  if (jobs < 1) throw ArgumentError("jobs: expected >= 1");
  std::vector<batch::BatchTrial> trials;
  if (manifest_file) {
    trials = batch::readManifest(*manifest_file);
  } else {
    batch::BatchTrial o;
    o.reserves = optionalPathArg(reserves, "reserves").value_or("");
    if (!start.is_none()) o.start = start.cast<double>();
    if (!end.is_none()) o.end = end.cast<double>();
    if (lowpass.is_none()) o.lowpass_hz.reset();
    else if (!(lowpass.cast<double>() > 0)) throw ArgumentError("lowpass: expected a cutoff in Hz (> 0) or None");
    else o.lowpass_hz = lowpass.cast<double>();
    if (criterion != "physiological" && criterion != "nonphysiological")
      throw ArgumentError("criterion: expected 'physiological' or 'nonphysiological', got '" + criterion + "'");
    o.physiological = criterion == "physiological";
    if (!(exponent >= 1)) throw ArgumentError("exponent: expected p >= 1");
    o.exponent = exponent;
    std::vector<std::string> files;
    if (py::isinstance<py::str>(motions)) throw ArgumentError("motions: expected a list of motion files (use glob.glob)");
    for (const auto& f : motions) files.push_back(pathArg(f, "motions[]"));
    if (files.empty()) throw ArgumentError("motions: expected at least one motion file");
    trials = batch::trialsFromMotions(pathArg(model, "model"), files, o);
  }
  batch::BatchOptions opt;
  opt.out_dir = out_dir;
  opt.jobs = jobs;
  opt.force = force;
  opt.in_process = in_process;
  opt.report = report;
  g_batch_stop = 0;
  opt.stop = &g_batch_stop;
  batch::BatchSummary s;
  {
    SigintGuard stop(&onBatchSigint);
    py::gil_scoped_release nogil;
    std::unique_lock<std::mutex> lock(pipelineMutex(), std::defer_lock);
    if (in_process) lock.lock();  // trials run here, through Ipopt (see pipelineMutex)
    s = batch::runBatch(trials, opt);
  }
  py::list rows;
  for (const auto& t : s.trials) {
    py::dict r;
    r["trial"] = t.trial.id;
    r["status"] = t.status == batch::TrialResult::Status::Ok && (t.so_failures || t.path_failures)
                      ? "solver-failures"  // as the CLI's summary files
                      : statusName(t.status);
    r["error"] = t.error;
    r["frames"] = t.frames;
    r["so_failures"] = t.so_failures;
    r["path_failures"] = t.path_failures;
    r["wall_s"] = t.wall_s;
    r["out"] = (std::filesystem::path(out_dir) / t.trial.id).string();
    rows.append(r);
  }
  py::dict d;
  d["trials"] = rows;
  d["failed"] = s.failed;
  d["skipped"] = s.skipped;
  d["solver_failures"] = s.solverFailures();
  d["wall_s"] = s.wall_s;
  d["interrupted"] = s.interrupted;
  d["out"] = out_dir;
  return d;
}

}  // namespace

void bindTools(py::module_& m) {
  m.def("wrap", &wrap, py::arg("scene"),
        R"doc(Solve one NGV wrapping scene (Scholz et al. 2015), as `sinew wrap --json`.

scene: a dict in the `sinew wrap` JSON schema (docs/wrapping_surfaces.md):
  {"origin": [x, y, z], "insertion": [x, y, z], "obstacles": [{"shape":
  "cylinder", "radius": r, "position": [..], ...}, ...]}  (metres, radians),
  or the path of such a JSON file.
Returns the `sinew wrap --json` dict: status, iterations, path_error,
length [m], length_dot [m/s], message, obstacles [{in_contact,
geodesic_length [m], P, Q [m, in ground]}].
Raises sinew.Error naming the JSON field for a bad scene.)doc");
  m.def("_simulate_scene", &simulateScene, py::arg("scene"), py::arg("out"), py::arg("end"), py::arg("accuracy"),
        py::arg("integrator"), "Scene simulation (internal: see sinew.simulate).");
  m.def("_simulate_model", &simulateModel, py::arg("model"), py::arg("controls"), py::arg("initial_states"),
        py::arg("start"), py::arg("end"), py::arg("tendon"), py::arg("activations"), py::arg("so_force_model"),
        py::arg("so_passive"), py::arg("fiber_lengths_from_states"), py::arg("reserve_forces"), py::arg("reserves"),
        py::arg("accuracy"), py::arg("out"), "Muscle-driven simulation (internal: see sinew.simulate).");
  m.def("run_tool", &runTool, py::arg("setup"), py::arg("out") = py::none(),
        R"doc(Run an OpenSim tool setup file, as `sinew run-tool SETUP.xml [--out DIR]` (docs/run_tool.md).

setup: InverseDynamicsTool or AnalyzeTool (StaticOptimization, JointReaction,
MuscleAnalysis, InverseDynamics) .xml; its paths resolve against its folder.
out: results folder (default: the setup's results_directory). Writes OpenSim's
result files, named as OpenSim names them. Returns a dict: results_directory,
files (names written), frames, so_failed_frames, path_failed_frames, notes
(what is used and what is ignored, the lines the CLI prints). Raises
sinew.Error naming the setup, line and property on bad input (nothing written).)doc");
  m.def("_read_storage",
        [](const py::object& path) {
          const std::string p = pathArg(path, "read_table(path)");
          models::Storage s;
          {
            py::gil_scoped_release nogil;
            s = models::readStorage(p);
          }
          return py::make_tuple(storageTuple(s), s.in_degrees ? py::cast(*s.in_degrees) : py::none());
        },
        py::arg("path"), "Read a .sto/.mot table (internal: see sinew.read_table).");
  m.def("_batch", &runBatch, py::arg("manifest"), py::arg("model"), py::arg("motions"), py::arg("reserves"),
        py::arg("start"), py::arg("end"), py::arg("lowpass"), py::arg("criterion"), py::arg("exponent"),
        py::arg("out"), py::arg("jobs"), py::arg("force"), py::arg("in_process"), py::arg("report"),
        "Batch of id trials (internal: see sinew.batch).");
}

}  // namespace sinew::python
