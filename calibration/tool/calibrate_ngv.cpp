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

}  // namespace

int runNgvCommand(const NgvCommandOptions& opt, const models::Model& model) {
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
  fs::create_directories(opt.out_dir);
  const TargetSet tset = readTargets(model, opt.motion_file, opt.arm_files);
  std::unique_ptr<TargetSet> vset;
  if (!opt.validate.empty())
    vset = std::make_unique<TargetSet>(
        readTargets(model, opt.validate[0], std::vector<std::string>(opt.validate.begin() + 1, opt.validate.end())));
  std::vector<std::string> muscles;
  if (opt.muscles == "all")
    for (const auto& m : model.muscles) muscles.push_back(m.name);
  else
    muscles = split(opt.muscles, ',');

  cal::NgvMultiStartOptions mo;
  mo.solve.algorithm = opt.algorithm == "lm" ? cal::Algorithm::LevenbergMarquardt : cal::Algorithm::Dogleg;
  mo.solve.gradient = opt.gradient == "numeric" ? cal::Gradient::Numeric : cal::Gradient::Analytic;
  mo.solve.record_history = true;
  mo.starts = opt.starts;
  mo.jobs = opt.jobs;
  mo.threshold = opt.threshold;
  mo.seed = opt.seed;
  mo.include_initial = opt.include_initial;

  json report = {{"method", "ngv"}, {"model", opt.model_file}, {"motion", opt.motion_file},
                 {"structure", opt.structure}, {"noise", {{"relative", noise_rel}, {"absolute_mm", noise_abs}}},
                 {"algorithm", opt.algorithm}, {"gradient", opt.gradient}, {"jobs", opt.jobs}, {"seed", opt.seed},
                 {"threshold_mm2", opt.threshold}, {"include_initial", opt.include_initial}};
  std::ostringstream hist;
  hist << "muscle,run,algorithm,gradient,start,iteration,cost_mm2,fevals,time_s,method\n";
  std::ostringstream table;
  table << "| muscle | dim(p) | N x m | starts | stage | J/(N m) [mm^2] | wall [s] | validation mean |e| per moment arm [mm] |\n"
           "|---|---|---|---|---|---|---|---|\n";
  std::vector<wrapping::MuscleDescription> calibrated;
  std::vector<std::pair<std::string, std::vector<std::string>>> fitted;  // muscle, crossed coordinate names
  std::vector<double> val_errors, engine_errors;
  double total_wall = 0, total_cpu = 0;
  json jm = json::array();
  for (std::size_t mi = 0; mi < muscles.size(); ++mi) {
    const std::string& name = muscles[mi];
    std::vector<std::string> qnames;
    const wrapping::MuscleDescription d = engine::describeNgvMuscle(model, name, &qnames);
    const std::vector<int> crossed = cal::crossedCoordinates(d);
    const Eigen::MatrixXd Q = configurations(model, tset, qnames);
    const cal::NgvFitProblem prob = cal::makeNgvFitProblem(
        d, Q, targets(tset, name, qnames, crossed, noise_rel, noise_abs, opt.seed * 977 + mi));
    const cal::NgvMultiStartResult nms = cal::calibrateNgvMultiStart(prob, mo);
    const cal::MultiStartResult& ms = nms.ms;
    if (!std::isfinite(ms.best.cost))
      throw CalibrationError("muscle '" + name + "': no start converged (" + ms.best.termination + ")");
    total_wall += ms.time_s;
    total_cpu += ms.cpu_time_s;
    calibrated.push_back(cal::describeAt(prob, ms.best.p));
    std::vector<std::string> cnames;
    for (int c : prob.coordinates) cnames.push_back(qnames[std::size_t(c)]);
    fitted.emplace_back(name, cnames);
    json j = {{"muscle", name}, {"dim", prob.dim()}, {"coordinates", cnames}, {"configurations", Q.rows()},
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
      wrapping::MuscleSensitivityEvaluator ev(d);
      const cal::NgvResiduals r0 = cal::evalNgvResiduals(ev, prob, prob.p_initial, false);
      if (r0.ok) j["reference_cost_mm2"] = r0.cost;
    }
    for (const auto& r : ms.best.history)
      hist << name << ",best," << opt.algorithm << "," << opt.gradient << "," << ms.best_start << "," << r.iteration
           << "," << r.cost << "," << r.fevals << "," << r.time_s << ",ngv\n";
    std::string vtxt = "-";
    if (vset) {
      const Eigen::MatrixXd Qv = configurations(model, *vset, qnames);
      const cal::NgvFitProblem vp = cal::makeNgvFitProblem(d, Qv, targets(*vset, name, qnames, crossed, 0, 0, 0));
      const cal::NgvValidation v = cal::validateNgv(vp, ms.best.p);  // Eq. (17) with the NGV path itself
      json vj = json::object();
      std::ostringstream vs;
      for (std::size_t k = 0; k < vp.coordinates.size(); ++k) {
        const double e = v.mean_abs_mm[Eigen::Index(k)];
        val_errors.push_back(e);
        vj[cnames[k]] = e;
        vs << (k ? ", " : "") << cnames[k] << " " << e;
      }
      j["validation_mean_abs_mm"] = vj;
      j["validation_max_abs_mm"] = v.max_abs_mm;
      j["validation_failed_configurations"] = v.failed;
      vtxt = vs.str();
    }
    if (opt.compare > 0) {  // Chen2025 Figs. 2-4: same initial points, 4 solver variants
      json cj = json::array();
      for (auto alg : {cal::Algorithm::LevenbergMarquardt, cal::Algorithm::Dogleg})
        for (auto grad : {cal::Gradient::Analytic, cal::Gradient::Numeric}) {
          cal::SolveOptions so = mo.solve;
          so.algorithm = alg;
          so.gradient = grad;
          double t = 0, it = 0, fe = 0, cost = 0;
          int finite = 0;
          for (int s = 0; s < opt.compare; ++s) {
            const auto r = cal::solveNgvFrom(prob, cal::randomNgvStart(prob, opt.seed, s), so);
            t += r.time_s;
            it += std::max(1, r.iterations);
            fe += double(r.fevals);
            if (std::isfinite(r.cost)) cost += r.cost, ++finite;
            for (const auto& h : r.history)
              hist << name << ",compare," << cal::toString(alg) << "," << cal::toString(grad) << "," << s << ","
                   << h.iteration << "," << h.cost << "," << h.fevals << "," << h.time_s << ",ngv\n";
          }
          cj.push_back({{"algorithm", cal::toString(alg)}, {"gradient", cal::toString(grad)}, {"starts", opt.compare},
                        {"time_per_iteration_s", t / it}, {"fevals_per_iteration", fe / it},
                        {"mean_final_cost_mm2", finite ? cost / finite : 0.0}, {"finite_starts", finite}});
        }
      j["gradient_comparison"] = cj;
    }
    std::printf("%-10s dim %2d  starts %3d/%3d  stage %d  J/(Nm) %.3g mm^2  %.2f s  %s  validation: %s\n",
                name.c_str(), prob.dim(), ms.starts_run, ms.starts_available, ms.stage, ms.normalized_cost, ms.time_s,
                nms.consistent ? "consistent" : "INCONSISTENT", vtxt.c_str());
    std::fflush(stdout);
    table << "| " << name << " | " << prob.dim() << " | " << Q.rows() << " x " << prob.coordinates.size() << " | "
          << ms.starts_run << " | " << ms.stage << " | " << ms.normalized_cost << " | " << ms.time_s << " | " << vtxt
          << " |\n";
    jm.push_back(j);
  }
  report["muscles"] = jm;
  report["time_s"] = {{"wall", total_wall}, {"cpu", total_cpu}};

  const std::string stem = model.name.empty() ? "model" : model.name;
  const fs::path osim = fs::path(opt.out_dir) / (stem + "_calibrated.osim");
  writeNgvCalibratedOsim(opt.model_file, calibrated, osim.string());
  report["calibrated_osim"] = osim.string();

  // The written model in the engine at the held-out configurations.
  if (vset) {
    json ej = json::object();
    engine_errors = engineValidation(osim.string(), *vset, fitted, ej);
    report["engine_validation_mean_abs_mm"] = ej;
  }
  std::ostringstream md;
  md << "# sinew calibrate --method ngv: " << opt.model_file << "\n\nstructure " << opt.structure << " (NGV), noise "
     << noise_rel << " rel + " << noise_abs << " mm, " << opt.algorithm << " (" << opt.gradient << " Jacobian), jobs "
     << opt.jobs << "\n\n"
     << table.str() << "\n";
  if (vset)
    addValidationSummary(report, md, {"Method", "ngv", opt.noise, "Engine", total_cpu, total_wall}, val_errors,
                         engine_errors);
  std::printf("time: %.2f s wall, %.2f s summed over solves; wrote %s\n", total_wall, total_cpu, opt.out_dir.c_str());
  writeText(fs::path(opt.out_dir) / "calibration.json", report.dump(1) + "\n");
  writeText(fs::path(opt.out_dir) / "summary.md", md.str());
  writeText(fs::path(opt.out_dir) / "cost_history.csv", hist.str());
  std::printf("wrote %s\n", report::writeCalibrationReport(opt.out_dir).c_str());  // apps/calibrate_report.hpp
  return 0;
}

}  // namespace sinew::calibration::tool
