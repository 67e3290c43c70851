// `sinew bench calibrate [--json] [--quick] [--reps N] [--configs N] [--starts K] [--jobs J]`:
// cost of the obstacle-set calibration (Chen2025) on arm26, targets from the
// engine (NGV moment arms of the original model at N seeded configurations).
//
// Per muscle and structure (original, modified), medians over reps:
//   residual_us        one residual evaluation (doubles, N x m moment arms)
//   jacobian_analytic_us  one exact Jacobian (forward-mode Jets, Chen2025 Eqs. 2-4)
//   jacobian_swept_us  the same with the earlier double-cylinder scheme (every
//                      fixed-point sweep on Jets + 12), only for double-cylinder paths
//   jacobian_numeric_us   one forward-difference Jacobian (dim(p) + 1 residual
//                      evaluations, as Ceres' numeric diff does)
//   ratio_numeric_over_analytic   the paper's dim(p) + 1 claim per Jacobian
//   iteration_analytic_ms / iteration_numeric_ms: time per Ceres dogleg iteration
//                      from the same random start (solveFrom, 20 iterations)
// Whole model (original structure, noise-free, Chen2025 §II-C schedule with K
// starts per muscle, 0 = 14 dim(p), J threads): wall and summed solve time per
// muscle and in total, and the Eq. (17) validation error (median / max over all
// moment arms) on held-out configurations. --quick: 4 configurations, 1 rep,
// whole model with 2 starts and 5 iterations (smoke run for ctest).
// JSON keys: suite, configs, reps, load_average, muscles[] {muscle, structure, dim,
// residuals, residual_us, jacobian_analytic_us, jacobian_swept_us (or null),
// jacobian_numeric_us, ratio_numeric_over_analytic, iteration_analytic_ms,
// iteration_numeric_ms}, whole_model {starts, jobs, wall_s, cpu_s, muscles[]
// {muscle, dim, starts_run, stage, wall_s, normalized_cost_mm2}, validation_median_mm,
// validation_max_abs_mean_mm, target_wall_s}.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <sinew/calibration/calibrate.hpp>
#include <sinew/models/model.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <vector>

#include <sinew/bench/bench.hpp>
#include "calibrate_io.hpp"
#include <sinew/data_path.hpp>

namespace {

namespace cal = sinew::calibration;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

constexpr double kTargetWholeModelS = 30.0;  // target: whole-model calibration <= 30 s on 2 cores

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double loadAverage() {
  std::ifstream is("/proc/loadavg");
  double l = -1;
  is >> l;
  return l;
}

// Median time [s] of one call of f over reps repetitions of `inner` calls each.
template <class F>
double timeIt(F&& f, int reps, int inner) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    for (int i = 0; i < inner; ++i) f();
    t.push_back(since(t0) / inner);
  }
  return median(t);
}

