// `sinew calibrate`: muscle-path calibration from moment arms (Chen et al., IEEE
// TBME 2025): smoothed obstacle-set paths, exact Jacobian, Ceres, multi-start,
// validation with the non-smooth method (Eq. 17) and with the engine on the
// written .osim.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <sinew/calibration/calibrate.hpp>
#include <sinew/calibration/osim_output.hpp>
#include <sinew/engine/engine.hpp>
#include <sinew/models/model.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <stdexcept>

#include "calibrate_io.hpp"
#include "calibrate_ngv.hpp"
#include "calibrate_moment_arms.hpp"
#include <sinew/report/calibration_report.hpp>
#include "cli_common.hpp"
#include "command.hpp"

namespace {

namespace fs = std::filesystem;
namespace cal = sinew::calibration;
using nlohmann::json;

using sinew::calibration::tool::addValidationSummary;
using sinew::calibration::tool::historyJson;
using sinew::calibration::tool::split;
using sinew::calibration::tool::writeText;

int run(int argc, char** argv) {
  CLI::App app("Muscle-path calibration from moment arms (Chen et al. 2025): smoothed obstacle-set paths, exact "
               "Jacobian, Ceres LM / dogleg, multi-start, validation (Eq. 17). Outputs in --out: "
               "<model>_calibrated.osim, calibration.json, summary.md, cost_history.csv.",
               argv[0]);
  std::string model_file, motion_file, muscles_arg = "all", structure = "original", method = "obstacle-set";
  std::string noise, algorithm = "dogleg", gradient = "analytic", out_dir = "sinew_calibration";
  std::vector<std::string> arm_files, validate;
  std::string make_targets, idle_obstacles = "drop";
  int starts = 0, jobs = 2, compare = 0, stall_batches = 0;
  double threshold = 0.01;
  std::uint64_t seed = 1;
  app.add_option("--model", model_file, "OpenSim model (.osim)")->required();
  app.add_option("--muscle", muscles_arg, "muscle name, comma list or 'all'")->capture_default_str();
  app.add_option("--motion", motion_file, "configurations (.mot/.sto), one row per target");
  app.add_option("--moment-arms", arm_files, "MuscleAnalysis MomentArm_<coord>.sto files (one per coordinate)");
  app.add_option("--structure", structure, "original|modified|single-cylinder|double-cylinder")->capture_default_str();
  app.add_option("--method", method, "obstacle-set|ngv")->check(CLI::IsMember({"obstacle-set", "ngv"}));
  bool ngv_include_initial = false;
  app.add_flag("--include-initial", ngv_include_initial, "--method ngv: also start at the model's own parameters");
  app.add_option("--idle-obstacles", idle_obstacles,
                 "original structure: wrap objects the model's path touches at no calibration configuration "
                 "(engine): drop (not calibrated, and left out of the muscle's written path: the calibrated path was "
                 "fitted without it) or keep")
      ->check(CLI::IsMember({"drop", "keep"}))
      ->capture_default_str();
  app.add_option("--noise", noise, "REL,ABS_MM: uniform target noise, e.g. 0.2,2 (Chen2025: +-20 % + +-2 mm)");
  app.add_option("--starts", starts, "initial points per muscle (0: 14 dim(p))")->capture_default_str();
  app.add_option("--jobs", jobs, "parallel threads")->capture_default_str();
  // Default unwrap (not Chen2025's push): the written .osim must be one OpenSim
  // and the engine reproduce (docs/calibration.md, fifth pass).
  std::string inside_anchors = "unwrap";
  app.add_option("--inside-anchors", inside_anchors,
                 "anchor inside a cylinder: unwrap (no wrap on that segment, as OpenSim and the engine; fit, "
                 "ranking and validation), push (Chen2025 Eqs. 5-7: onto the surface) or keep-out (unwrap, and the "
                 "fit adds a penalty on anchors closer than --anchor-clearance to a cylinder's axis + R)")
      ->check(CLI::IsMember({"push", "unwrap", "keep-out"}))
      ->capture_default_str();
  double clearance_mm = 1.0, clearance_weight = 10.0;
  app.add_option("--anchor-clearance", clearance_mm,
                 "--inside-anchors keep-out: clearance c [mm]; residual w max(0, R + c - rho) per anchor, cylinder "
                 "and calibration configuration")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--clearance-weight", clearance_weight, "--inside-anchors keep-out: weight w of that residual")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--stall-batches", stall_batches,
                 "stage 3 stops after this many batches of starts without a 1 % gain (ours; 0: run until "
                 "J/(N m) < 100k, Chen2025)")
      ->capture_default_str();
  app.add_option("--threshold", threshold, "k: early exit when J/(N m) < k [mm^2]")->capture_default_str();
  app.add_option("--algorithm", algorithm, "dogleg|lm")->check(CLI::IsMember({"dogleg", "lm"}));
  app.add_option("--gradient", gradient, "analytic|numeric")->check(CLI::IsMember({"analytic", "numeric"}));
  app.add_option("--compare-gradients", compare,
                 "also run K starts per muscle with analytic and numeric Jacobians, LM and dogleg (Figs. 2-4)");
  app.add_option("--validate", validate, "held-out motion followed by its moment-arm files");
  app.add_option("--seed", seed, "random seed (initial points, noise, targets)")->capture_default_str();
  app.add_option("--make-targets", make_targets,
                 "N[,M]: write N calibration and M validation configurations with the engine's moment arms of "
                 "--model to --out, then exit");
  app.add_option("--out", out_dir, "output directory")->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  const sinew::models::Model model = sinew::models::readOsim(model_file);
  fs::create_directories(out_dir);

