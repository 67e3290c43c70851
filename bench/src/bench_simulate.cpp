// `sinew bench simulate [--json] [--quick]`: real-time factors of the forward
// force-driven and muscle-driven simulations and the share of wall time spent in wrapping:
//   ribcage   data/scenes/ribcage.json (Scholz2015 Sec. 6.2 scene, force-driven)
//   pendulum  data/scenes/pendulum_cylinder.json
//   arm26     arm26.osim driven by the tutorial's SO controls as excitations, tendons as
//             the .osim says (elastic: fibre-length states), model default pose
// Each case runs --repeats times (default 3); the figures are medians. --quick runs
// 0.5 s of each, once. Wall times are steady-clock; the machine load of the moment
// enters them. arm26's "wrapping" share is the time in Engine::setFrame (NGV path
// solves and lengthening speeds), the rest is Simbody dynamics and the muscle model.
#include <sinew/forward/simulate.hpp>
#include <sinew/forward/simulate_muscles.hpp>
#include <sinew/models/model.hpp>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <vector>
#include <filesystem>
#include <string>

#include <sinew/bench/bench.hpp>
#include <sinew/forward/wrap_scene.hpp>

namespace {

std::string dataDir() {
  namespace fs = std::filesystem;
  if (const char* env = std::getenv("SINEW_DATA_DIR")) return env;
  if (fs::exists("data/scenes")) return "data";
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (fs::path p = exe.parent_path(); !p.empty() && p != p.root_path(); p = p.parent_path())
      if (fs::exists(p / "data" / "scenes")) return (p / "data").string();
  return "data";
}

// Runs `once` n times; returns the run with the median real-time factor, plus
// "repeats" and the min/max real-time factors.
nlohmann::json median(int n, const std::function<nlohmann::json()>& once) {
  std::vector<nlohmann::json> runs;
  for (int i = 0; i < n; ++i) runs.push_back(once());
  std::sort(runs.begin(), runs.end(), [](const nlohmann::json& a, const nlohmann::json& b) {
    return a["real_time_factor"].get<double>() < b["real_time_factor"].get<double>();
  });
  nlohmann::json m = runs[runs.size() / 2];
  m["repeats"] = n;
  m["real_time_factor_min"] = runs.front()["real_time_factor"];
  m["real_time_factor_max"] = runs.back()["real_time_factor"];
  return m;
}

nlohmann::json benchScene(const std::string& file, double end) {
  sinew::forward::SimSceneSpec spec = sinew::forward::readSimSceneFile(file, &sinew::forward::makeWrapShape);
  if (end > 0) spec.end_time = std::min(spec.end_time, spec.start_time + end);
  sinew::forward::SceneSystem sys(spec);
  const sinew::forward::SimRunStats st = sinew::forward::runScene(sys, sys.initialState(), nullptr);
  return {{"scene", file},
          {"sim_time", st.sim_time},
          {"wall_seconds", st.wall_seconds},
          {"real_time_factor", st.realTimeFactor()},
          {"steps_taken", st.steps_taken},
          {"steps_rejected", st.error_test_failures},
          {"wrap_solves", st.wrap.solves},
          {"wrap_newton_iterations", st.wrap.newton_iterations},
          {"wrap_unconverged_solves", st.wrap.failures},
          {"accepted_unconverged_paths", st.wrap.accepted_unconverged},
          {"wrap_share", st.wall_seconds > 0 ? st.wrap.seconds / st.wall_seconds : 0.0}};
}

nlohmann::json benchArm26(const std::string& data, double end) {
  using namespace sinew;
  const models::Model model = models::readOsim(data + "/arm26/arm26.osim");
  engine::Engine eng(model);
  const forward::MuscleSignals controls = forward::MuscleSignals::fromControlsXml(
      data + "/arm26/reference-opensim-tutorial/StaticOptimization/PhysiologicalResults/"
             "arm26_StaticOptimization_controls.xml",
      eng.muscleNames());
  Eigen::VectorXd q(eng.numCoordinates()), u = Eigen::VectorXd::Zero(eng.numCoordinates()), a = controls.at(0);
  for (int j = 0; j < eng.numCoordinates(); ++j) q[j] = eng.assembly().coordinates()[std::size_t(j)].default_value;
  forward::MuscleForwardOptions opt;
  opt.end_time = end;
  const forward::MuscleForwardResult r = forward::simulateMuscleDriven(eng, controls, q, u, a, opt);
  return {{"model", "arm26.osim"},
          {"sim_time", end},
          {"wall_seconds", r.wall_seconds},
          {"real_time_factor", r.wall_seconds > 0 ? end / r.wall_seconds : 0.0},
          {"steps", r.steps},
          {"steps_rejected", r.rejected},
          {"evaluations", r.evaluations},
          {"wrap_share", r.wall_seconds > 0 ? r.paths_seconds / r.wall_seconds : 0.0}};
}

int run(int argc, char** argv) {
  CLI::App app{"Real-time factors of the forward simulations", "sinew bench simulate"};
  bool json = false, quick = false;
  int repeats = 3;
  app.add_flag("--json", json, "machine-readable output");
  app.add_flag("--quick", quick, "0.5 s of simulated time per case, one run");
  app.add_option("--repeats", repeats, "runs per case (median reported)")->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  const std::string data = dataDir();
  const double end = quick ? 0.5 : -1;
  nlohmann::json out;
  const int n = quick ? 1 : repeats;
  out["pendulum"] = median(n, [&] { return benchScene(data + "/scenes/pendulum_cylinder.json", end); });
  out["ribcage"] = median(n, [&] { return benchScene(data + "/scenes/ribcage.json", end); });
  out["arm26"] = median(n, [&] { return benchArm26(data, quick ? 0.5 : 1.0); });
  if (json) {
    std::printf("%s\n", out.dump(2).c_str());
    return 0;
  }
  for (const char* k : {"pendulum", "ribcage"}) {
    const auto& r = out[k];
    std::printf("%-9s %6.3g s simulated in %7.3f s: RTF %8.3g, %d steps (%d rejected), wrapping %.1f%% of wall\n", k,
                r["sim_time"].get<double>(), r["wall_seconds"].get<double>(), r["real_time_factor"].get<double>(),
                r["steps_taken"].get<int>(), r["steps_rejected"].get<int>(), 100 * r["wrap_share"].get<double>());
  }
  const auto& a = out["arm26"];
  std::printf("%-9s %6.3g s simulated in %7.3f s: RTF %8.3g, %d steps (%d rejected), %d RHS evaluations, paths "
              "%.1f%% of wall\n",
              "arm26", a["sim_time"].get<double>(), a["wall_seconds"].get<double>(), a["real_time_factor"].get<double>(),
              a["steps"].get<int>(), a["steps_rejected"].get<int>(), a["evaluations"].get<int>(),
              100 * a["wrap_share"].get<double>());
  std::printf("(medians of %d runs)\n", n);
  return 0;
}

}  // namespace

namespace sinew::bench {
BenchSuite simulateSuite() {
  return {"simulate", "real-time factors of the forward simulations (ribcage scene, pendulum, arm26)", &run};
}
}  // namespace sinew::bench
