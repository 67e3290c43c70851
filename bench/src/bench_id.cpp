// `sinew bench id [--json] [--reps N] [--model M.osim] [--motion Q.mot] ...`:
// wall time per frame of the whole `sinew id` pipeline on arm26 and of each
// stage, repeated, medians reported:
//   kinematics  q, q̇, q̈ from the quintic splines (OpenSim preprocessing done once, outside)
//   paths       Engine::setFrame: 6 NGV-wrapped paths, lengths, speeds, exact moment arms
//   id          Engine::calcInverseDynamics
//   so          SO frame set-up (Thelen rigid-tendon forces) + the solve of all frames: the exact
//               per-frame QP (p = 2, so_qp.hpp), Ipopt for frames it leaves (--so-solver ipopt: all)
//   reactions   second pass as `sinew id` does it: setFrame (paths only), tensions,
//               residual mobility forces, calcJointReactions for every joint
// The stages are timed in this file's own loop (the same calls, in the same order, as
// engine::runPipeline); runPipeline itself (which also fills the output tables) is
// timed end to end as well: pipeline_ms / pipeline_timing_ms.
// plus the QP's and Ipopt's shares (time inside the QP pass / OptimizeTNLP) and the 121-frame total.
// JSON keys: suite, model, motion, frames, reps, ms_per_frame {total, kinematics,
// paths, id, so, qp, ipopt, reactions} (medians over reps), qp_frames, total_ms (median wall of
// all frames), total_cpu_ms (median thread CPU time), ipopt_share_of_total,
// ipopt_share_of_so, ipopt_calls, so_failed_frames, pipeline_ms (median wall of
// engine::runPipeline, kinematics preprocessing included), pipeline_timing_ms (its own
// PipelineTiming, median per field), target_ms_per_frame (0.5), target_total_ms (100).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <sinew/bench/bench.hpp>
#include "bench_id_scaling.hpp"
#include <sinew/data_path.hpp>
#include "sinew/engine/engine.hpp"
#include "sinew/engine/joint_reactions.hpp"
#include "sinew/engine/kinematics.hpp"
#include "sinew/engine/pipeline.hpp"
#include "sinew/engine/static_optimization.hpp"
#include "sinew/models/external_loads.hpp"
#include "sinew/models/io.hpp"
#include "sinew/models/model.hpp"
#include "sinew/models/storage.hpp"

namespace {

using sinew::dataPath;

namespace fs = std::filesystem;
namespace se = sinew::engine;
using Clock = std::chrono::steady_clock;

constexpr double kTargetMsPerFrame = 0.5;  // target of the id pipeline per frame
constexpr double kTargetTotalMs = 100.0;   // 121 arm26 frames

double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double threadCpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct RepTiming {
  double kinematics = 0, paths = 0, id = 0, so = 0, qp = 0, ipopt = 0, reactions = 0, total = 0, cpu = 0;
  // Thread CPU time per pass (a CPU clock read costs µs here, too much per frame).
  double cpu_frames = 0, cpu_so_solve = 0, cpu_reactions = 0;
  int ipopt_calls = 0, failed = 0, qp_frames = 0;
};

struct Pipeline {
  const sinew::models::Model& model;
  se::Engine engine;
  se::CoordinateTrajectories kin;
  std::vector<double> times;
  std::vector<se::ResolvedReaction> reactions;
  std::vector<sinew::muscles::RigidTendonMuscle> params;  // Thelen or Millard curves per muscle type
  se::SOMuscleForceOptions force_options;
  se::SOOptions so_options;