  if (!make_targets.empty()) {
    const auto nm = split(make_targets, ',');
    const int n = std::stoi(nm.at(0)), m = nm.size() > 1 ? std::stoi(nm[1]) : 25;
    int rej = 0, rej2 = 0;
    const auto t = sinew::calibration::tool::makeTargets(model, n, seed, &rej);
    for (const auto& f : sinew::calibration::tool::writeTargets(t, out_dir, "calibration")) std::printf("wrote %s\n", f.c_str());
    const auto v = sinew::calibration::tool::makeTargets(model, m, seed + 7919, &rej2);
    for (const auto& f : sinew::calibration::tool::writeTargets(v, out_dir, "validation")) std::printf("wrote %s\n", f.c_str());
    std::printf("%d + %d configurations (%d rejected: a path did not converge)\n", n, m, rej + rej2);
    return 0;
  }
  if (method == "ngv")  // apps/calibrate_ngv.cpp (NGV-path calibration)
    return sinew::calibration::tool::runNgvCommand({model_file, motion_file, arm_files, validate, muscles_arg, structure, noise,
                                             starts, jobs, compare, threshold, algorithm, gradient, seed,
                                             ngv_include_initial, out_dir}, model);
  if (motion_file.empty() || arm_files.empty()) throw sinew::app::UsageError("--motion and --moment-arms are required");
  double noise_rel = 0, noise_abs = 0;
  if (!noise.empty()) {
    const auto v = split(noise, ',');
    if (v.size() != 2) throw sinew::app::UsageError("--noise: expected REL,ABS_MM (e.g. 0.2,2), got '" + noise + "'");
    noise_rel = std::stod(v[0]);
    noise_abs = std::stod(v[1]);
  }
  const cal::StructureKind kind = cal::parseStructureKind(structure);
  const auto targets = sinew::calibration::tool::readTargets(model, motion_file, arm_files);
  std::unique_ptr<sinew::calibration::tool::TargetSet> vtargets;
  if (!validate.empty()) {
    vtargets = std::make_unique<sinew::calibration::tool::TargetSet>(sinew::calibration::tool::readTargets(
        model, validate[0], std::vector<std::string>(validate.begin() + 1, validate.end())));
  }
  std::vector<std::string> muscles;
  if (muscles_arg == "all")
    for (const auto& m : model.muscles) muscles.push_back(m.name);
  else
    muscles = split(muscles_arg, ',');

