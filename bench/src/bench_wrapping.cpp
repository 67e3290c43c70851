// `sinew bench wrapping [--json] [--quick] [--csv PATH]`: the benchmarks of
// Scholz2015 Sec. 6 for the NGV solver (sinew::wrapping), the weaving-cylinders
// scene with its exact unrolled length, and Simbody 3.7's CablePath side by side.
// Figures and JSON keys: docs/benchmarks.md.
//
// Reference: A. Scholz, M. Sherman, I. Stavness, S. Delp, A. Kecskemethy, "A fast
// multi-obstacle muscle wrapping method using natural geodesic variations",
// Multibody System Dynamics 36 (2016) 195-219, doi:10.1007/s11044-015-9451-0.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sinew/models/io.hpp>

#include <sinew/bench/bench.hpp>
#include <sinew/bench/bench_cablepath.hpp>
#include <sinew/bench/bench_wrapping_ngv.hpp>
#include <sinew/bench/bench_wrapping_scenes.hpp>

namespace {

using nlohmann::json;
namespace sb = sinew::bench;
namespace w = sinew::wrapping;

// Figures quoted for comparison (Scholz2015).
constexpr double kPaperMaxError2 = 2.04e-9;    // Sec. 6.1, 2 iterations per step
constexpr double kPaperMeanError2 = 1.45e-10;  // Sec. 6.1
constexpr double kPaperMaxError1 = 1.31e-5;    // Sec. 6.1, 1 iteration per step
constexpr double kPaperMeanError1 = 4.69e-6;   // Sec. 6.1
constexpr double kPaperRtf1000 = 0.61;         // Table 1, 1000 analytic cylinders
constexpr double kPaperMaxError1000 = 5.4e-4;  // Sec. 6.3
// Upstream Simbody CableSpan on the weaving scene, this machine kind.
const std::vector<std::pair<int, double>> kCableSpanUsPerObstacle = {{1, 4.3}, {10, 6.2}, {50, 44.6}, {100, 152.6}};
// Targets.
constexpr double kTargetUsPerObstacleIteration = 1.0;  // at N = 1000
constexpr double kTargetSpeedup = 10.0;                // vs CablePath

struct Config {
  bool json_out = false;
  bool quick = false;
  std::string csv;  // Sec. 6.1 curves: written only when --csv is given (issue 23: no side effects)
  std::string json_file;  // also write the JSON here (tables still printed)
  int reps = 5;
  double cablepath_seconds_100 = 2.0;  // simulated time for CablePath at N = 100
};

// Write text to `path` atomically (temp file, then rename).
void writeFileAtomic(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path p(path);
  if (p.has_parent_path()) fs::create_directories(p.parent_path());
  sinew::models::writeTextFileAtomically(path, text);
}

json runJson(const sb::RunResult& r) {
  return {{"n", r.obstacles},
          {"steps", r.steps},
          {"sim_time_s", r.sim_time},
          {"reps", r.rep_seconds.size()},
          {"us_per_solve", r.us_per_solve},
          {"us_per_obstacle", r.us_per_solve / r.obstacles},
          {"us_per_solve_wall", r.us_per_solve_wall},
          {"us_per_solve_wall_step_median", r.us_per_solve_wall_step_median},
          {"mean_iterations", r.mean_iterations},
          {"us_per_obstacle_per_iteration",
           r.mean_iterations > 0 ? r.us_per_solve / r.obstacles / r.mean_iterations : 0.0},
          {"real_time_factor", r.real_time_factor},
          {"real_time_factor_wall", r.real_time_factor_wall},
          {"max_path_error", r.max_path_error},
          {"mean_path_error", r.mean_path_error},
          {"max_path_error_2", r.max_path_error_2},
          {"mean_path_error_2", r.mean_path_error_2},
          {"not_converged_steps", r.not_converged},
          {"failed_steps", r.failed},
          {"contact_events", r.contact_events},
          {"initial_length", r.initial_length},
          {"initial_iterations", r.initial_iterations}};
}

// ---- Sec. 6.1 accuracy --------------------------------------------------------
json accuracy(const Config& cfg) {
  const int steps = cfg.quick ? 50 : 500;  // 10 s at 0.02 s
  const double dt = 0.02;
  auto scene = [](double t, sb::SceneState& s) { sb::accuracyScene(t, s); };
  json out = {{"steps", steps}, {"dt", dt}};
  struct Row {
    double t, length, length_dot, err;
  };
  for (int iters : {2, 1}) {
    std::vector<Row> rows;
    sb::RunOptions opt;
    opt.steps = steps;
    opt.dt = dt;
    opt.iterations_per_step = iters;
    opt.tolerance = 0;  // exactly `iters` Newton iterations per step
    opt.reps = 1;
    opt.warmup_steps = 0;
    const sb::RunResult r = sb::runNgv(scene, opt, [&](int, const sb::SceneState& s, const w::PathProblem&,
                                                       const w::PathSolution& sol) {
      rows.push_back({s.t, sol.length, sol.length_dot, sol.path_error});
    });
    json j = runJson(r);
    if (iters == 2) {
      // Length and Eq. (81) rate curves, with a central difference of the length
      // as an independent check of the rate.
      std::string csv = "t,length,length_dot,length_dot_fd,path_error\n";
      double max_rate_diff = 0;
      char line[256];
      for (std::size_t k = 0; k < rows.size(); ++k) {
        double fd = NAN;
        if (k > 0 && k + 1 < rows.size()) {
          fd = (rows[k + 1].length - rows[k - 1].length) / (rows[k + 1].t - rows[k - 1].t);
          max_rate_diff = std::max(max_rate_diff, std::abs(fd - rows[k].length_dot));
        }
        char fd_text[32] = "";
        if (!std::isnan(fd)) std::snprintf(fd_text, sizeof fd_text, "%.15g", fd);
        std::snprintf(line, sizeof line, "%.4f,%.15g,%.15g,%s,%.6e\n", rows[k].t, rows[k].length,
                      rows[k].length_dot, fd_text, rows[k].err);
        csv += line;
      }
      if (!cfg.csv.empty()) {
        writeFileAtomic(cfg.csv, csv);
        j["csv"] = cfg.csv;
      }
      j["max_rate_vs_central_difference"] = max_rate_diff;
      out["two_iterations"] = j;
    } else {
      out["one_iteration"] = j;
    }
  }
  out["paper"] = {{"two_iterations_max", kPaperMaxError2},
                  {"two_iterations_mean", kPaperMeanError2},
                  {"one_iteration_max", kPaperMaxError1},
                  {"one_iteration_mean", kPaperMeanError1}};
  return out;
}

// ---- Sec. 6.3 speed (Table 1) ---------------------------------------------------
json speed(const Config& cfg) {
  const std::vector<int> ns = cfg.quick ? std::vector<int>{1, 10, 100} : std::vector<int>{1, 10, 100, 200, 500, 1000};
  const int steps = cfg.quick ? 50 : 2000;  // 40 s at 0.02 s
  json rows = json::array();
  for (int n : ns) {
    sb::RunOptions opt;
    opt.steps = steps;
    opt.dt = 0.02;
    opt.iterations_per_step = 1;
    opt.reps = cfg.quick ? 1 : cfg.reps;
    opt.warmup_steps = cfg.quick ? 10 : 100;
    const sb::RunResult r = sb::runNgv([n](double t, sb::SceneState& s) { sb::speedScene(n, t, s); }, opt);
    rows.push_back(runJson(r));
  }
  return {{"dt", 0.02}, {"iterations_per_step", 1}, {"rows", rows},
          {"paper", {{"n", 1000}, {"real_time_factor", kPaperRtf1000}, {"max_path_error", kPaperMaxError1000}}}};
}

// ---- Weaving cylinders vs exact unrolled length ------------------------------
json weaving(const Config& cfg) {
  const std::vector<int> ns =
      cfg.quick ? std::vector<int>{1, 10, 100} : std::vector<int>{1, 2, 5, 10, 20, 50, 100, 200, 1000};
  const int steps = cfg.quick ? 100 : 1000;  // 1 s (one period of the motion) at 1e-3 s
  json rows = json::array();
  for (int n : ns) {
    sb::RunOptions opt;
    opt.steps = steps;
    opt.dt = 1e-3;
    opt.iterations_per_step = 1;
    opt.reps = cfg.quick ? 1 : cfg.reps;
    opt.warmup_steps = cfg.quick ? 10 : 100;
    double max_err = 0;
    const sb::RunResult r = sb::runNgv(
        [n](double t, sb::SceneState& s) { sb::weavingScene(n, t, s); }, opt,
        [&](int, const sb::SceneState& s, const w::PathProblem&, const w::PathSolution& sol) {
          max_err = std::max(max_err, std::abs(sol.length - sb::exactParallelCylinderLength(s)));
        });
    json j = runJson(r);
    j["max_length_error"] = max_err;
    for (const auto& [cn, us] : kCableSpanUsPerObstacle)
      if (cn == n) {
        j["cablespan_us_per_obstacle"] = us;
        j["speedup_vs_cablespan"] = us / (r.us_per_solve / n);
      }
    rows.push_back(j);
  }
  return {{"dt", 1e-3}, {"iterations_per_step_max", 1}, {"rows", rows}};
}

// ---- Simbody CablePath side by side on the Sec. 6.3 scene --------------------
json cablepath(const Config& cfg) {
  const std::vector<int> ns = cfg.quick ? std::vector<int>{1, 10} : std::vector<int>{1, 10, 100};
  json rows = json::array();
  for (int n : ns) {
    const double dt = 0.02;
    const double sim = cfg.quick ? 0.2 : (n >= 100 ? cfg.cablepath_seconds_100 : 40.0);
    const int steps = static_cast<int>(std::lround(sim / dt));
    auto scene = [n](double t, sb::SceneState& s) { sb::speedScene(n, t, s); };

    // Reference: NGV converged to 1e-12 at every step (analytic geodesics: the exact
    // shortest path up to round-off), checked against the planar oracle at t = 0.
    std::vector<double> reference, ours;
    sb::RunOptions ref;
    ref.steps = steps;
    ref.dt = dt;
    ref.iterations_per_step = 0;  // iterate to convergence
    ref.tolerance = 1e-12;
    ref.reps = 1;
    ref.warmup_steps = 0;
    sb::runNgv(scene, ref, [&](int, const sb::SceneState&, const w::PathProblem&, const w::PathSolution& sol) {
      reference.push_back(sol.length);
    });
    sb::RunOptions opt = ref;
    opt.iterations_per_step = 1;
    opt.tolerance = 1e-10;
    opt.reps = cfg.quick ? 1 : cfg.reps;
    opt.warmup_steps = cfg.quick ? 5 : 50;
    const sb::RunResult r = sb::runNgv(scene, opt, [&](int, const sb::SceneState&, const w::PathProblem&,
                                                       const w::PathSolution& sol) { ours.push_back(sol.length); });

    // CablePath: same steps; its Newton iterates to its own tolerance every step.
    sb::SceneState s0, s;
    scene(0.0, s0);
    const double exact0 = sb::exactParallelCylinderLength(s0);
    std::vector<double> cp_lengths, cp_wall, cp_cpu;
    const int cp_reps = cfg.quick || n >= 10 ? 1 : 3;
    for (int rep = 0; rep < cp_reps; ++rep) {
      sb::CablePathBench cable(s0);
      double wall = 0, cpu = 0;
      for (int k = 0; k <= steps; ++k) {
        scene(k * dt, s);
        const double c0 = sb::threadCpuSeconds();
        const auto t0 = std::chrono::steady_clock::now();
        const double L = cable.solve(s);
        const double solve_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double solve_cpu = sb::threadCpuSeconds() - c0;
        if (k > 0) wall += solve_wall, cpu += solve_cpu;  // k = 0: CablePath's start from the hints
        if (rep == 0) cp_lengths.push_back(L);
      }
      cp_wall.push_back(wall);
      cp_cpu.push_back(cpu);
    }
    const double cp_us = 1e6 * sb::median(cp_cpu) / steps;
    const double cp_us_wall = 1e6 * sb::median(cp_wall) / steps;
    double diff = 0, err_cp = 0, err_ngv = 0;
    for (std::size_t k = 0; k < reference.size() && k < cp_lengths.size() && k < ours.size(); ++k) {
      diff = std::max(diff, std::abs(cp_lengths[k] - ours[k]));
      err_cp = std::max(err_cp, std::abs(cp_lengths[k] - reference[k]));
      err_ngv = std::max(err_ngv, std::abs(ours[k] - reference[k]));
    }
    rows.push_back({{"n", n},
                    {"steps", steps},
                    {"sim_time_s", sim},
                    {"cablepath_reps", cp_reps},
                    {"cablepath_us_per_solve", cp_us},
                    {"sinew_us_per_solve", r.us_per_solve},
                    {"cablepath_us_per_solve_wall", cp_us_wall},
                    {"sinew_us_per_solve_wall", r.us_per_solve_wall},
                    {"speedup", cp_us / r.us_per_solve},
                    {"speedup_wall", cp_us_wall / r.us_per_solve_wall},
                    {"max_length_difference", diff},
                    {"cablepath_max_length_error", err_cp},
                    {"sinew_max_length_error", err_ngv},
                    {"cablepath_length_error_t0", std::abs(cp_lengths.front() - exact0)},
                    {"sinew_length_error_t0", std::abs(reference.front() - exact0)}});
  }
  return {{"scene", "speed_6_3"}, {"dt", 0.02}, {"rows", rows}};
}

// ---- Reporting ------------------------------------------------------------------
json targets(const json& sp, const json& cp) {
  json t;
  const json* last = nullptr;
  for (const json& r : sp["rows"])
    if (r["n"] == 1000) last = &r;
  if (last) {
    const double v = (*last)["us_per_obstacle_per_iteration"];
    t["us_per_obstacle_per_iteration_n1000"] = {{"value", v}, {"target", kTargetUsPerObstacleIteration},
                                                 {"met", v <= kTargetUsPerObstacleIteration}};
  }
  // Scaling exponent: least-squares slope of log(us_per_solve) vs log(n) over
  // n >= 10 (1 = linear).
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int m = 0;
  for (const json& r : sp["rows"]) {
    if (r["n"].get<int>() < 10) continue;
    const double x = std::log(r["n"].get<double>()), y = std::log(r["us_per_solve"].get<double>());
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++m;
  }
  if (m >= 2) t["scaling_exponent"] = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  double min_speedup = INFINITY;
  bool accurate = true;
  for (const json& r : cp["rows"]) {
    min_speedup = std::min(min_speedup, r["speedup"].get<double>());
    accurate = accurate && r["sinew_max_length_error"].get<double>() <= r["cablepath_max_length_error"].get<double>();
  }
  if (!cp["rows"].empty())
    t["speedup_vs_cablepath_min"] = {{"value", min_speedup}, {"target", kTargetSpeedup},
                                     {"met", min_speedup >= kTargetSpeedup}, {"equal_or_better_accuracy", accurate}};
  return t;
}

void printTables(const json& j) {
  const json& a = j["accuracy_6_1"];
  std::printf("Sec. 6.1 accuracy (sphere r=0.08 + cylinder r=0.04, %d steps of %.2f s)\n", a["steps"].get<int>(),
              a["dt"].get<double>());
  std::printf("  %-14s %12s %12s %12s %12s   paper max / mean\n", "iterations", "max|eps|inf", "mean|eps|inf",
              "max|eps|2", "mean|eps|2");
  for (const char* key : {"two_iterations", "one_iteration"}) {
    const json& r = a[key];
    const bool two = std::string(key) == "two_iterations";
    std::printf("  %-14s %12.3e %12.3e %12.3e %12.3e   %.3g / %.3g\n", two ? "2 per step" : "1 per step",
                r["max_path_error"].get<double>(), r["mean_path_error"].get<double>(),
                r["max_path_error_2"].get<double>(), r["mean_path_error_2"].get<double>(),
                two ? kPaperMaxError2 : kPaperMaxError1, two ? kPaperMeanError2 : kPaperMeanError1);
  }
  std::printf("  Eq. (81) rate vs central difference of the length: max diff %.3e m/s; curves: %s\n\n",
              a["two_iterations"]["max_rate_vs_central_difference"].get<double>(),
              a["two_iterations"].value("csv", std::string("not written (--csv PATH)")).c_str());

  std::printf("Sec. 6.3 speed (Table 1): cylinders, 1 Newton iteration per step, dt 0.02 s\n");
  std::printf("  %6s %7s %9s %9s %11s %11s %12s %13s %12s %12s %7s\n", "N", "steps", "RTF", "RTF", "us/solve",
              "us/solve", "us/obstacle", "us/obst/iter", "max|eps|inf", "max|eps|2", "events");
  std::printf("  %6s %7s %9s %9s %11s %11s %12s %13s\n", "", "", "(cpu)", "(wall)", "(cpu)", "(wall)", "(cpu)",
              "(cpu)");
  for (const json& r : j["speed_6_3"]["rows"])
    std::printf("  %6d %7d %9.4f %9.4f %11.2f %11.2f %12.3f %13.3f %12.3e %12.3e %7d\n", r["n"].get<int>(),
                r["steps"].get<int>(), r["real_time_factor"].get<double>(), r["real_time_factor_wall"].get<double>(),
                r["us_per_solve"].get<double>(), r["us_per_solve_wall"].get<double>(),
                r["us_per_obstacle"].get<double>(), r["us_per_obstacle_per_iteration"].get<double>(),
                r["max_path_error"].get<double>(),
                r["max_path_error_2"].get<double>(), r["contact_events"].get<int>());
  std::printf("  paper (i7-2700K, 2011) N=1000: RTF %.2f, max |eps| %.1e\n\n", kPaperRtf1000, kPaperMaxError1000);

  std::printf("Weaving cylinders: dt 1e-3 s, at most 1 Newton iteration per step, vs exact unrolled length\n");
  std::printf("  %6s %7s %12s %12s %12s %14s %14s %12s\n", "N", "steps", "us/solve", "us/solve", "us/obstacle",
              "max|L-Lexact|", "CableSpan us/o", "max|eps|inf");
  std::printf("  %6s %7s %12s %12s %12s\n", "", "", "(cpu)", "(wall)", "(cpu)");
  for (const json& r : j["weaving"]["rows"])
    std::printf("  %6d %7d %12.2f %12.2f %12.3f %14.3e %14s %12.3e\n", r["n"].get<int>(), r["steps"].get<int>(),
                r["us_per_solve"].get<double>(), r["us_per_solve_wall"].get<double>(),
                r["us_per_obstacle"].get<double>(),
                r["max_length_error"].get<double>(),
                r.contains("cablespan_us_per_obstacle")
                    ? std::to_string(r["cablespan_us_per_obstacle"].get<double>()).substr(0, 6).c_str()
                    : "-",
                r["max_path_error"].get<double>());
  std::printf("\n");

  std::printf("Simbody 3.7 CablePath vs sinew on the Sec. 6.3 scene (reference: sinew converged to 1e-12)\n");
  std::printf("  %6s %7s %14s %12s %9s %14s %14s %14s\n", "N", "steps", "CablePath us", "sinew us", "speed-up",
              "max|dL|", "CablePath err", "sinew err");
  std::printf("  %6s %7s %14s %12s %9s\n", "", "", "(cpu)", "(cpu)", "(cpu)");
  for (const json& r : j["cablepath"]["rows"])
    std::printf("  %6d %7d %14.1f %12.2f %9.1f %14.3e %14.3e %14.3e\n", r["n"].get<int>(), r["steps"].get<int>(),
                r["cablepath_us_per_solve"].get<double>(), r["sinew_us_per_solve"].get<double>(),
                r["speedup"].get<double>(), r["max_length_difference"].get<double>(),
                r["cablepath_max_length_error"].get<double>(), r["sinew_max_length_error"].get<double>());
  std::printf("\nTargets: %s\n", j["targets"].dump().c_str());
}

int run(int argc, char** argv) {
  // `sinew bench wrapping --complex ...` is another spelling of the
  // `wrapping-complex` suite (Scholz2015 Sec. 6.2): forward the other arguments.
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) != "--complex") continue;
    for (const auto& suite : sinew::bench::benchSuites()) {
      if (suite.name != "wrapping-complex") continue;
      std::string prog = "sinew bench wrapping-complex";
      std::vector<char*> args{prog.data()};
      for (int k = 1; k < argc; ++k)
        if (k != i) args.push_back(argv[k]);
      return suite.run(int(args.size()), args.data());
    }
  }
  Config cfg;
  CLI::App app{"Scholz2015 Sec. 6 wrapping benchmarks, weaving cylinders, Simbody CablePath comparison",
               "sinew bench wrapping"};
  app.add_flag("--json", cfg.json_out, "print every figure as JSON on stdout (keys: docs/benchmarks.md)");
  app.add_flag("--quick", cfg.quick, "short smoke version (a few seconds)");
  app.add_option("--csv", cfg.csv, "also write the Sec. 6.1 length/rate curves to this CSV (default: not written)");
  app.add_option("--json-file", cfg.json_file, "also write the JSON figures to this file");
  app.add_option("--reps", cfg.reps, "timed repetitions per measurement (median reported)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  app.add_option("--cablepath-seconds", cfg.cablepath_seconds_100,
                 "simulated seconds for the CablePath N=100 run (it is slow)")
      ->check(CLI::Range(0.02, 40.0))
      ->capture_default_str();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }

  json j;
  j["suite"] = "wrapping";
  j["quick"] = cfg.quick;
  j["accuracy_6_1"] = accuracy(cfg);
  j["speed_6_3"] = speed(cfg);
  j["weaving"] = weaving(cfg);
  j["cablepath"] = cablepath(cfg);
  j["targets"] = targets(j["speed_6_3"], j["cablepath"]);
  if (!cfg.json_file.empty()) writeFileAtomic(cfg.json_file, j.dump(2) + "\n");
  if (cfg.json_out)
    std::cout << j.dump(2) << std::endl;
  else
    printTables(j);
  return 0;
}

}  // namespace

namespace sinew::bench {
BenchSuite wrappingSuite() {
  return {"wrapping", "NGV wrapping: Scholz2015 Sec. 6.1/6.3, weaving cylinders, Simbody CablePath", &run};
}
}  // namespace sinew::bench
