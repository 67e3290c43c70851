// `sinew calibrate --method ngv` (see calibrate_ngv.hpp).
#include <sinew/calibration/errors.hpp>
#include "calibrate_ngv.hpp"

#include <sinew/calibration/ngv_fit.hpp>
#include <sinew/engine/engine.hpp>
#include <sinew/engine/ngv_muscle.hpp>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "calibrate_io.hpp"
#include <sinew/report/calibration_report.hpp>

namespace sinew::calibration::tool {

namespace {

namespace fs = std::filesystem;
namespace cal = sinew::calibration;
using nlohmann::json;

// Target moment arms [m] (N x n_q) of `muscle` for the crossed coordinates, NaN
// elsewhere. Noise as makeProblem (same seed and draw order, so the obstacle-set
// and NGV methods see the same noisy targets): r (1 + U(-rel, rel)) + U(-abs, abs) [mm].
Eigen::MatrixXd targets(const TargetSet& t, const std::string& muscle, const std::vector<std::string>& qnames,
                        const std::vector<int>& crossed, double rel, double abs_mm, std::uint64_t noise_seed) {
  const Eigen::Index N = Eigen::Index(t.motion.rows());
  Eigen::MatrixXd T = Eigen::MatrixXd::Constant(N, Eigen::Index(qnames.size()), std::nan(""));
  std::mt19937_64 rng(noise_seed);
  auto U = [&](double a) { return a > 0 ? std::uniform_real_distribution<double>(-a, a)(rng) : 0.0; };
  for (int j : crossed) {
    const std::string& cname = qnames[std::size_t(j)];
    const auto it = t.arms.find(cname);
    if (it == t.arms.end())
      throw CalibrationError("muscle '" + muscle + "' crosses '" + cname + "': give its MomentArm_" + cname +
                                  " file with --moment-arms");
    const int mc = it->second.columnIndex(muscle);
    if (mc < 0)
      throw CalibrationError((it->second.source_file.empty() ? "MomentArm_" + cname : it->second.source_file) +
                                  ": no column for muscle '" + muscle + "'");
    for (Eigen::Index i = 0; i < N; ++i) {
      const double r = 1e3 * it->second.data[std::size_t(i)][std::size_t(mc)];
      T(i, j) = 1e-3 * (r * (1 + U(rel)) + U(abs_mm));
    }
  }
  return T;
}

// --method ngv usage: the model's own structure, motion and moment-arm files;
// returns the parsed --noise (relative, absolute [mm]).
std::pair<double, double> checkNgvOptions(const NgvCommandOptions& opt) {
  if (opt.structure != "original")
    throw CalibrationError("--method ngv calibrates the model's own NGV structure: --structure must be 'original' "
                                "(got '" + opt.structure + "')");
  if (opt.motion_file.empty() || opt.arm_files.empty())
    throw CalibrationError("--motion and --moment-arms are required");
  double noise_rel = 0, noise_abs = 0;
  if (!opt.noise.empty()) {
    const auto v = split(opt.noise, ',');
    if (v.size() != 2) throw CalibrationError("--noise: expected REL,ABS_MM (e.g. 0.2,2), got '" + opt.noise + "'");
    noise_rel = std::stod(v[0]);
    noise_abs = std::stod(v[1]);
  }
  return {noise_rel, noise_abs};
}

cal::NgvMultiStartOptions ngvMultiStartOptions(const NgvCommandOptions& opt) {
  cal::NgvMultiStartOptions mo;
  mo.solve.algorithm = opt.algorithm == "lm" ? cal::Algorithm::LevenbergMarquardt : cal::Algorithm::Dogleg;
  mo.solve.gradient = opt.gradient == "numeric" ? cal::Gradient::Numeric : cal::Gradient::Analytic;
  mo.solve.record_history = true;
  mo.starts = opt.starts;
  mo.jobs = opt.jobs;
  mo.threshold = opt.threshold;
  mo.seed = opt.seed;
  mo.include_initial = opt.include_initial;
  return mo;
}

// Inputs of the run, and what the per-muscle phase accumulates for the output phase.
// Members are initialized in the order the command reads its inputs.
struct NgvRun {
  NgvRun(const NgvCommandOptions& o, const models::Model& m, std::pair<double, double> noise)
      : opt(o),
        model(m),
        noise_rel(noise.first),
        noise_abs(noise.second),
        tset(readTargets(m, o.motion_file, o.arm_files)),
        vset(readValidationTargets(m, o.validate)),
        muscles(muscleNames(m, o.muscles)),
        mo(ngvMultiStartOptions(o)) {}

