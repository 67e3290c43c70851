// `sinew reactions`: joint reaction loads (OpenSim JointReaction semantics) from
// given kinematics (states or motion) and actuator forces (e.g. SO output).
#include <CLI/CLI.hpp>

#include <sinew/engine/errors.hpp>
#include <sinew/engine/reactions_tool.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/storage.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <optional>
#include <stdexcept>

#include "cli_common.hpp"
#include "command.hpp"

namespace {

using sinew::app::parseLowpass;

namespace fs = std::filesystem;

int run(int argc, char** argv) {
  CLI::App app("Joint reaction loads (OpenSim JointReaction semantics): q, u from --states as they are or from "
               "--motion (quintic spline derivative); accelerations from forward dynamics with gravity plus the "
               "--forces actuator forces (muscle columns -> path tensions, reserve / coordinate columns -> "
               "generalized forces); without --forces, as OpenSim's JointReaction without forces_file, the muscles' "
               "tendon forces at the model's default fibre lengths (or the --states file's). Writes <out>/JointReaction_ReactionLoads.sto, one row per input row.",
               argv[0]);
  std::string model_file, states_file, motion_file, forces_file, reserves_file, in_degrees;
  std::string joints = "all", on = "child", in = "ground", lowpass = "6", out_dir = "sinew_reactions_results";
  app.add_option("model,--model", model_file, "OpenSim model (.osim), positional or --model")->required();
  auto* st = app.add_option("--states", states_file, "states (.sto): coordinate values and speeds");
  auto* mo = app.add_option("--motion", motion_file, "coordinates (.mot/.sto)");
  st->excludes(mo);
  mo->excludes(st);
  app.add_option("--forces", forces_file, "actuator forces (.sto), e.g. <model>_StaticOptimization_force.sto");
  bool zero_muscles = false;
  app.add_flag("--zero-muscle-forces", zero_muscles,
               "without --forces: no muscle force at all (gravity and external loads only) instead of OpenSim's "
               "default-state muscle forces");
  app.add_option("--reserves", reserves_file, "extra CoordinateActuators naming --forces columns (.xml)");
  app.add_option("--joints", joints, "all or j1,j2,...")->capture_default_str();
  app.add_option("--on", on, "child|parent[,...]")->capture_default_str();
  app.add_option("--in", in, "ground|child|parent[,...]")->capture_default_str();
  app.add_option("--lowpass", lowpass, "motion low-pass cutoff [Hz] or 'none' (default 6, as sinew id)")
      ->capture_default_str();
  app.add_option("--in-degrees", in_degrees, "yes|no: override the motion's angle unit")
      ->check(CLI::IsMember({"yes", "no"}));
  app.add_option("--out", out_dir, "output directory")->capture_default_str()->check(sinew::app::checkOutputPath);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sinew::app::parseFailure(app, e);
  }
  if (states_file.empty() && motion_file.empty()) throw sinew::app::UsageError("one of --states or --motion is required");
  if (!forces_file.empty() && zero_muscles)
    throw sinew::app::UsageError("--zero-muscle-forces applies without --forces only");
  if (!states_file.empty() && app.count("--lowpass") && lowpass != "none")
    throw sinew::app::UsageError("--lowpass applies to --motion only (states are used as they are)");

  const sinew::models::Model model = sinew::models::readOsim(model_file);
  sinew::engine::Engine engine(model);
  const auto reactions = sinew::engine::resolveReactions(
      engine, sinew::engine::parseReactionRequests(engine, joints, on, in));
  std::vector<sinew::models::CoordinateActuator> extra;
  if (!reserves_file.empty()) extra = sinew::models::readActuators(reserves_file, model);

  sinew::engine::FrameKinematics kin;
  if (!states_file.empty()) {
    kin = sinew::engine::kinematicsFromStates(engine, sinew::models::readStorage(states_file));
  } else {
    const sinew::models::Motion m = sinew::models::readMotion(
        motion_file, in_degrees.empty() ? std::nullopt : std::optional<bool>(in_degrees == "yes"));
    const auto& motion = m.table;
    const bool degrees = m.in_degrees;
    if (m.notice) std::printf("notice: %s\n", m.notice->c_str());
    const auto lp = parseLowpass(lowpass);
    std::printf("low-pass: %s%s\n", lp ? (std::to_string(*lp) + " Hz").c_str() : "none",
                app.count("--lowpass") ? "" : " (default, as sinew id; --lowpass none for the raw motion)");
    kin = sinew::engine::kinematicsFromMotion(engine, motion, degrees, lp);
  }
  sinew::engine::ActuatorForces forces;
  const auto source = zero_muscles ? sinew::engine::MuscleForces::Zero : sinew::engine::MuscleForces::States;
  std::string forces_used = "--forces " + forces_file;
  if (!forces_file.empty()) {
    forces = sinew::engine::ActuatorForces(engine, sinew::models::readStorage(forces_file), extra);
  } else if (zero_muscles) {
    forces_used = "no --forces, --zero-muscle-forces: gravity only, no muscle or actuator force";
  } else {
    forces_used = std::string("no --forces: muscle forces = the tendon forces at the ") +
                  (kin.fiber_length.empty() ? "model's default fibre lengths (default_fiber_length)"
                                            : "--states file's fibre lengths (default where a column is missing)") +
                  ", actuators zero (OpenSim JointReaction without forces_file; --zero-muscle-forces for none)";
    for (const auto& m : sinew::engine::musclesWithoutStateForce(model))
      std::printf("warning: no state force for %s: zero force used\n", m.c_str());
  }
  std::printf("forces: %s\n", forces_used.c_str());

  const auto r = sinew::engine::runReactions(engine, kin, forces, reactions, source);
  const fs::path out = out_dir.empty() ? fs::path(".") : fs::path(out_dir);
  const bool out_existed = fs::exists(out);
  fs::create_directories(out);
  const std::string path = (out / "JointReaction_ReactionLoads.sto").string();
  try {
    sinew::models::writeStorage(r.reactions, path);  // atomic: temp file, then rename
  } catch (...) {
    std::error_code ec;
    if (!out_existed) fs::remove(out, ec);  // a failed write leaves no empty directory behind (only if empty)
    throw;
  }
  std::printf("sinew reactions: %zu frame(s), %zu reaction(s) -> %s\n", r.reactions.rows(), reactions.size(),
              path.c_str());
  return 0;
}

const bool registered = sinew::app::registerCommand(
    {"reactions", "joint reaction loads from kinematics and actuator forces (OpenSim JointReaction)", &run});

}  // namespace
