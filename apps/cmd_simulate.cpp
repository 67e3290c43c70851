// `sinew simulate SCENE.json --out DIR`: forward simulation of a force-driven
// wrapping scene (schema in docs/simulate.md).
#include <sinew/engine/errors.hpp>
#include <sinew/forward/simulate.hpp>
#include <sinew/forward/simulate_muscles.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/output_lock.hpp>
#include <sinew/models/result_set.hpp>
#include <sinew/models/storage.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli_common.hpp"
#include "command.hpp"
#include <sinew/forward/wrap_scene.hpp>

namespace {

// SIGINT / SIGTERM ask the integrator loop to stop after its current step; the
// outputs are then written (atomically) with the frames up to the stop, and the
// command exits with 128 + signal.
extern "C" void onStopSignal(int sig) { sinew::forward::requestSimulationStop(sig); }

struct StopSignals {
  struct sigaction old_int{}, old_term{};
  StopSignals() {
    sinew::forward::clearSimulationStop();
    struct sigaction sa {};
    sa.sa_handler = &onStopSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int);
    sigaction(SIGTERM, &sa, &old_term);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
  // Exit status and message when the run was interrupted.
  static int report(double t_reached, const std::string& out) {
    const int sig = sinew::forward::simulationStopRequest();
    std::fprintf(stderr, "sinew simulate: interrupted by %s at t = %.6g s: %s holds the complete frames up to "
                 "the stop (summary.json: \"interrupted\": true)\n",
                 sig == SIGTERM ? "SIGTERM" : "SIGINT", t_reached, out.c_str());
    return 128 + (sig > 0 ? sig : SIGINT);
  }
};

// `sinew simulate --model M.osim --controls C.sto|C.xml ...`: muscle-driven forward dynamics.
int runModel(const std::string& model_file, const std::string& controls_file, const std::string& initial_file,
             double start, double end, const std::string& tendon, bool activations, bool so_model,
             bool so_passive, bool fiber_from_states, const std::string& reserve_forces,
             const std::string& reserves_file,
             double accuracy, const std::string& out) {
  using namespace sinew;
  if (!tendon.empty() && tendon != "rigid" && tendon != "elastic")
    throw engine::InputError("--tendon: expected rigid or elastic, got '" + tendon + "'");
  const models::Model model = models::readOsim(model_file);
  engine::Engine eng(model);
  const forward::MuscleSignals controls = forward::MuscleSignals::fromFile(controls_file, eng.muscleNames());
  forward::MuscleForwardOptions opt;
  opt.start_time = start;
  opt.end_time = end;
  opt.activation_dynamics = !activations;
  opt.so_force_model = so_model;
  opt.tendon = tendon == "rigid" ? forward::TendonModel::Rigid
               : tendon == "elastic" ? forward::TendonModel::Elastic : forward::TendonModel::AsModel;
  opt.so_passive = so_passive;
  if (accuracy > 0) opt.accuracy = accuracy;
  if (reserve_forces.empty() != reserves_file.empty())
    throw engine::InputError("--reserve-forces and --reserves go together (the forces table and the actuators)");
  if (!reserve_forces.empty())
    opt.generalized_forces = forward::reserveForcesFromStorage(eng, models::readStorage(reserve_forces),
                                                              models::readActuators(reserves_file, model));
  Eigen::VectorXd q(eng.numCoordinates()), u = Eigen::VectorXd::Zero(eng.numCoordinates());
  Eigen::VectorXd a(eng.numMuscles());
  for (int j = 0; j < eng.numCoordinates(); ++j) q[j] = eng.assembly().coordinates()[std::size_t(j)].default_value;
  for (int i = 0; i < eng.numMuscles(); ++i) a[i] = model.muscles[std::size_t(i)].params.default_activation;
  // Fibre lengths of the states file only on request: by default elastic tendons
  // start at tendon-fibre equilibrium (OpenSim solve_for_equilibrium_for_auxiliary_states;
  // arm26_InitialStates.sto holds the optimal fibre lengths, far from equilibrium).
  if (!initial_file.empty())
    forward::initialStateFromStorage(eng, models::readStorage(initial_file), start, q, u, a,
                                    fiber_from_states ? &opt.initial_fiber_lengths : nullptr);
  if (!initial_file.empty())
    std::printf("initial      %s: q, u, activations; fibre lengths %s\n", initial_file.c_str(),
                fiber_from_states ? "from the file, as they are (--fiber-lengths-from-states; OpenSim "
                                    "solve_for_equilibrium_for_auxiliary_states = false)"
                                  : "at tendon-fibre equilibrium (default; --fiber-lengths-from-states keeps the file's)");
  if (activations) a = controls.at(start);
  const forward::MuscleForwardResult r = forward::simulateMuscleDriven(eng, controls, q, u, a, opt);
  {
    // states.sto and summary.json land together or not at all (issue 24).
    namespace fs = std::filesystem;
    models::StagedFiles set(out);
    models::writeStorage(r.states, set.path("states.sto"));
    const nlohmann::json summary = {
        {"kind", "model"},
        {"model", fs::absolute(model_file).lexically_normal().string()},
        {"controls", fs::absolute(controls_file).lexically_normal().string()},
        {"initial_states", initial_file.empty() ? "" : fs::absolute(initial_file).lexically_normal().string()},
        {"controls_are_activations", activations},
        {"fiber_lengths_from_states", fiber_from_states},
        {"start_time", start},
        {"end_time", r.end_time},
        {"interrupted", r.interrupted},
        {"muscles", eng.numMuscles()},
        {"elastic_tendons", r.elastic_muscles},
        {"integrator", "Dormand-Prince 5(4)"},
        {"steps_accepted", r.steps},
        {"steps_rejected", r.rejected},
        {"evaluations", r.evaluations},
        {"wall_seconds", r.wall_seconds},
        {"muscle_work_J", r.work},
        {"energy_change_J", r.energy_change},
        {"files", {"states.sto", "summary.json"}}};
    set.addText("summary.json", summary.dump(2) + "\n");
    set.commit();
  }
  std::printf("model        %s (%d coordinates, %d muscles, %d with elastic tendons)\n", model_file.c_str(),
              eng.numCoordinates(), eng.numMuscles(), r.elastic_muscles);
  std::printf("simulated    %.6g s in %.3f s wall: real-time factor %.3g\n", end - start, r.wall_seconds,
              r.wall_seconds > 0 ? (end - start) / r.wall_seconds : 0.0);
  std::printf("steps        %d accepted, %d rejected, %d evaluations (Dormand-Prince 5(4))\n", r.steps, r.rejected,
              r.evaluations);
  std::printf("energy       muscle work %.6g J, change of kinetic+gravity energy %.6g J\n", r.work, r.energy_change);
  std::printf("             fibre work %.6g J = energy change + tendon energy change %.6g J\n", r.fiber_work,
              r.energy_change + r.tendon_energy_change);
  std::printf("output       %s/{states.sto, summary.json}\n", out.c_str());
  if (r.interrupted) return StopSignals::report(r.end_time, out);
  return 0;
}

int run(int argc, char** argv) {
  // First, so that a signal during model/scene set-up (seconds under sanitizers)
  // still ends in a clean stop with complete outputs rather than the default death.
  StopSignals stop;
  CLI::App app{"Forward simulation of a wrapping scene (JSON): point masses, fixed and prescribed bodies,\n"
               "elastic cables wrapping over NGV surfaces; writes states.sto, cables.sto, paths.json and\n"
               "summary.json into --out. With --model/--controls, a muscle-driven run of an .osim model;\n"
               "writes states.sto and summary.json.",
               "sinew simulate"};
  std::string scene, out = "sinew_simulate_results";
  double end_time = -1, accuracy = -1;
  std::string integrator;
  std::string model, controls, initial, tendon;
  double start = 0;
  bool activations = false, so_model = false, so_passive = false, fiber_from_states = false;
  std::string reserve_forces, reserves;
  app.add_option("scene,--scene", scene, "scene JSON file (or an .osim model: the same as --model)");
  app.add_option("--model", model, "muscle-driven run: .osim model");
  app.add_option("--controls", controls, "excitations: .sto (one column per muscle) or OpenSim ControlSet .xml");
  app.add_option("--initial-states", initial, "initial q, u, activations (.sto; InitialStates or a motion)");
  app.add_option("--start", start, "start time [s] (model run)");
  app.add_option("--tendon", tendon, "rigid|elastic (default: as the model's ignore_tendon_compliance)");
  app.add_flag("--activations", activations, "treat the controls as activations (no activation dynamics)");
  app.add_flag("--so-force-model", so_model,
               "muscle force as static optimization assumes it: a*F(a=1) + passive, a unclamped");
  app.add_flag("--fiber-lengths-from-states", fiber_from_states,
               "elastic tendons: start from the --initial-states fibre lengths (default: equilibrium)");
  app.add_flag("--so-passive", so_passive, "with --so-force-model: add the passive fibre force (sinew id --passive on)");
  app.add_option("--reserve-forces", reserve_forces,
                 "apply reserve actuator forces from a static-optimization force table (sinew id output)");
  app.add_option("--reserves", reserves, "reserve CoordinateActuators .xml naming the --reserve-forces columns");
  app.add_option("--out", out, "output directory")->capture_default_str()->check(sinew::app::checkOutputPath);
  app.add_option("--end", end_time, "override the scene's end time [s]");
  app.add_option("--accuracy", accuracy, "override the integrator accuracy");
  app.add_option("--integrator", integrator, "override the integrator: rkm, rkf, rk3, verlet");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sinew::app::parseFailure(app, e);
  }
  // The model positionally too, as every command takes it (issue 23).
  if (model.empty() && scene.size() > 5 && scene.compare(scene.size() - 5, 5, ".osim") == 0) std::swap(model, scene);
  // One writer per output folder (issue 24).
  const std::string& out_dir = out;
  const sinew::models::OutputDirLock lock(out_dir);
  if (lock.notice()) std::fprintf(stderr, "notice: %s\n", lock.notice()->c_str());
  if (!model.empty()) {
    if (controls.empty()) throw sinew::engine::InputError("--model needs --controls");
    return runModel(model, controls, initial, start, end_time > 0 ? end_time : start + 1.0, tendon, activations,
                    so_model, so_passive, fiber_from_states, reserve_forces, reserves, accuracy,
                    out_dir);
  }
  if (scene.empty()) throw sinew::forward::SceneError("give a scene JSON file or --model/--controls");
  sinew::forward::SimSceneSpec spec = sinew::forward::readSimSceneFile(scene, &sinew::forward::makeWrapShape);
  if (end_time > 0) {
    if (!(end_time > spec.start_time)) throw sinew::forward::SceneError("--end must be after the start time");
    spec.end_time = end_time;
  }
  if (accuracy > 0) spec.integrator.accuracy = accuracy;
  if (!integrator.empty()) spec.integrator.type = integrator;
  if (!integrator.empty() && integrator != "rkm" && integrator != "rkf" && integrator != "rk3" && integrator != "verlet")
    throw sinew::forward::SceneError("--integrator: unknown integrator '" + integrator + "' (rkm, rkf, rk3, verlet)");

