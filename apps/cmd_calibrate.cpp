// `sinew calibrate`: the command layer of muscle-path calibration from moment
// arms (Chen et al., IEEE TBME 2025). Defines and parses the options, checks
// their usage, then calls the library functions of calibration/tool/:
// --make-targets and the obstacle-set method in calibrate_command.hpp, the NGV
// method in calibrate_ngv.hpp.
#include <CLI/CLI.hpp>

#include <sinew/models/model.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "calibrate_command.hpp"
#include "calibrate_io.hpp"
#include "calibrate_ngv.hpp"
#include "cli_common.hpp"
#include "command.hpp"

namespace {

namespace fs = std::filesystem;
namespace tool = sinew::calibration::tool;

// Every option of the command; the obstacle-set method's own in `o`, defaults as
// shown by --help.
struct CalibrateArgs {
  tool::CalibrateCommandOptions o;
  std::string method = "obstacle-set", make_targets;
  bool ngv_include_initial = false;
};

void addOptions(CLI::App& app, CalibrateArgs& a) {
  app.add_option("model,--model", a.o.model_file, "OpenSim model (.osim), positional or --model")->required();
  app.add_option("--muscle", a.o.muscles, "muscle name, comma list or 'all'")->capture_default_str();
  app.add_option("--motion", a.o.motion_file, "configurations (.mot/.sto), one row per target");
  app.add_option("--moment-arms", a.o.arm_files, "MuscleAnalysis MomentArm_<coord>.sto files (one per coordinate)");
  app.add_option("--structure", a.o.structure, "original|modified|single-cylinder|double-cylinder")
      ->capture_default_str();
  app.add_option("--method", a.method, "obstacle-set|ngv")->check(CLI::IsMember({"obstacle-set", "ngv"}));
  app.add_flag("--include-initial", a.ngv_include_initial, "--method ngv: also start at the model's own parameters");
  app.add_option("--idle-obstacles", a.o.idle_obstacles,
                 "original structure: wrap objects the model's path touches at no calibration configuration "
                 "(engine): drop (not calibrated, and left out of the muscle's written path: the calibrated path was "
                 "fitted without it) or keep")
      ->check(CLI::IsMember({"drop", "keep"}))
      ->capture_default_str();
  app.add_option("--noise", a.o.noise, "REL,ABS_MM: uniform target noise, e.g. 0.2,2 (Chen2025: +-20 % + +-2 mm)");
  app.add_option("--starts", a.o.starts, "initial points per muscle (0: 14 dim(p))")->capture_default_str();
  app.add_option("--jobs", a.o.jobs, "parallel threads")->capture_default_str();
  app.add_option("--inside-anchors", a.o.inside_anchors,
                 "anchor inside a cylinder: unwrap (no wrap on that segment, as OpenSim and the engine; fit, "
                 "ranking and validation), push (Chen2025 Eqs. 5-7: onto the surface) or keep-out (unwrap, and the "
                 "fit adds a penalty on anchors closer than --anchor-clearance to a cylinder's axis + R)")
      ->check(CLI::IsMember({"push", "unwrap", "keep-out"}))
      ->capture_default_str();
  app.add_option("--anchor-clearance", a.o.clearance_mm,
                 "--inside-anchors keep-out: clearance c [mm]; residual w max(0, R + c - rho) per anchor, cylinder "
                 "and calibration configuration")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--clearance-weight", a.o.clearance_weight, "--inside-anchors keep-out: weight w of that residual")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--stall-batches", a.o.stall_batches,
                 "stage 3 stops after this many batches of starts without a 1 % gain (ours; 0: run until "
                 "J/(N m) < 100k, Chen2025)")
      ->capture_default_str();
  app.add_option("--threshold", a.o.threshold, "k: early exit when J/(N m) < k [mm^2]")->capture_default_str();
  app.add_option("--algorithm", a.o.algorithm, "dogleg|lm")->check(CLI::IsMember({"dogleg", "lm"}));
  app.add_option("--gradient", a.o.gradient, "analytic|numeric")->check(CLI::IsMember({"analytic", "numeric"}));
  app.add_option("--compare-gradients", a.o.compare,
                 "also run K starts per muscle with analytic and numeric Jacobians, LM and dogleg (Figs. 2-4)");
  app.add_option("--validate", a.o.validate, "held-out motion followed by its moment-arm files");
  app.add_option("--seed", a.o.seed, "random seed (initial points, noise, targets)")->capture_default_str();
  app.add_option("--make-targets", a.make_targets,
                 "N[,M]: write N calibration and M validation configurations with the engine's moment arms of "
                 "--model to --out, then exit");
  app.add_option("--out", a.o.out_dir, "output directory")->capture_default_str()->check(sinew::app::checkOutputPath);
}

// --make-targets N[,M] (M defaults to 25).
int makeTargets(const sinew::models::Model& model, const CalibrateArgs& a) {
  const auto nm = tool::split(a.make_targets, ',');
  const int n = std::stoi(nm.at(0)), m = nm.size() > 1 ? std::stoi(nm[1]) : 25;
  return tool::runMakeTargetsCommand(model, n, m, a.o.seed, a.o.out_dir);
}

int calibrateNgv(const sinew::models::Model& model, const CalibrateArgs& a) {
  const tool::CalibrateCommandOptions& o = a.o;
  return tool::runNgvCommand({o.model_file, o.motion_file, o.arm_files, o.validate, o.muscles, o.structure, o.noise,
                              o.starts, o.jobs, o.compare, o.threshold, o.algorithm, o.gradient, o.seed,
                              a.ngv_include_initial, o.out_dir},
                             model);
}

// The obstacle-set method; throws UsageError on missing targets or a bad --noise.
int calibrateObstacleSet(const sinew::models::Model& model, CalibrateArgs& a) {
  tool::CalibrateCommandOptions& o = a.o;
  if (o.motion_file.empty() || o.arm_files.empty())
    throw sinew::app::UsageError("--motion and --moment-arms are required");
  if (!o.noise.empty()) {
    const auto v = tool::split(o.noise, ',');
    if (v.size() != 2) throw sinew::app::UsageError("--noise: expected REL,ABS_MM (e.g. 0.2,2), got '" + o.noise + "'");
    o.noise_rel = std::stod(v[0]);
    o.noise_abs_mm = std::stod(v[1]);
  }
  return tool::runCalibrateCommand(o, model);
}

int run(int argc, char** argv) {
  CLI::App app("Muscle-path calibration from moment arms (Chen et al. 2025): smoothed obstacle-set paths, exact "
               "Jacobian, Ceres LM / dogleg, multi-start, validation (Eq. 17). Outputs in --out: "
               "<model>_calibrated.osim, calibration.json, summary.md, cost_history.csv.",
               argv[0]);
  CalibrateArgs a;
  addOptions(app, a);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sinew::app::parseFailure(app, e);
  }
  const sinew::models::Model model = sinew::models::readOsim(a.o.model_file);
  fs::create_directories(a.o.out_dir);
  if (!a.make_targets.empty()) return makeTargets(model, a);
  if (a.method == "ngv") return calibrateNgv(model, a);  // calibration/tool/calibrate_ngv.cpp
  return calibrateObstacleSet(model, a);
}

const bool registered =
    sinew::app::registerCommand({"calibrate", "muscle-path calibration from moment arms (Chen 2025, Ceres)", &run});

}  // namespace