  const cal::Chain chain(model);
  cal::MultiStartOptions mo;
  mo.solve.algorithm = algorithm == "lm" ? cal::Algorithm::LevenbergMarquardt : cal::Algorithm::Dogleg;
  mo.solve.gradient = gradient == "numeric" ? cal::Gradient::Numeric : cal::Gradient::Analytic;
  mo.solve.record_history = true;
  mo.starts = starts;
  mo.jobs = jobs;
  mo.threshold = threshold;
  mo.seed = seed;
  mo.stall_batches = stall_batches;

  const bool unwrap = inside_anchors != "push", keep_out = inside_anchors == "keep-out";  // keep-out unwraps too
  json report = {{"model", model_file}, {"motion", motion_file}, {"structure", structure},
                 {"noise", {{"relative", noise_rel}, {"absolute_mm", noise_abs}}}, {"algorithm", algorithm},
                 {"gradient", gradient}, {"jobs", jobs}, {"seed", seed}, {"threshold_mm2", threshold},
                 {"stall_batches", stall_batches}, {"inside_anchors", inside_anchors},
                 {"anchor_clearance_mm", keep_out ? clearance_mm : 0.0},
                 {"clearance_weight", clearance_weight},
                 {"idle_obstacles", idle_obstacles}};
  if (keep_out)
    std::printf("inside anchors: keep-out (clearance %.3g mm, weight %.3g; validation and ranking unwrap)\n",
                clearance_mm, clearance_weight);
  else
    std::printf("inside anchors: %s%s\n", inside_anchors.c_str(),
                !unwrap ? " (Chen2025 Eqs. 5-7; the written .osim may not reproduce in OpenSim)"
                        : " (no wrap on that segment, as OpenSim; --inside-anchors push for Chen2025)");
  std::ostringstream hist;
  hist << "muscle,run,algorithm,gradient,start,iteration,cost_mm2,fevals,time_s\n";
  std::vector<std::unique_ptr<cal::MusclePath>> paths;
  std::vector<cal::CalibratedMuscle> calibrated;
  std::vector<double> val_errors, engine_errors;
  std::ostringstream table;
  table << "| muscle | dim(p) | N x m | starts | stage | J/(N m) [mm^2] | wall [s] | validation mean |e| per moment arm [mm] |\n"
           "|---|---|---|---|---|---|---|---|\n";
  double total_wall = 0, total_cpu = 0;
  json jm = json::array();
  const bool original = kind == cal::StructureKind::Original;
  std::map<std::string, std::set<std::string>> idle_of;  // one engine pass for all muscles
  if (original && idle_obstacles == "drop") idle_of = sinew::calibration::tool::idleWrapObjects(model, targets);
  for (size_t mi = 0; mi < muscles.size(); ++mi) {
    const std::string& name = muscles[mi];
    const std::set<std::string> idle = idle_of.count(name) ? idle_of.at(name) : std::set<std::string>{};
    paths.push_back(std::make_unique<cal::MusclePath>(cal::buildMusclePath(
        model, chain, name, kind,
        original ? sinew::calibration::tool::engineWrapSegments(model, name) : std::map<std::string, int>{}, idle)));
    const cal::MusclePath& path = *paths.back();
    for (const auto& w : idle)
      std::printf("%-10s wrap object %s: in contact at none of the %zu calibration configurations (engine, initial "
                  "model): not calibrated, left out of the written path (--idle-obstacles keep to calibrate it)\n",
                  name.c_str(), w.c_str(), targets.motion.rows());
    cal::MuscleProblem prob =
        sinew::calibration::tool::makeProblem(path, chain, targets, noise_rel, noise_abs, seed * 977 + mi);
    prob.smoothing.inside_anchor_unwraps = unwrap;
    if (keep_out) {
      prob.anchor_clearance_mm = clearance_mm;
      prob.clearance_weight = clearance_weight;
    }
    const auto ms = cal::calibrateMultiStart(prob, mo);
    total_wall += ms.time_s;
    total_cpu += ms.cpu_time_s;
    calibrated.push_back({&path, ms.best.p, cal::writtenCylinders(prob, ms.best.p), ms.best.step_gain});
    json j = {{"muscle", name}, {"dim", path.dim}, {"coordinates", json::array()}, {"configurations", prob.poses.size()},
              {"starts_run", ms.starts_run}, {"starts_available", ms.starts_available}, {"stage", ms.stage},
              {"cost_mm2", ms.best.cost}, {"normalized_cost_mm2", ms.normalized_cost}, {"wall_s", ms.time_s},
              {"cpu_s", ms.cpu_time_s}, {"best_start", ms.best_start}, {"block_starts", ms.block_starts},
              {"stalled", ms.stalled}, {"start_costs_mm2", ms.start_costs},
              {"iterations", ms.best.iterations}, {"step_gain", ms.best.step_gain},
              {"termination", ms.best.termination}, {"notes", path.notes}, {"history", historyJson(ms.best.history)}};
    for (int c : path.coordinates) j["coordinates"].push_back(chain.coordinateNames()[c]);
    json params = json::object();
    for (int i = 0; i < path.dim; ++i) params[path.param_names[i]] = ms.best.p[i];
    j["parameters"] = params;
    if (path.has_reference) {
      cal::Smoothing hard = prob.smoothing;
      hard.smooth = false;
      j["reference_cost_mm2"] = cal::costJ(prob, path.p_reference, hard);
    }
    for (const auto& r : ms.best.history)
      hist << name << ",best," << algorithm << "," << gradient << "," << ms.best_start << "," << r.iteration << ","
           << r.cost << "," << r.fevals << "," << r.time_s << "\n";
    std::string vtxt = "-";
    if (vtargets) {
      cal::MuscleProblem vp = sinew::calibration::tool::makeProblem(path, chain, *vtargets, 0, 0, 0);
      vp.smoothing = prob.smoothing;  // the same inside-anchor rule as the fit's ranking
      const cal::ValidationResult v = cal::validate(vp, ms.best.p);  // Eq. (17)
      json vj = json::object();
      std::ostringstream vs;
      for (size_t k = 0; k < path.coordinates.size(); ++k) {
        const double e = v.mean_abs_mm[static_cast<Eigen::Index>(k)];
        val_errors.push_back(e);
        vj[chain.coordinateNames()[path.coordinates[k]]] = e;
        vs << (k ? ", " : "") << chain.coordinateNames()[path.coordinates[k]] << " " << e;
      }
      j["validation_mean_abs_mm"] = vj;
      j["validation_max_abs_mm"] = v.max_abs_mm;
      vtxt = vs.str();
    }
    // Gradient comparison (Chen2025 Figs. 2-4): same initial points, 4 solver variants.
    if (compare > 0) {
      json cj = json::array();
      for (auto alg : {cal::Algorithm::LevenbergMarquardt, cal::Algorithm::Dogleg})
        for (auto grad : {cal::Gradient::Analytic, cal::Gradient::Numeric}) {
          cal::SolveOptions so = mo.solve;
          so.algorithm = alg;
          so.gradient = grad;
          double t = 0, it = 0, fe = 0, cost = 0;
          for (int s = 0; s < compare; ++s) {
            const auto r = cal::solveFrom(prob, cal::randomInitialPoint(path, chain, seed, s), so);
            t += r.time_s;
            it += std::max(1, r.iterations);
            fe += static_cast<double>(r.fevals);
            cost += r.cost;
            for (const auto& h : r.history)
              hist << name << ",compare," << cal::toString(alg) << "," << cal::toString(grad) << "," << s << ","
                   << h.iteration << "," << h.cost << "," << h.fevals << "," << h.time_s << "\n";
          }
          cj.push_back({{"algorithm", cal::toString(alg)}, {"gradient", cal::toString(grad)}, {"starts", compare},
                        {"time_per_iteration_s", t / it}, {"fevals_per_iteration", fe / it},
                        {"mean_final_cost_mm2", cost / compare}});
        }
      j["gradient_comparison"] = cj;
    }
    std::printf("%-10s dim %2d  starts %3d/%3d%s  stage %d  J/(Nm) %.3g mm^2  %.2f s  validation: %s\n", name.c_str(),
                path.dim, ms.starts_run, ms.starts_available, ms.stalled ? " (stalled)" : "", ms.stage,
                ms.normalized_cost, ms.time_s, vtxt.c_str());
    table << "| " << name << " | " << path.dim << " | " << prob.poses.size() << " x " << path.coordinates.size()
          << " | " << ms.starts_run << " | " << ms.stage << " | " << ms.normalized_cost << " | " << ms.time_s << " | "
          << vtxt << " |\n";
    jm.push_back(j);
  }
  report["muscles"] = jm;
  report["time_s"] = {{"wall", total_wall}, {"cpu", total_cpu}};