  const NgvCommandOptions& opt;
  const models::Model& model;
  const double noise_rel, noise_abs;
  const TargetSet tset;
  const std::unique_ptr<TargetSet> vset;
  const std::vector<std::string> muscles;
  const cal::NgvMultiStartOptions mo;
  std::ostringstream hist, table;
  std::vector<wrapping::MuscleDescription> calibrated;
  std::vector<std::pair<std::string, std::vector<std::string>>> fitted;  // muscle, crossed coordinate names
  std::vector<double> val_errors, engine_errors;
  double total_wall = 0, total_cpu = 0;
  json jm = json::array();
};

json ngvReportHeader(const NgvRun& run) {
  const NgvCommandOptions& opt = run.opt;
  return {{"method", "ngv"}, {"model", opt.model_file}, {"motion", opt.motion_file},
          {"structure", opt.structure}, {"noise", {{"relative", run.noise_rel}, {"absolute_mm", run.noise_abs}}},
          {"algorithm", opt.algorithm}, {"gradient", opt.gradient}, {"jobs", opt.jobs}, {"seed", opt.seed},
          {"threshold_mm2", opt.threshold}, {"include_initial", opt.include_initial}};
}

// One muscle's NGV path and fit problem at the calibration configurations.
struct NgvMuscle {
  std::string name;
  std::vector<std::string> qnames;  // the engine's coordinate order
  wrapping::MuscleDescription d;
  std::vector<int> crossed;
  Eigen::MatrixXd Q;
  cal::NgvFitProblem prob;
  std::vector<std::string> cnames;  // names of prob.coordinates
};

NgvMuscle ngvMuscle(const NgvRun& run, std::size_t mi) {
  NgvMuscle m;
  m.name = run.muscles[mi];
  m.d = engine::describeNgvMuscle(run.model, m.name, &m.qnames);
  m.crossed = cal::crossedCoordinates(m.d);
  m.Q = configurations(run.model, run.tset, m.qnames);
  m.prob = cal::makeNgvFitProblem(m.d, m.Q, targets(run.tset, m.name, m.qnames, m.crossed, run.noise_rel,
                                                     run.noise_abs, run.opt.seed * 977 + mi));
  for (int c : m.prob.coordinates) m.cnames.push_back(m.qnames[std::size_t(c)]);
  return m;
}

// The muscle's calibration.json record (validation and gradient comparison added later).
json ngvMuscleRecord(const NgvMuscle& m, const cal::NgvMultiStartResult& nms) {
  const cal::NgvFitProblem& prob = m.prob;
  const cal::MultiStartResult& ms = nms.ms;
  json j = {{"muscle", m.name}, {"dim", prob.dim()}, {"coordinates", m.cnames}, {"configurations", m.Q.rows()},
            {"starts_run", ms.starts_run}, {"starts_available", ms.starts_available}, {"stage", ms.stage},
            {"cost_mm2", ms.best.cost}, {"normalized_cost_mm2", ms.normalized_cost}, {"wall_s", ms.time_s},
            {"cpu_s", ms.cpu_time_s}, {"best_start", ms.best_start}, {"iterations", ms.best.iterations},
            {"termination", ms.best.termination}, {"notes", prob.notes}, {"history", historyJson(ms.best.history)}};
  int failed_starts = 0;
  for (double c : ms.start_costs) failed_starts += std::isfinite(c) ? 0 : 1;
  j["failed_starts"] = failed_starts;
  j["paths_consistent"] = nms.consistent;  // warm == cold NGV solution at every calibration configuration
  j["rejected_inconsistent_starts"] = nms.rejected;
  json params = json::object(), initial = json::object();
  for (int i = 0; i < prob.dim(); ++i) {
    params[prob.params[std::size_t(i)].name] = ms.best.p[i];
    initial[prob.params[std::size_t(i)].name] = prob.p_initial[i];
  }
  j["parameters"] = params;
  j["parameters_initial"] = initial;
  j["parameter_units"] = "mm (points, translations, sizes), rad (rot_*)";
  {
    wrapping::MuscleSensitivityEvaluator ev(m.d);
    const cal::NgvResiduals r0 = cal::evalNgvResiduals(ev, prob, prob.p_initial, false);
    if (r0.ok) j["reference_cost_mm2"] = r0.cost;
  }
  return j;
}

void appendNgvBestHistory(NgvRun& run, const std::string& name, const cal::MultiStartResult& ms) {
  for (const auto& r : ms.best.history)
    run.hist << name << ",best," << run.opt.algorithm << "," << run.opt.gradient << "," << ms.best_start << ","
             << r.iteration << "," << r.cost << "," << r.fevals << "," << r.time_s << ",ngv\n";
}

// Eq. (17) with the NGV path itself at the held-out configurations (into j and
// run.val_errors); returns the stdout / summary.md text ("-" without --validate).
std::string validateNgvMuscle(NgvRun& run, const NgvMuscle& m, const Eigen::VectorXd& p, json& j) {
  if (!run.vset) return "-";
  const Eigen::MatrixXd Qv = configurations(run.model, *run.vset, m.qnames);
  const cal::NgvFitProblem vp =
      cal::makeNgvFitProblem(m.d, Qv, targets(*run.vset, m.name, m.qnames, m.crossed, 0, 0, 0));
  const cal::NgvValidation v = cal::validateNgv(vp, p);
  json vj = json::object();
  std::ostringstream vs;
  for (std::size_t k = 0; k < vp.coordinates.size(); ++k) {
    const double e = v.mean_abs_mm[Eigen::Index(k)];
    run.val_errors.push_back(e);
    vj[m.cnames[k]] = e;
    vs << (k ? ", " : "") << m.cnames[k] << " " << e;
  }
  j["validation_mean_abs_mm"] = vj;
  j["validation_max_abs_mm"] = v.max_abs_mm;
  j["validation_failed_configurations"] = v.failed;
  return vs.str();
}

// --compare-gradients (Chen2025 Figs. 2-4): the same initial points, 4 solver variants.
json compareNgvGradients(NgvRun& run, const NgvMuscle& m) {
  const int compare = run.opt.compare;
  json cj = json::array();
  for (auto alg : {cal::Algorithm::LevenbergMarquardt, cal::Algorithm::Dogleg})
    for (auto grad : {cal::Gradient::Analytic, cal::Gradient::Numeric}) {
      cal::SolveOptions so = run.mo.solve;
      so.algorithm = alg;
      so.gradient = grad;
      double t = 0, it = 0, fe = 0, cost = 0;
      int finite = 0;
      for (int s = 0; s < compare; ++s) {
        const auto r = cal::solveNgvFrom(m.prob, cal::randomNgvStart(m.prob, run.opt.seed, s), so);
        t += r.time_s;
        it += std::max(1, r.iterations);
        fe += double(r.fevals);
        if (std::isfinite(r.cost)) cost += r.cost, ++finite;
        for (const auto& h : r.history)
          run.hist << m.name << ",compare," << cal::toString(alg) << "," << cal::toString(grad) << "," << s << ","
                   << h.iteration << "," << h.cost << "," << h.fevals << "," << h.time_s << ",ngv\n";
      }
      cj.push_back({{"algorithm", cal::toString(alg)}, {"gradient", cal::toString(grad)}, {"starts", compare},
                    {"time_per_iteration_s", t / it}, {"fevals_per_iteration", fe / it},
                    {"mean_final_cost_mm2", finite ? cost / finite : 0.0}, {"finite_starts", finite}});
    }
  return cj;
}

void printNgvMuscleRow(NgvRun& run, const NgvMuscle& m, const cal::NgvMultiStartResult& nms, const std::string& vtxt) {
  const cal::MultiStartResult& ms = nms.ms;
  std::printf("%-10s dim %2d  starts %3d/%3d  stage %d  J/(Nm) %.3g mm^2  %.2f s  %s  validation: %s\n",
              m.name.c_str(), m.prob.dim(), ms.starts_run, ms.starts_available, ms.stage, ms.normalized_cost,
              ms.time_s, nms.consistent ? "consistent" : "INCONSISTENT", vtxt.c_str());
  std::fflush(stdout);
  run.table << "| " << m.name << " | " << m.prob.dim() << " | " << m.Q.rows() << " x " << m.prob.coordinates.size()
            << " | " << ms.starts_run << " | " << ms.stage << " | " << ms.normalized_cost << " | " << ms.time_s
            << " | " << vtxt << " |\n";
}

void calibrateNgvMuscle(NgvRun& run, std::size_t mi) {
  const NgvMuscle m = ngvMuscle(run, mi);
  const cal::NgvMultiStartResult nms = cal::calibrateNgvMultiStart(m.prob, run.mo);
  const cal::MultiStartResult& ms = nms.ms;
  if (!std::isfinite(ms.best.cost))
    throw CalibrationError("muscle '" + m.name + "': no start converged (" + ms.best.termination + ")");
  run.total_wall += ms.time_s;
  run.total_cpu += ms.cpu_time_s;
  run.calibrated.push_back(cal::describeAt(m.prob, ms.best.p));
  run.fitted.emplace_back(m.name, m.cnames);
  json j = ngvMuscleRecord(m, nms);
  appendNgvBestHistory(run, m.name, ms);
  const std::string vtxt = validateNgvMuscle(run, m, ms.best.p, j);
  if (run.opt.compare > 0) j["gradient_comparison"] = compareNgvGradients(run, m);
  printNgvMuscleRow(run, m, nms, vtxt);
  run.jm.push_back(j);
}

// <model>_calibrated.osim in the out directory; returns its path.
fs::path writeNgvCalibratedModel(const NgvRun& run, json& report) {
  const std::string stem = run.model.name.empty() ? "model" : run.model.name;
  fs::path osim = fs::path(run.opt.out_dir) / (stem + "_calibrated.osim");
  writeNgvCalibratedOsim(run.opt.model_file, run.calibrated, osim.string());
  report["calibrated_osim"] = osim.string();
  return osim;
}

// The written model in the engine at the held-out configurations.
void validateNgvInEngine(NgvRun& run, const fs::path& osim, json& report) {
  if (!run.vset) return;
  json ej = json::object();
  run.engine_errors = engineValidation(osim.string(), *run.vset, run.fitted, ej);
  report["engine_validation_mean_abs_mm"] = ej;
}

// summary.md, calibration.json, cost_history.csv and report.html.
void writeNgvOutputs(NgvRun& run, json& report) {
  const NgvCommandOptions& opt = run.opt;
  std::ostringstream md;
  md << "# sinew calibrate --method ngv: " << opt.model_file << "\n\nstructure " << opt.structure << " (NGV), noise "
     << run.noise_rel << " rel + " << run.noise_abs << " mm, " << opt.algorithm << " (" << opt.gradient
     << " Jacobian), jobs " << opt.jobs << "\n\n"
     << run.table.str() << "\n";
  if (run.vset)
    addValidationSummary(report, md, {"Method", "ngv", opt.noise, "Engine", run.total_cpu, run.total_wall},
                         run.val_errors, run.engine_errors);
  std::printf("time: %.2f s wall, %.2f s summed over solves; wrote %s\n", run.total_wall, run.total_cpu,
              opt.out_dir.c_str());
  writeText(fs::path(opt.out_dir) / "calibration.json", report.dump(1) + "\n");
  writeText(fs::path(opt.out_dir) / "summary.md", md.str());
  writeText(fs::path(opt.out_dir) / "cost_history.csv", run.hist.str());
  std::printf("wrote %s\n", report::writeCalibrationReport(opt.out_dir).c_str());
}

}  // namespace

int runNgvCommand(const NgvCommandOptions& opt, const models::Model& model) {
  const std::pair<double, double> noise = checkNgvOptions(opt);
  fs::create_directories(opt.out_dir);
  NgvRun run(opt, model, noise);
  json report = ngvReportHeader(run);
  run.hist << "muscle,run,algorithm,gradient,start,iteration,cost_mm2,fevals,time_s,method\n";
  run.table << muscleTableHeader();
  for (std::size_t mi = 0; mi < run.muscles.size(); ++mi) calibrateNgvMuscle(run, mi);
  report["muscles"] = run.jm;
  report["time_s"] = {{"wall", run.total_wall}, {"cpu", run.total_cpu}};
  const fs::path osim = writeNgvCalibratedModel(run, report);
  validateNgvInEngine(run, osim, report);
  writeNgvOutputs(run, report);
  return 0;
}

}  // namespace sinew::calibration::tool