  sinew::forward::SceneSystem sys(spec);
  const sinew::forward::SimRunStats st = sinew::forward::runSceneToFiles(sys, out);
  std::printf("scene        %s\n", scene.c_str());
  std::printf("integrator   %s, accuracy %.1e\n", spec.integrator.type.c_str(), spec.integrator.accuracy);
  std::printf("simulated    %.6g s in %.3f s wall: real-time factor %.3g\n", st.sim_time, st.wall_seconds,
              st.realTimeFactor());
  std::printf("steps        %d taken, %d attempted, %d rejected (error test), %d realizations\n", st.steps_taken,
              st.steps_attempted, st.error_test_failures, st.realizations);
  std::printf("wrapping     %ld solves: %ld converged, %ld unconverged; %ld Newton iterations, %.3f s (%.1f%% of wall)\n",
              st.wrap.solves, st.wrap.solves - st.wrap.failures, st.wrap.failures, st.wrap.newton_iterations,
              st.wrap.seconds, st.wall_seconds > 0 ? 100 * st.wrap.seconds / st.wall_seconds : 0.0);
  std::printf("accepted     %ld paths at accepted states, %ld unconverged; %ld lift-offs, %ld touch-downs\n",
              st.wrap.accepted, st.wrap.accepted_unconverged, st.wrap.lift_offs, st.wrap.touch_downs);
  std::printf("output       %d frames -> %s/{states.sto, cables.sto, paths.json, summary.json}\n", st.output_frames,
              out.c_str());
  if (st.interrupted) return StopSignals::report(spec.start_time + st.sim_time, out);
  return 0;
}

const bool registered = sinew::app::registerCommand(
    {"simulate", "forward simulation of a wrapping scene (JSON) with elastic cables", &run});

}  // namespace