  // One full run over all frames, timed per stage.
  RepTiming run() {
    RepTiming t;
    const int nf = static_cast<int>(times.size());
    const int nm = engine.numMuscles();
    const int nc = engine.numCoordinates();
    const double cpu0 = threadCpuSeconds();
    const auto t_all = Clock::now();

    se::SOProblem so = se::makeSOProblem(model, engine.coordinateNames(), {});
    so.frames.resize(nf);
    std::vector<Eigen::VectorXd> Q(nf), QD(nf), QDD(nf);
    Eigen::VectorXd tau(nc);
    for (int k = 0; k < nf; ++k) {
      auto t0 = Clock::now();
      kin.eval(times[k], Q[k], QD[k], QDD[k]);
      t.kinematics += since(t0);
      t0 = Clock::now();
      engine.setFrame(times[k], Q[k], QD[k]);
      t.paths += since(t0);
      t0 = Clock::now();
      engine.calcInverseDynamics(QDD[k], tau);
      t.id += since(t0);
      t0 = Clock::now();
      se::SOFrame& f = so.frames[k];
      f.time = times[k];
      f.tau = tau;
      f.R = engine.momentArms();
      se::setSOMuscleForces(params, so.muscle_names, engine.muscleLengths(), engine.muscleLengtheningSpeeds(),
                            force_options, f);
      t.so += since(t0);
    }
    const double cpu1 = threadCpuSeconds();
    t.cpu_frames = cpu1 - cpu0;
    auto t0 = Clock::now();
    const se::SOResult res = se::solveStaticOptimization(so, so_options);
    t.so += since(t0);
    const double cpu2 = threadCpuSeconds();
    t.cpu_so_solve = cpu2 - cpu1;
    t.ipopt = res.ipopt_seconds;
    t.qp = res.qp_seconds;
    t.qp_frames = res.qp_frames;
    t.ipopt_calls = res.ipopt_calls;
    t.failed = static_cast<int>(res.failed_frames.size());

    t0 = Clock::now();
    Eigen::VectorXd loads, residual(nc), force(nm);
    for (int k = 0; k < nf; ++k) {
      engine.setFrame(times[k], Q[k], QD[k], /*with_kinematics=*/false);  // R of frame k is in so.frames[k]
      force = res.frames[k].ok ? res.frames[k].force : Eigen::VectorXd::Zero(nm);
      engine.setMuscleTensions(force);
      residual = so.frames[k].tau - so.frames[k].R * force;
      engine.setMobilityForces(residual);
      se::calcJointReactions(engine, reactions, loads);
    }
    t.reactions = since(t0);
    t.total = since(t_all);
    const double cpu3 = threadCpuSeconds();
    t.cpu_reactions = cpu3 - cpu2;
    t.cpu = cpu3 - cpu0;
    return t;
  }
};

// Gait models (ground reactions, residual actuators, a time range): the whole
// engine::runPipeline as `sinew id` runs it, per frame and per stage from its own
// PipelineTiming, medians over reps (the stage loop above has no loads). With
// --so-solver both, each rep runs the default solver (exact QP) and then Ipopt
// alone, so the two are measured under the same machine load.
constexpr int kPipeFields = 8;
const char* const kPipeNames[kPipeFields] = {"kinematics", "paths",     "inverse_dynamics", "static_optimization",
                                             "qp",         "ipopt",     "reactions",        "total"};

struct PipelineSeries {
  std::vector<double> fields[kPipeFields], wall;
  se::PipelineResult last;