int run(int argc, char** argv) {
  CLI::App app("Obstacle-set calibration cost (Chen2025) on arm26: residual, exact vs forward-difference "
               "Jacobian and solver iteration times against dim(p); whole-model calibration time and validation.",
               argv[0]);
  bool json_out = false, quick = false;
  int reps = 7, configs = 24, starts = 0, jobs = 2, inner = 0;
  std::string model_file = sinew::dataPath("arm26/arm26.osim");
  app.add_flag("--json", json_out, "print the figures as JSON");
  app.add_flag("--quick", quick, "smoke run: 4 configurations, 1 rep, tiny whole-model run");
  app.add_option("--reps", reps, "repetitions (median reported)")->check(CLI::Range(1, 1000));
  app.add_option("--configs", configs, "calibration configurations")->check(CLI::Range(1, 10000));
  app.add_option("--starts", starts, "whole model: starts per muscle (0 = 14 dim(p); -1 = skip)");
  app.add_option("--jobs", jobs, "whole model: threads")->check(CLI::Range(1, 64));
  app.add_option("--model", model_file, "model (.osim)");
  CLI11_PARSE(app, argc, argv);
  if (quick) reps = 1, configs = 4;
  inner = quick ? 1 : 5;

  const sinew::models::Model model = sinew::models::readOsim(model_file);
  const cal::Chain chain(model);
  int rejected = 0;
  const auto targets = sinew::calibration::tool::makeTargets(model, configs, 1, &rejected);
  const auto held = sinew::calibration::tool::makeTargets(model, quick ? 4 : 25, 1 + 7919, &rejected);

  json jm = json::array();
  for (auto kind : {cal::StructureKind::Original, cal::StructureKind::Modified}) {
    for (const auto& m : model.muscles) {
      const cal::MusclePath path = cal::buildMusclePath(
          model, chain, m.name, kind,
          kind == cal::StructureKind::Original ? sinew::calibration::tool::engineWrapSegments(model, m.name)
                                               : std::map<std::string, int>{});
      const cal::MuscleProblem prob = sinew::calibration::tool::makeProblem(path, chain, targets, 0, 0, 0);
      const int nres = static_cast<int>(prob.poses.size() * path.coordinates.size());
      const Eigen::VectorXd p = cal::randomInitialPoint(path, chain, 1, 0);
      std::vector<double> res(static_cast<size_t>(nres)), res2(res.size()),
          jac(static_cast<size_t>(nres) * static_cast<size_t>(path.dim));
      const double t_res = timeIt([&] { cal::evalResiduals(prob, p.data(), res.data(), nullptr); }, reps, inner * 4);
      const double t_jac = timeIt([&] { cal::evalResiduals(prob, p.data(), res.data(), jac.data()); }, reps, inner);
      const double t_num = timeIt(
          [&] {  // forward differences: f(p) and f(p + h e_j), j < dim
            cal::evalResiduals(prob, p.data(), res.data(), nullptr);
            Eigen::VectorXd q = p;
            for (int j = 0; j < path.dim; ++j) {
              const double h = 1e-6 * std::max(1.0, std::abs(p[j]));
              q[j] += h;
              cal::evalResiduals(prob, q.data(), res2.data(), nullptr);
              for (int i = 0; i < nres; ++i)
                jac[static_cast<size_t>(i) * static_cast<size_t>(path.dim) + static_cast<size_t>(j)] =
                    (res2[i] - res[i]) / h;
              q[j] = p[j];
            }
          },
          reps, inner);
      const bool two = std::any_of(path.segments.begin(), path.segments.end(),
                                   [](const cal::SegmentDef& s) { return s.cylinders.size() == 2; });
      json swept = nullptr;
      if (two) {
        cal::MuscleProblem old = prob;
        old.smoothing.implicit_fixed_point = false;
        swept = 1e6 * timeIt([&] { cal::evalResiduals(old, p.data(), res.data(), jac.data()); }, reps, inner);
      }
      double it_ms[2] = {0, 0};
      for (int g = 0; g < 2; ++g) {
        cal::SolveOptions so;
        so.gradient = g == 0 ? cal::Gradient::Analytic : cal::Gradient::Numeric;
        so.max_iterations = quick ? 3 : 20;
        std::vector<double> t;
        for (int r = 0; r < std::max(1, reps / 2); ++r) {
          const cal::SolveResult sr = cal::solveFrom(prob, p, so);
          t.push_back(1e3 * sr.time_s / std::max(1, sr.iterations));
        }
        it_ms[g] = median(t);
      }
      json row = {{"muscle", m.name},
                  {"structure", cal::toString(kind)},
                  {"dim", path.dim},
                  {"residuals", nres},
                  {"residual_us", 1e6 * t_res},
                  {"jacobian_analytic_us", 1e6 * t_jac},
                  {"jacobian_swept_us", swept},
                  {"jacobian_numeric_us", 1e6 * t_num},
                  {"ratio_numeric_over_analytic", t_num / t_jac},
                  {"iteration_analytic_ms", it_ms[0]},
                  {"iteration_numeric_ms", it_ms[1]}};
      if (!json_out)
        std::printf("%-9s %-8s dim %2d  residual %8.1f us  Jacobian: exact %9.1f us%s  fwd-diff %9.1f us  "
                    "ratio %5.2f (dim+1 = %2d)  iteration: exact %7.2f ms  fwd-diff %7.2f ms\n",
                    m.name.c_str(), cal::toString(kind), path.dim, 1e6 * t_res, 1e6 * t_jac,
                    two ? (" (swept " + std::to_string(static_cast<int>(swept.get<double>())) + " us)").c_str() : "",
                    1e6 * t_num, t_num / t_jac, path.dim + 1, it_ms[0], it_ms[1]);
      jm.push_back(row);
    }
  }

  json whole = nullptr;
  if (starts >= 0) {
    cal::MultiStartOptions mo;
    mo.starts = quick ? 2 : starts;
    mo.jobs = jobs;
    if (quick) mo.solve.max_iterations = 5, mo.final_max_iterations = 5;
    double wall = 0, cpu = 0;
    std::vector<double> val;
    json wm = json::array();
    const auto idle = sinew::calibration::tool::idleWrapObjects(model, targets);  // as `sinew calibrate` (drop)
    for (const auto& m : model.muscles) {
      const cal::MusclePath path = cal::buildMusclePath(model, chain, m.name, cal::StructureKind::Original,
                                                        sinew::calibration::tool::engineWrapSegments(model, m.name),
                                                        idle.count(m.name) ? idle.at(m.name) : std::set<std::string>{});
      const cal::MuscleProblem prob = sinew::calibration::tool::makeProblem(path, chain, targets, 0, 0, 0);
      const cal::MultiStartResult ms = cal::calibrateMultiStart(prob, mo);
      wall += ms.time_s;
      cpu += ms.cpu_time_s;
      const cal::MuscleProblem vp = sinew::calibration::tool::makeProblem(path, chain, held, 0, 0, 0);
      const cal::ValidationResult v = cal::validate(vp, ms.best.p);  // Eq. (17)
      for (Eigen::Index k = 0; k < v.mean_abs_mm.size(); ++k) val.push_back(v.mean_abs_mm[k]);
      wm.push_back({{"muscle", m.name}, {"dim", path.dim}, {"starts_run", ms.starts_run}, {"stage", ms.stage},
                    {"wall_s", ms.time_s}, {"normalized_cost_mm2", ms.normalized_cost}});
      if (!json_out)
        std::printf("whole model: %-9s dim %2d  starts %3d  stage %d  J/(Nm) %.3g mm^2  %.2f s wall\n", m.name.c_str(),
                    path.dim, ms.starts_run, ms.stage, ms.normalized_cost, ms.time_s);
    }
    whole = {{"starts", mo.starts}, {"jobs", jobs}, {"wall_s", wall}, {"cpu_s", cpu}, {"muscles", wm},
             {"validation_median_mm", median(val)},
             {"validation_max_abs_mean_mm", val.empty() ? 0.0 : *std::max_element(val.begin(), val.end())},
             {"target_wall_s", kTargetWholeModelS}};
    if (!json_out)
      std::printf("whole model: %.2f s wall, %.2f s summed solves (target <= %.0f s); validation median %.3g mm, "
                  "max %.3g mm\n",
                  wall, cpu, kTargetWholeModelS, whole["validation_median_mm"].get<double>(),
                  whole["validation_max_abs_mean_mm"].get<double>());
  }
  const double load = loadAverage();
  if (json_out) {
    std::cout << json{{"suite", "calibrate"}, {"configs", configs}, {"reps", reps}, {"load_average", load},
                      {"muscles", jm}, {"whole_model", whole}}
                     .dump(1)
              << "\n";
  } else {
    std::printf("load average (1 min) at the end: %.2f\n", load);
  }
  return 0;
}

}  // namespace

namespace sinew::bench {
BenchSuite calibrateSuite() {
  return {"calibrate", "obstacle-set calibration: exact vs forward-difference Jacobian vs dim(p), whole-model time", &run};
}
}  // namespace sinew::bench
