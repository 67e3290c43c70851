// `sinew calibrate` --make-targets and the obstacle-set method (see calibrate_command.hpp).
#include "calibrate_command.hpp"

#include <sinew/calibration/calibrate.hpp>
#include <sinew/calibration/osim_output.hpp>
#include <sinew/report/calibration_report.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <utility>

#include "calibrate_io.hpp"
#include "calibrate_moment_arms.hpp"

namespace sinew::calibration::tool {

namespace {

namespace fs = std::filesystem;
namespace cal = sinew::calibration;
using nlohmann::json;

using FittedMomentArms = std::vector<std::pair<std::string, std::vector<std::string>>>;  // muscle -> coordinates

cal::MultiStartOptions multiStartOptions(const CalibrateCommandOptions& opt) {
  cal::MultiStartOptions mo;
  mo.solve.algorithm = opt.algorithm == "lm" ? cal::Algorithm::LevenbergMarquardt : cal::Algorithm::Dogleg;
  mo.solve.gradient = opt.gradient == "numeric" ? cal::Gradient::Numeric : cal::Gradient::Analytic;
  mo.solve.record_history = true;
  mo.starts = opt.starts;
  mo.jobs = opt.jobs;
  mo.threshold = opt.threshold;
  mo.seed = opt.seed;
  mo.stall_batches = opt.stall_batches;
  return mo;
}

json reportHeader(const CalibrateCommandOptions& opt, bool keep_out) {
  return {{"model", opt.model_file}, {"motion", opt.motion_file}, {"structure", opt.structure},
          {"noise", {{"relative", opt.noise_rel}, {"absolute_mm", opt.noise_abs_mm}}}, {"algorithm", opt.algorithm},
          {"gradient", opt.gradient}, {"jobs", opt.jobs}, {"seed", opt.seed}, {"threshold_mm2", opt.threshold},
          {"stall_batches", opt.stall_batches}, {"inside_anchors", opt.inside_anchors},
          {"anchor_clearance_mm", keep_out ? opt.clearance_mm : 0.0},
          {"clearance_weight", opt.clearance_weight},
          {"idle_obstacles", opt.idle_obstacles}};
}

// Inputs of the run, and what the per-muscle phase accumulates for the output phase.
// Members are initialized in the order the command reads its inputs.
struct ObstacleSetRun {
  ObstacleSetRun(const CalibrateCommandOptions& o, const models::Model& m)
      : opt(o),
        model(m),
        kind(cal::parseStructureKind(o.structure)),
        targets(readTargets(m, o.motion_file, o.arm_files)),
        vtargets(readValidationTargets(m, o.validate)),
        muscles(muscleNames(m, o.muscles)),
        chain(m),
        mo(multiStartOptions(o)),
        unwrap(o.inside_anchors != "push"),
        keep_out(o.inside_anchors == "keep-out"),  // keep-out unwraps too
        report(reportHeader(o, keep_out)) {}