  const std::string stem = model.name.empty() ? "model" : model.name;
  const fs::path osim = fs::path(out_dir) / (stem + "_calibrated.osim");
  const std::vector<std::string>& body_names = chain.bodyNames();
  std::vector<std::pair<std::string, std::vector<std::string>>> fitted;  // muscle -> its moment arms
  for (const auto& p : paths) {
    fitted.emplace_back(p->muscle, std::vector<std::string>{});
    for (int c : p->coordinates) fitted.back().second.push_back(chain.coordinateNames()[c]);
  }
  report["written_quadrants"] =
      sinew::calibration::tool::writeCalibratedOsimChoosingSides(model_file, calibrated, body_names, targets, fitted, osim);
  report["calibrated_osim"] = osim.string();

  // The written model in the engine (NGV wrapping, OpenSim's one-sided cylinders:
  // the quadrants carry the obstacle set's wrap side) at the held-out configurations.
  if (vtargets) {
    json ej = json::object();
    engine_errors = sinew::calibration::tool::engineValidation(osim.string(), *vtargets, fitted, ej, true);
    report["engine_validation_mean_abs_mm"] = ej;
  }
  std::ostringstream md;
  md << "# sinew calibrate: " << model_file << "\n\nstructure " << structure << ", noise " << noise_rel << " rel + "
     << noise_abs << " mm, " << algorithm << " (" << gradient << " Jacobian), jobs " << jobs << "\n\n"
     << table.str() << "\n";
  if (vtargets)
    addValidationSummary(report, md, {"Param. struct.", structure, noise, "Engine (NGV)", total_cpu, total_wall},
                         val_errors, engine_errors);
  std::printf("time: %.2f s wall, %.2f s summed over solves; wrote %s\n", total_wall, total_cpu, out_dir.c_str());
  writeText(fs::path(out_dir) / "calibration.json", report.dump(1) + "\n");
  writeText(fs::path(out_dir) / "summary.md", md.str());
  writeText(fs::path(out_dir) / "cost_history.csv", hist.str());
  sinew::calibration::tool::writeMomentArmsCsv(out_dir, model, chain, calibrated, targets, vtargets.get(), noise_rel, noise_abs,
                                        seed, osim.string(), unwrap);  // per-configuration values (report charts)
  std::printf("wrote %s\n", sinew::report::writeCalibrationReport(out_dir).c_str());  // apps/calibrate_report.hpp
  return 0;
}

const bool registered =
    sinew::app::registerCommand({"calibrate", "muscle-path calibration from moment arms (Chen 2025, Ceres)", &run});

}  // namespace