  void add(const se::PipelineResult& r, double wall_s) {
    const se::PipelineTiming& pt = r.timing;
    const double f[kPipeFields] = {pt.kinematics, pt.paths, pt.inverse_dynamics, pt.static_optimization,
                                   pt.so_qp,      pt.ipopt, pt.reactions,        pt.total};
    for (int i = 0; i < kPipeFields; ++i) fields[i].push_back(f[i]);
    wall.push_back(wall_s);
    last = r;
  }
  nlohmann::json summary() const {
    const double nf = std::max(1, last.frames);
    nlohmann::json j, per;
    for (int i = 0; i < kPipeFields; ++i) per[kPipeNames[i]] = 1e3 * median(fields[i]) / nf;
    std::vector<double> share_ipopt, share_qp;
    for (size_t r = 0; r < wall.size(); ++r) {
      share_qp.push_back(fields[4][r] / fields[7][r]);
      share_ipopt.push_back(fields[5][r] / fields[7][r]);
    }
    j["ms_per_frame"] = per;
    j["qp_share_of_total"] = median(share_qp);
    j["ipopt_share_of_total"] = median(share_ipopt);
    j["pipeline_ms"] = 1e3 * median(wall);
    j["qp_frames"] = last.so_qp_frames;
    j["so_failed_frames"] = last.so_failure_times.size();
    j["path_failed_frames"] = last.path_failure_times.size();
    j["max_newton_iterations"] = last.max_newton_iterations;
    return j;
  }
};

void printPipelineSeries(const char* title, const nlohmann::json& s, int frames) {
  const auto& per = s["ms_per_frame"];
  std::printf(" %s\n", title);
  for (int i = 0; i < kPipeFields; ++i) {
    const std::string n = kPipeNames[i];
    if (n == "qp") {
      std::printf("  %-20s %8.4f ms/frame   (%.0f%% of total; exact QP solved %d of %d frames)\n", "qp",
                  per["qp"].get<double>(), 100 * s["qp_share_of_total"].get<double>(), s["qp_frames"].get<int>(),
                  frames);
    } else if (n == "ipopt") {
      std::printf("  %-20s %8.4f ms/frame   (%.0f%% of total)\n", "ipopt", per["ipopt"].get<double>(),
                  100 * s["ipopt_share_of_total"].get<double>());
    } else {
      std::printf("  %-20s %8.4f ms/frame\n", kPipeNames[i], per[n].get<double>());
    }
  }
  std::printf("  SO failed frames: %d, path failures: %d, max Newton iterations %d\n",
              s["so_failed_frames"].get<int>(), s["path_failed_frames"].get<int>(),
              s["max_newton_iterations"].get<int>());
}

int runPipelineMode(const sinew::models::Model& model, const std::string& model_file, const std::string& motion_file,
                    const se::PipelineOptions& popt, int reps, const std::string& so_solver, bool json_out) {
  const sinew::models::Motion motion = sinew::models::readMotion(motion_file, std::nullopt);
  se::PipelineOptions opt_default = popt, opt_ipopt = popt;
  opt_default.so_ipopt_only = so_solver == "ipopt";
  opt_ipopt.so_ipopt_only = true;
  const bool both = so_solver == "both";
  se::runPipeline(model, motion.table, motion.in_degrees, opt_default);  // warm-up
  if (both) se::runPipeline(model, motion.table, motion.in_degrees, opt_ipopt);
  PipelineSeries main_series, ipopt_series;
  for (int r = 0; r < reps; ++r) {
    auto t0 = Clock::now();
    se::PipelineResult res = se::runPipeline(model, motion.table, motion.in_degrees, opt_default);
    main_series.add(res, since(t0));
    if (!both) continue;
    t0 = Clock::now();
    res = se::runPipeline(model, motion.table, motion.in_degrees, opt_ipopt);
    ipopt_series.add(res, since(t0));
  }
  const int frames = main_series.last.frames;
  nlohmann::json j = main_series.summary();
  j["suite"] = "id";
  j["mode"] = "pipeline";
  j["model"] = model_file;
  j["motion"] = motion_file;
  j["frames"] = frames;
  j["muscles"] = model.muscles.size();
  j["wrap_objects"] = model.wrap_objects.size();
  j["reps"] = reps;
  j["so_solver"] = so_solver == "ipopt" ? "ipopt" : "auto";
  if (both) j["ipopt_only"] = ipopt_series.summary();
  if (json_out) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::printf("sinew bench id: %s, %d frames, %zu muscles, %zu wrap objects, %d reps (medians of engine::runPipeline)\n",
              fs::path(model_file).filename().c_str(), frames, model.muscles.size(), model.wrap_objects.size(), reps);
  printPipelineSeries(so_solver == "ipopt" ? "SO by Ipopt alone:" : "SO by the exact QP (Ipopt for frames it leaves):",
                      j, frames);
  if (both) {
    printPipelineSeries("SO by Ipopt alone (same reps, interleaved):", j["ipopt_only"], frames);
    std::printf("  whole pipeline: %.4f vs %.4f ms/frame (QP vs Ipopt)\n", j["ms_per_frame"]["total"].get<double>(),
                j["ipopt_only"]["ms_per_frame"]["total"].get<double>());
  }
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app("Median wall time per frame of the sinew id pipeline (arm26) and of each stage; Ipopt's share.",
               argv[0]);
  bool json_out = false;
  int reps = 20;
  int frames_per_block = 0;
  std::string model_file = dataPath("arm26/arm26.osim");
  std::string motion_file = dataPath("arm26/arm26_InverseKinematics_tutorial.mot");
  std::string criterion = "physiological", passive = "off", so_solver = "auto";
  app.add_flag("--json", json_out, "print the figures as JSON");
  app.add_option("--reps", reps, "repetitions (median reported)")->check(CLI::Range(1, 10000));
  app.add_option("--model", model_file, "model (.osim)");
  app.add_option("--motion", motion_file, "motion (.mot, degrees)");
  app.add_option("--frames-per-block", frames_per_block, "SO frames per Ipopt NLP (0 = all)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--criterion", criterion, "physiological|nonphysiological")
      ->check(CLI::IsMember({"physiological", "nonphysiological"}));
  app.add_option("--passive", passive, "on|off: passive fibre force in SO")->check(CLI::IsMember({"on", "off"}));
  app.add_option("--so-solver", so_solver,
                 "auto|ipopt|both: SO by the exact QP (exponent 2; Ipopt for frames it leaves) or by Ipopt alone; "
                 "both (gait mode): the two interleaved, rep by rep")
      ->check(CLI::IsMember({"auto", "ipopt", "both"}));
  std::string loads_file, reserves_file;
  std::optional<double> start, end;
  app.add_option("--external-loads", loads_file, "ExternalLoads XML (runs engine::runPipeline as sinew id does)");
  app.add_option("--reserves", reserves_file, "actuator file (reserves / residuals), as sinew id --reserves");
  app.add_option("--start", start, "first time [s]");
  app.add_option("--end", end, "last time [s]");
  std::vector<int> scaling_frames;
  bool with_so = false;
  app.add_option("--frames", scaling_frames,
                 "scaling mode: ms per frame for each N of the motion repeated to N frames (e.g. "
                 "100,1000,10000,100000; SO off unless --with-so; bench_id_scaling.cpp)")
      ->delimiter(',')
      ->check(CLI::Range(6, 10000000));
  app.add_flag("--with-so", with_so, "scaling mode: run static optimization too");
  CLI11_PARSE(app, argc, argv);

  if (!scaling_frames.empty()) {
    if (app.count("--motion") == 0) motion_file = dataPath("arm26/arm26_InverseKinematics.mot");
    return sinew::bench::runIdScaling(sinew::models::readOsim(model_file), motion_file, scaling_frames,
                                      app.count("--reps") ? reps : 1, with_so, json_out);
  }

  if (!loads_file.empty() || !reserves_file.empty() || start || end) {
    se::PipelineOptions popt;
    popt.physiological = criterion == "physiological";
    popt.passive = passive == "on";
    popt.start_time = start;
    popt.end_time = end;
    sinew::models::Model m = sinew::models::readOsim(model_file);
    if (!loads_file.empty()) popt.external_loads = sinew::models::readExternalLoads(loads_file);
    if (!reserves_file.empty()) {
      const sinew::models::ActuatorFile f = sinew::models::readActuatorFile(reserves_file, m);
      popt.reserves = f.coordinate;
      m.body_actuators.insert(m.body_actuators.end(), f.body.begin(), f.body.end());  // as sinew id --reserves
    }
    return runPipelineMode(m, model_file, motion_file, popt, reps, so_solver, json_out);
  }

  const sinew::models::Model model = sinew::models::readOsim(model_file);
  const sinew::models::Storage motion = sinew::models::readStorage(motion_file);
  se::Engine engine_probe(model);
  const std::vector<std::string>& coords = engine_probe.coordinateNames();
  std::vector<bool> rotational;
  for (const auto& c : engine_probe.assembly().coordinates()) rotational.push_back(c.rotational);
  const bool in_degrees = motion.in_degrees.value_or(true);

  Pipeline p{model, se::Engine(model), se::CoordinateTrajectories(motion, coords, rotational, in_degrees), {}, {}, {}, {},
             {}};
  p.times = p.kin.sampleTimes();
  p.reactions = se::resolveReactions(p.engine, {{"all", se::ReactionBody::Child, se::ReactionFrame::Ground}});
  p.params = se::rigidTendonMuscles(model);
  p.force_options.criterion =
      criterion == "physiological" ? se::SOCriterion::Physiological : se::SOCriterion::Nonphysiological;
  p.force_options.passive = passive == "on";
  p.so_options.frames_per_block = frames_per_block;
  if (so_solver == "ipopt") p.so_options.solver = se::SOSolver::Ipopt;

  p.run();  // warm-up: path warm starts, allocations, Ipopt/MUMPS libraries paged in
  std::vector<RepTiming> runs;
  for (int r = 0; r < reps; ++r) runs.push_back(p.run());

  // engine::runPipeline end to end (as `sinew id` runs it, without writing files).
  se::PipelineOptions popt;
  popt.physiological = p.force_options.criterion == se::SOCriterion::Physiological;
  popt.passive = p.force_options.passive;
  popt.so_ipopt_only = so_solver == "ipopt";
  std::vector<double> pipe_wall, pipe_fields[7];
  const int pipe_reps = std::max(1, reps / 2);
  se::runPipeline(model, motion, in_degrees, popt);  // warm-up
  for (int r = 0; r < pipe_reps; ++r) {
    const auto t0 = Clock::now();
    const se::PipelineResult pr = se::runPipeline(model, motion, in_degrees, popt);
    pipe_wall.push_back(since(t0));
    const se::PipelineTiming& pt = pr.timing;
    const double f[7] = {pt.kinematics, pt.paths, pt.inverse_dynamics, pt.static_optimization,
                         pt.ipopt,      pt.reactions, pt.total};
    for (int i = 0; i < 7; ++i) pipe_fields[i].push_back(f[i]);
  }

  const double nf = static_cast<double>(p.times.size());
  auto med = [&](double RepTiming::*field) {
    std::vector<double> v;
    for (const auto& r : runs) v.push_back(r.*field);
    return median(v);
  };
  auto perFrameMs = [&](double RepTiming::*field) { return 1e3 * med(field) / nf; };
  std::vector<double> share_total, share_so;
  for (const auto& r : runs) {
    share_total.push_back(r.ipopt / r.total);
    share_so.push_back(r.ipopt / r.so);
  }
  nlohmann::json j;
  j["suite"] = "id";
  j["model"] = model_file;
  j["motion"] = motion_file;
  j["frames"] = p.times.size();
  j["reps"] = reps;
  j["criterion"] = criterion;
  j["passive"] = passive;
  j["frames_per_block"] = frames_per_block;
  j["ms_per_frame"] = {{"total", perFrameMs(&RepTiming::total)},     {"kinematics", perFrameMs(&RepTiming::kinematics)},
                       {"paths", perFrameMs(&RepTiming::paths)},     {"id", perFrameMs(&RepTiming::id)},
                       {"so", perFrameMs(&RepTiming::so)},           {"qp", perFrameMs(&RepTiming::qp)},
                       {"ipopt", perFrameMs(&RepTiming::ipopt)},
                       {"reactions", perFrameMs(&RepTiming::reactions)}};
  j["cpu_ms_per_frame"] = {{"total", perFrameMs(&RepTiming::cpu)},
                           {"frames_pass", perFrameMs(&RepTiming::cpu_frames)},
                           {"so_solve", perFrameMs(&RepTiming::cpu_so_solve)},
                           {"reactions", perFrameMs(&RepTiming::cpu_reactions)}};
  j["total_ms"] = 1e3 * med(&RepTiming::total);
  j["total_cpu_ms"] = 1e3 * med(&RepTiming::cpu);
  j["ipopt_share_of_total"] = median(share_total);
  j["ipopt_share_of_so"] = median(share_so);
  j["ipopt_calls"] = runs.back().ipopt_calls;
  j["qp_frames"] = runs.back().qp_frames;
  j["so_solver"] = so_solver;
  j["so_failed_frames"] = runs.back().failed;
  j["pipeline_ms"] = 1e3 * median(pipe_wall);
  j["pipeline_reps"] = pipe_reps;
  {
    const char* names[7] = {"kinematics", "paths", "inverse_dynamics", "static_optimization",
                            "ipopt",      "reactions", "total"};
    nlohmann::json pt;
    for (int i = 0; i < 7; ++i) pt[names[i]] = 1e3 * median(pipe_fields[i]);
    j["pipeline_timing_ms"] = pt;
  }
  j["target_ms_per_frame"] = kTargetMsPerFrame;
  j["target_total_ms"] = kTargetTotalMs;
  if (json_out) {
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  const auto& m = j["ms_per_frame"];
  std::printf("sinew bench id: %s, %d frames, %d reps (medians, wall clock)\n", fs::path(model_file).filename().c_str(),
              static_cast<int>(nf), reps);
  std::printf("  %-11s %8.4f ms/frame   (target <= %.1f)\n", "total", m["total"].get<double>(), kTargetMsPerFrame);
  for (const char* s : {"kinematics", "paths", "id", "so", "reactions"})
    std::printf("  %-11s %8.4f ms/frame\n", s, m[s].get<double>());
  std::printf("  %-11s %8.4f ms/frame   (exact QP: %d of %d frames)\n", "qp", m["qp"].get<double>(),
              j["qp_frames"].get<int>(), static_cast<int>(nf));
  std::printf("  %-11s %8.4f ms/frame   (%.0f%% of total, %.0f%% of SO; %d Ipopt call(s))\n", "ipopt",
              m["ipopt"].get<double>(), 100 * j["ipopt_share_of_total"].get<double>(),
              100 * j["ipopt_share_of_so"].get<double>(), j["ipopt_calls"].get<int>());
  std::printf("  %d frames: %.2f ms wall, %.2f ms thread CPU   (target < %.0f ms)\n", static_cast<int>(nf),
              j["total_ms"].get<double>(), j["total_cpu_ms"].get<double>(), kTargetTotalMs);
  const auto& c = j["cpu_ms_per_frame"];
  std::printf("  thread CPU ms/frame: total %.4f = frames pass (kinematics+paths+id+SO set-up) %.4f"
              " + SO solve %.4f + reactions %.4f\n",
              c["total"].get<double>(), c["frames_pass"].get<double>(), c["so_solve"].get<double>(),
              c["reactions"].get<double>());
  std::printf("  engine::runPipeline end to end: %.2f ms wall (%.4f ms/frame; its own total %.2f ms, Ipopt %.2f ms)\n",
              j["pipeline_ms"].get<double>(), j["pipeline_ms"].get<double>() / nf,
              j["pipeline_timing_ms"]["total"].get<double>(), j["pipeline_timing_ms"]["ipopt"].get<double>());
  if (j["so_failed_frames"].get<int>() > 0)
    std::printf("  warning: %d SO frame(s) failed\n", j["so_failed_frames"].get<int>());
  return 0;
}

}  // namespace

namespace sinew::bench {
BenchSuite idSuite() { return {"id", "sinew id pipeline per frame and per stage (arm26)", &run}; }
}  // namespace sinew::bench