  const CalibrateCommandOptions& opt;
  const models::Model& model;
  const cal::StructureKind kind;
  const TargetSet targets;
  const std::unique_ptr<TargetSet> vtargets;
  const std::vector<std::string> muscles;
  const cal::Chain chain;
  const cal::MultiStartOptions mo;
  const bool unwrap, keep_out;
  json report;
  std::ostringstream hist, table;
  std::vector<std::unique_ptr<cal::MusclePath>> paths;
  std::vector<cal::CalibratedMuscle> calibrated;
  std::vector<double> val_errors, engine_errors;
  double total_wall = 0, total_cpu = 0;
  json jm = json::array();
};

void printInsideAnchorRule(const ObstacleSetRun& run) {
  const CalibrateCommandOptions& opt = run.opt;
  if (run.keep_out)
    std::printf("inside anchors: keep-out (clearance %.3g mm, weight %.3g; validation and ranking unwrap)\n",
                opt.clearance_mm, opt.clearance_weight);
  else
    std::printf("inside anchors: %s%s\n", opt.inside_anchors.c_str(),
                !run.unwrap ? " (Chen2025 Eqs. 5-7; the written .osim may not reproduce in OpenSim)"
                            : " (no wrap on that segment, as OpenSim; --inside-anchors push for Chen2025)");
}

// The muscle's obstacle-set path (kept in run.paths: run.calibrated points to it),
// without the wrap objects in `idle`.
const cal::MusclePath& buildPath(ObstacleSetRun& run, const std::string& name, const std::set<std::string>& idle) {
  const bool original = run.kind == cal::StructureKind::Original;
  run.paths.push_back(std::make_unique<cal::MusclePath>(cal::buildMusclePath(
      run.model, run.chain, name, run.kind,
      original ? engineWrapSegments(run.model, name) : std::map<std::string, int>{}, idle)));
  for (const auto& w : idle)
    std::printf("%-10s wrap object %s: in contact at none of the %zu calibration configurations (engine, initial "
                "model): not calibrated, left out of the written path (--idle-obstacles keep to calibrate it)\n",
                name.c_str(), w.c_str(), run.targets.motion.rows());
  return *run.paths.back();
}

cal::MuscleProblem muscleProblem(const ObstacleSetRun& run, const cal::MusclePath& path, std::size_t mi) {
  const CalibrateCommandOptions& opt = run.opt;
  cal::MuscleProblem prob =
      makeProblem(path, run.chain, run.targets, opt.noise_rel, opt.noise_abs_mm, opt.seed * 977 + mi);
  prob.smoothing.inside_anchor_unwraps = run.unwrap;
  if (run.keep_out) {
    prob.anchor_clearance_mm = opt.clearance_mm;
    prob.clearance_weight = opt.clearance_weight;
  }
  return prob;
}

// The muscle's calibration.json record (validation and gradient comparison added later).
json muscleRecord(const ObstacleSetRun& run, const cal::MusclePath& path, const cal::MuscleProblem& prob,
                  const cal::MultiStartResult& ms) {
  json j = {{"muscle", path.muscle}, {"dim", path.dim}, {"coordinates", json::array()},
            {"configurations", prob.poses.size()}, {"starts_run", ms.starts_run},
            {"starts_available", ms.starts_available}, {"stage", ms.stage}, {"cost_mm2", ms.best.cost},
            {"normalized_cost_mm2", ms.normalized_cost}, {"wall_s", ms.time_s}, {"cpu_s", ms.cpu_time_s},
            {"best_start", ms.best_start}, {"block_starts", ms.block_starts}, {"stalled", ms.stalled},
            {"start_costs_mm2", ms.start_costs}, {"iterations", ms.best.iterations},
            {"step_gain", ms.best.step_gain}, {"termination", ms.best.termination}, {"notes", path.notes},
            {"history", historyJson(ms.best.history)}};
  for (int c : path.coordinates) j["coordinates"].push_back(run.chain.coordinateNames()[c]);
  json params = json::object();
  for (int i = 0; i < path.dim; ++i) params[path.param_names[i]] = ms.best.p[i];
  j["parameters"] = params;
  if (path.has_reference) {
    cal::Smoothing hard = prob.smoothing;
    hard.smooth = false;
    j["reference_cost_mm2"] = cal::costJ(prob, path.p_reference, hard);
  }
  return j;
}

void appendBestHistory(ObstacleSetRun& run, const std::string& name, const cal::MultiStartResult& ms) {
  for (const auto& r : ms.best.history)
    run.hist << name << ",best," << run.opt.algorithm << "," << run.opt.gradient << "," << ms.best_start << ","
             << r.iteration << "," << r.cost << "," << r.fevals << "," << r.time_s << "\n";
}

// Eq. (17) at the held-out configurations (into j and run.val_errors); returns the
// stdout / summary.md text ("-" without --validate).
std::string validateMuscle(ObstacleSetRun& run, const cal::MusclePath& path, const cal::MuscleProblem& prob,
                           const Eigen::VectorXd& p, json& j) {
  if (!run.vtargets) return "-";
  cal::MuscleProblem vp = makeProblem(path, run.chain, *run.vtargets, 0, 0, 0);
  vp.smoothing = prob.smoothing;  // the same inside-anchor rule as the fit's ranking
  const cal::ValidationResult v = cal::validate(vp, p);
  json vj = json::object();
  std::ostringstream vs;
  for (size_t k = 0; k < path.coordinates.size(); ++k) {
    const double e = v.mean_abs_mm[static_cast<Eigen::Index>(k)];
    run.val_errors.push_back(e);
    vj[run.chain.coordinateNames()[path.coordinates[k]]] = e;
    vs << (k ? ", " : "") << run.chain.coordinateNames()[path.coordinates[k]] << " " << e;
  }
  j["validation_mean_abs_mm"] = vj;
  j["validation_max_abs_mm"] = v.max_abs_mm;
  return vs.str();
}

// --compare-gradients (Chen2025 Figs. 2-4): the same initial points, 4 solver variants.
json compareGradients(ObstacleSetRun& run, const cal::MusclePath& path, const cal::MuscleProblem& prob) {
  const int compare = run.opt.compare;
  json cj = json::array();
  for (auto alg : {cal::Algorithm::LevenbergMarquardt, cal::Algorithm::Dogleg})
    for (auto grad : {cal::Gradient::Analytic, cal::Gradient::Numeric}) {
      cal::SolveOptions so = run.mo.solve;
      so.algorithm = alg;
      so.gradient = grad;
      double t = 0, it = 0, fe = 0, cost = 0;
      for (int s = 0; s < compare; ++s) {
        const auto r = cal::solveFrom(prob, cal::randomInitialPoint(path, run.chain, run.opt.seed, s), so);
        t += r.time_s;
        it += std::max(1, r.iterations);
        fe += static_cast<double>(r.fevals);
        cost += r.cost;
        for (const auto& h : r.history)
          run.hist << path.muscle << ",compare," << cal::toString(alg) << "," << cal::toString(grad) << "," << s
                   << "," << h.iteration << "," << h.cost << "," << h.fevals << "," << h.time_s << "\n";
      }
      cj.push_back({{"algorithm", cal::toString(alg)}, {"gradient", cal::toString(grad)}, {"starts", compare},
                    {"time_per_iteration_s", t / it}, {"fevals_per_iteration", fe / it},
                    {"mean_final_cost_mm2", cost / compare}});
    }
  return cj;
}

void printMuscleRow(ObstacleSetRun& run, const cal::MusclePath& path, const cal::MuscleProblem& prob,
                    const cal::MultiStartResult& ms, const std::string& vtxt) {
  std::printf("%-10s dim %2d  starts %3d/%3d%s  stage %d  J/(Nm) %.3g mm^2  %.2f s  validation: %s\n",
              path.muscle.c_str(), path.dim, ms.starts_run, ms.starts_available, ms.stalled ? " (stalled)" : "",
              ms.stage, ms.normalized_cost, ms.time_s, vtxt.c_str());
  run.table << "| " << path.muscle << " | " << path.dim << " | " << prob.poses.size() << " x "
            << path.coordinates.size() << " | " << ms.starts_run << " | " << ms.stage << " | " << ms.normalized_cost
            << " | " << ms.time_s << " | " << vtxt << " |\n";
}

void calibrateMuscle(ObstacleSetRun& run, std::size_t mi, const std::set<std::string>& idle) {
  const cal::MusclePath& path = buildPath(run, run.muscles[mi], idle);
  const cal::MuscleProblem prob = muscleProblem(run, path, mi);
  const cal::MultiStartResult ms = cal::calibrateMultiStart(prob, run.mo);
  run.total_wall += ms.time_s;
  run.total_cpu += ms.cpu_time_s;
  run.calibrated.push_back({&path, ms.best.p, cal::writtenCylinders(prob, ms.best.p), ms.best.step_gain});
  json j = muscleRecord(run, path, prob, ms);
  appendBestHistory(run, path.muscle, ms);
  const std::string vtxt = validateMuscle(run, path, prob, ms.best.p, j);
  if (run.opt.compare > 0) j["gradient_comparison"] = compareGradients(run, path, prob);
  printMuscleRow(run, path, prob, ms, vtxt);
  // A short multi-start can end worse than the model it started from (issue 23):
  // say so rather than write a worse path silently.
  if (j.contains("reference_cost_mm2")) {
    const double n = static_cast<double>(prob.poses.size() * std::max<std::size_t>(1, path.coordinates.size()));
    const double ref = j["reference_cost_mm2"].get<double>() / n;
    if (ms.normalized_cost > 1.01 * ref + 1e-6) {  // [mm^2]: not for two zero-cost fits
      std::printf("  note: %s fits the targets worse than the model's own path (J/(Nm) %.3g > %.3g mm^2) after "
                  "%d start(s); more starts (--starts) usually find a better path; the written model has the "
                  "calibrated one\n",
                  path.muscle.c_str(), ms.normalized_cost, ref, ms.starts_run);
      j["worse_than_model"] = true;
    }
  }
  run.jm.push_back(j);
}

void calibrateMuscles(ObstacleSetRun& run) {
  std::map<std::string, std::set<std::string>> idle_of;  // one engine pass for all muscles
  if (run.kind == cal::StructureKind::Original && run.opt.idle_obstacles == "drop")
    idle_of = idleWrapObjects(run.model, run.targets);
  for (size_t mi = 0; mi < run.muscles.size(); ++mi) {
    const std::string& name = run.muscles[mi];
    calibrateMuscle(run, mi, idle_of.count(name) ? idle_of.at(name) : std::set<std::string>{});
  }
  run.report["muscles"] = run.jm;
  run.report["time_s"] = {{"wall", run.total_wall}, {"cpu", run.total_cpu}};
}

FittedMomentArms fittedMomentArms(const ObstacleSetRun& run) {
  FittedMomentArms fitted;
  for (const auto& p : run.paths) {
    fitted.emplace_back(p->muscle, std::vector<std::string>{});
    for (int c : p->coordinates) fitted.back().second.push_back(run.chain.coordinateNames()[c]);
  }
  return fitted;
}

// <model>_calibrated.osim in the out directory; returns its path.
fs::path writeCalibratedModel(ObstacleSetRun& run, const FittedMomentArms& fitted) {
  const std::string stem = run.model.name.empty() ? "model" : run.model.name;
  fs::path osim = fs::path(run.opt.out_dir) / (stem + "_calibrated.osim");
  run.report["written_quadrants"] = writeCalibratedOsimChoosingSides(run.opt.model_file, run.calibrated,
                                                                     run.chain.bodyNames(), run.targets, fitted, osim);
  run.report["calibrated_osim"] = osim.string();
  return osim;
}

// The written model in the engine (NGV wrapping, OpenSim's one-sided cylinders:
// the quadrants carry the obstacle set's wrap side) at the held-out configurations.
void validateInEngine(ObstacleSetRun& run, const fs::path& osim, const FittedMomentArms& fitted) {
  if (!run.vtargets) return;
  json ej = json::object();
  run.engine_errors = engineValidation(osim.string(), *run.vtargets, fitted, ej, true);
  run.report["engine_validation_mean_abs_mm"] = ej;
}

// summary.md, calibration.json, cost_history.csv, moment_arms.csv and report.html.
void writeOutputs(ObstacleSetRun& run, const fs::path& osim) {
  const CalibrateCommandOptions& opt = run.opt;
  std::ostringstream md;
  md << "# sinew calibrate: " << opt.model_file << "\n\nstructure " << opt.structure << ", noise " << opt.noise_rel
     << " rel + " << opt.noise_abs_mm << " mm, " << opt.algorithm << " (" << opt.gradient << " Jacobian), jobs "
     << opt.jobs << "\n\n"
     << run.table.str() << "\n";
  if (run.vtargets)
    addValidationSummary(run.report, md,
                         {"Param. struct.", opt.structure, opt.noise, "Engine (NGV)", run.total_cpu, run.total_wall},
                         run.val_errors, run.engine_errors);
  std::printf("time: %.2f s wall, %.2f s summed over solves; wrote %s\n", run.total_wall, run.total_cpu,
              opt.out_dir.c_str());
  writeText(fs::path(opt.out_dir) / "calibration.json", run.report.dump(1) + "\n");
  writeText(fs::path(opt.out_dir) / "summary.md", md.str());
  writeText(fs::path(opt.out_dir) / "cost_history.csv", run.hist.str());
  writeMomentArmsCsv(opt.out_dir, run.model, run.chain, run.calibrated, run.targets, run.vtargets.get(),
                     opt.noise_rel, opt.noise_abs_mm, opt.seed, osim.string(),
                     run.unwrap);  // per-configuration values (report charts)
  std::printf("wrote %s\n", report::writeCalibrationReport(opt.out_dir).c_str());
}

}  // namespace

int runMakeTargetsCommand(const models::Model& model, int n, int m, std::uint64_t seed, const std::string& out_dir) {
  fs::create_directories(out_dir);
  int rej = 0, rej2 = 0;
  const TargetSet t = makeTargets(model, n, seed, &rej);
  for (const auto& f : writeTargets(t, out_dir, "calibration")) std::printf("wrote %s\n", f.c_str());
  const TargetSet v = makeTargets(model, m, seed + 7919, &rej2);
  for (const auto& f : writeTargets(v, out_dir, "validation")) std::printf("wrote %s\n", f.c_str());
  std::printf("%d + %d configurations (%d rejected: a path did not converge)\n", n, m, rej + rej2);
  return 0;
}

int runCalibrateCommand(const CalibrateCommandOptions& opt, const models::Model& model) {
  fs::create_directories(opt.out_dir);
  ObstacleSetRun run(opt, model);
  run.hist << "muscle,run,algorithm,gradient,start,iteration,cost_mm2,fevals,time_s\n";
  run.table << muscleTableHeader();
  printInsideAnchorRule(run);
  calibrateMuscles(run);
  const FittedMomentArms fitted = fittedMomentArms(run);
  const fs::path osim = writeCalibratedModel(run, fitted);
  validateInEngine(run, osim, fitted);
  writeOutputs(run, osim);
  return 0;
}

}  // namespace sinew::calibration::tool
