// `sinew id`: the full arm26-style pipeline (kinematics, NGV muscle paths,
// inverse dynamics, muscle analysis, static optimization, joint reactions).
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <sinew/engine/pipeline.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/output_lock.hpp>
#include <sinew/models/storage.hpp>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include <sinew/data_path.hpp>

#include "cli_common.hpp"
#include "command.hpp"

namespace {

using sinew::app::parseLowpass;
using sinew::dataPath;

namespace fs = std::filesystem;
using nlohmann::json;

// Option values of `sinew id` (defaults as shown by --help).
struct IdArgs {
  std::string model_file = dataPath("arm26/arm26.osim");
  std::string motion_file = dataPath("arm26/arm26_InverseKinematics.mot");
  std::string reserves_file, external_loads_file, lowpass = "6", in_degrees, out_dir = "sinew_id_results", format = "sto";
  std::string criterion = "physiological", passive = "off", on = "child", in = "ground", joints = "all";
  std::optional<double> start, end;
  double exponent = 2;
  bool as_json = false, no_so = false;
  bool opensim_cylinders = false;
  bool lowpass_given = false;  ///< --lowpass on the command line (else a states file is not filtered)
};

// A states file (OpenSim 4 state paths with /speed columns) is used as OpenSim's
// AnalyzeTool uses a states_file: unfiltered, with its own speeds. Only when the
// user did not ask for a filter.
bool hasSpeedColumns(const sinew::models::Storage& motion) {
  for (const auto& l : motion.labels)
    if (l.size() > 6 && l.compare(l.size() - 6, 6, "/speed") == 0) return true;
  return false;
}

// Progress notes: stderr with --json (stdout is the JSON), else stdout.
void note(const IdArgs& a, const std::string& s) { std::fprintf(a.as_json ? stderr : stdout, "%s\n", s.c_str()); }

sinew::engine::PipelineOptions pipelineOptions(const IdArgs& a) {
  sinew::engine::PipelineOptions opt;
  opt.lowpass_hz = parseLowpass(a.lowpass);
  opt.start_time = a.start;
  opt.end_time = a.end;
  opt.physiological = a.criterion == "physiological";
  opt.passive = a.passive == "on";
  opt.exponent = a.exponent;
  opt.run_static_optimization = !a.no_so;
  opt.opensim_cylinders = a.opensim_cylinders;
  if (!(a.exponent >= 1)) throw sinew::app::UsageError("--exponent: expected p >= 1");
  opt.reactions.clear();
  const auto on_v = a.on == "child" ? sinew::engine::ReactionBody::Child : sinew::engine::ReactionBody::Parent;
  const auto in_v = a.in == "ground"  ? sinew::engine::ReactionFrame::Ground
                    : a.in == "child" ? sinew::engine::ReactionFrame::Child
                                      : sinew::engine::ReactionFrame::Parent;
  const std::string& joints = a.joints;
  for (size_t p = 0; p <= joints.size();) {
    const size_t q = std::min(joints.find(',', p), joints.size());
    if (q > p) opt.reactions.push_back({joints.substr(p, q - p), on_v, in_v});
    p = q + 1;
  }
  return opt;
}

// Largest |F| [N] per reaction joint (labels <joint>_fx, _fy, _fz, ... in groups of 9).
json peakReactions(const sinew::engine::PipelineResult& r) {
  json peaks = json::object();
  for (size_t c = 0; c + 2 < r.reactions.labels.size(); c += 9) {
    double peak = 0;
    for (const auto& row : r.reactions.data)
      peak = std::max(peak, std::sqrt(row[c] * row[c] + row[c + 1] * row[c + 1] + row[c + 2] * row[c + 2]));
    const std::string& l = r.reactions.labels[c];
    peaks[l.substr(0, l.size() - 3)] = peak;
  }
  return peaks;
}

// summary.json / --json, without timing_s.wall and files.
json summaryJson(const IdArgs& a, const sinew::engine::PipelineResult& r, bool degrees, const json& peaks) {
  json s;
  s["model"] = a.model_file;
  s["motion"] = a.motion_file;
  s["external_loads"] = a.external_loads_file.empty() ? json(nullptr) : json(a.external_loads_file);
  s["frames"] = r.frames;
  s["lowpass_hz"] = r.lowpass_hz ? json(*r.lowpass_hz) : json("none");
  s["in_degrees"] = degrees;
  s["opensim_cylinders"] = a.opensim_cylinders;
  s["static_optimization"] = {{"ran", r.so_ran},
                              {"criterion", a.criterion},
                              {"failed_frames", r.so_failure_times},
                              {"failure_messages", r.so_failure_messages}};
  if (!r.so_ran) s["static_optimization"]["note"] = "not run: reactions computed with zero muscle force";
  s["path_failures"] = r.path_failure_times;
  s["max_path_error"] = r.max_path_error;
  s["max_newton_iterations"] = r.max_newton_iterations;
  s["peak_reactions"] = peaks;
  json wa = json::array();
  for (const auto& as : r.assignments) wa.push_back(as.describe());
  s["wrap_assignments"] = wa;
  json skips = json::array();  // wrap objects skipped: a segment end point inside them (issue 24)
  for (const auto& k : r.wrap_skips)
    skips.push_back({{"muscle", k.muscle}, {"wrap_object", k.wrap_object}, {"frames", k.frames},
                     {"first_time", k.first_time}});
  s["wrap_skips"] = skips;
  s["warnings"] = r.warnings;
  s["out"] = a.out_dir;
  s["timing_s"] = {{"kinematics", r.timing.kinematics},
                   {"paths", r.timing.paths},
                   {"inverse_dynamics", r.timing.inverse_dynamics},
                   {"static_optimization", r.timing.static_optimization},
                   {"ipopt", r.timing.ipopt},
                   {"reactions", r.timing.reactions},
                   {"total", r.timing.total}};
  return s;
}

void printTextSummary(const IdArgs& a, const sinew::engine::PipelineResult& r, const json& peaks, double wall,
                      const std::vector<std::string>& files) {
  std::printf("sinew id: %s + %s\n", a.model_file.c_str(), a.motion_file.c_str());
  for (const auto& as : r.assignments) std::printf("  wrap: %s\n", as.describe().c_str());
  for (const auto& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
  std::printf("  frames: %d (%.7g .. %.7g s), low-pass %s\n", r.frames,
              r.inverse_dynamics.time.empty() ? 0.0 : r.inverse_dynamics.time.front(),
              r.inverse_dynamics.time.empty() ? 0.0 : r.inverse_dynamics.time.back(),
              r.lowpass_hz ? (std::to_string(*r.lowpass_hz) + " Hz").c_str() : "none");
  std::printf("  wrapping: %zu frame(s) with a non-converged path, max |eps| %.2e, max %d Newton iterations\n",
              r.path_failure_times.size(), r.max_path_error, r.max_newton_iterations);
  for (const auto& k : r.wrap_skips)
    std::printf("  wrap skipped: %s over %s in %d of %d frames (first at t = %.7g s): a path segment end point "
                "lies inside it (Wrapping_diagnostics column %s_skipped_%s)\n",
                k.muscle.c_str(), k.wrap_object.c_str(), k.frames, r.frames, k.first_time, k.muscle.c_str(),
                k.wrap_object.c_str());
  if (r.so_ran)
    std::printf("  static optimization (%s): %zu failed frame(s)\n", a.criterion.c_str(), r.so_failure_times.size());
  else
    std::printf("  static optimization: not run; reactions use zero muscle force\n");
  for (size_t k = 0; k < r.so_failure_times.size(); ++k)
    std::printf("    t = %.6f: %s\n", r.so_failure_times[k], r.so_failure_messages[k].c_str());
  for (auto it = peaks.begin(); it != peaks.end(); ++it)
    std::printf("  peak reaction %s: %.3f N\n", it.key().c_str(), it.value().get<double>());
  std::printf("  time: %.1f ms pipeline (paths %.1f, ID %.1f, SO %.1f [Ipopt %.1f], reactions %.1f), %.1f ms wall\n",
              1e3 * r.timing.total, 1e3 * r.timing.paths, 1e3 * r.timing.inverse_dynamics,
              1e3 * r.timing.static_optimization, 1e3 * r.timing.ipopt, 1e3 * r.timing.reactions, 1e3 * wall);
  std::printf("  wrote %zu files to %s\n", files.size(), a.out_dir.c_str());
}

// Everything after option parsing: read, run the pipeline, write, report.
int runId(const IdArgs& a) {
  const auto wall0 = std::chrono::steady_clock::now();
  // One writer per output folder (issue 24), from the start: a second run on the
  // same --out is refused before it does any work.
  const sinew::models::OutputDirLock lock(a.out_dir);
  if (lock.notice()) note(a, "notice: " + *lock.notice());
  sinew::engine::PipelineOptions opt = pipelineOptions(a);
  sinew::models::Model model = sinew::models::readOsim(a.model_file);
  if (!a.reserves_file.empty()) {  // CoordinateActuators -> reserves; Point/TorqueActuators join the model's
    sinew::models::ActuatorFile af = sinew::models::readActuatorFile(a.reserves_file, model);
    opt.reserves = std::move(af.coordinate);
    model.body_actuators.insert(model.body_actuators.end(), af.body.begin(), af.body.end());
  }
  if (!a.external_loads_file.empty()) {
    opt.external_loads = sinew::models::readExternalLoads(a.external_loads_file);
    sinew::models::checkExternalLoads(*opt.external_loads, model);
    note(a, "external loads: " + std::to_string(opt.external_loads->forces.size()) + " force(s) from " +
                a.external_loads_file);
  }
  // Degrees rule (models/io.hpp): --in-degrees, else the header's flag, else .mot = degrees, .sto = radians.
  const sinew::models::Motion m = sinew::models::readMotion(
      a.motion_file, a.in_degrees.empty() ? std::nullopt : std::optional<bool>(a.in_degrees == "yes"));
  const sinew::models::Storage& motion = m.table;
  const bool degrees = m.in_degrees;
  if (m.notice) note(a, "notice: " + *m.notice);
  if (!a.lowpass_given && hasSpeedColumns(motion)) {
    opt.lowpass_hz.reset();
    note(a, "notice: " + a.motion_file + " is a states file (/speed columns): used unfiltered with its own speeds, "
            "as OpenSim's tools use a states file (--lowpass N filters q and differentiates it instead)");
  }

  note(a, std::string("wrap cylinders: ") +
              (a.opensim_cylinders ? "OpenSim's one-sided quadrant and finite length (--opensim-cylinders)"
                                   : "quadrant as a start hint, infinite (default; --opensim-cylinders for OpenSim's rule)"));
  const auto r = sinew::engine::runPipeline(model, motion, degrees, opt);

  const json peaks = peakReactions(r);
  json s = summaryJson(a, r, degrees, peaks);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  s["timing_s"]["wall"] = wall;
  // Timings differ from run to run: stdout (--json) only, so result files are
  // byte-identical for identical inputs (docs/reliability.md).
  json file_summary = s;
  file_summary.erase("timing_s");
  file_summary["files"] = sinew::engine::pipelineOutputNames(r, a.format == "csv");
  const auto files = sinew::engine::writePipelineOutputs(r, a.out_dir, a.format == "csv", file_summary.dump(2));
  s["files"] = files;

  if (a.as_json) std::printf("%s\n", s.dump(2).c_str());
  else printTextSummary(a, r, peaks, wall, files);
  return r.so_failure_times.empty() && r.path_failure_times.empty() ? 0 : 3;
}

int run(int argc, char** argv) {
  CLI::App app("Inverse dynamics, muscle analysis, static optimization (Ipopt) and joint reactions "
               "with NGV muscle wrapping.\nsummary.json / --json keys: model, motion, frames, lowpass_hz, "
               "in_degrees, static_optimization (ran, failed_frames), path_failures, max_path_error, "
               "max_newton_iterations, peak_reactions {joint: max |F| [N]}, wrap_assignments, wrap_skips, warnings, "
               "timing_s {kinematics, paths, inverse_dynamics, static_optimization, ipopt, reactions, "
               "total, wall} (--json only, not in summary.json), files, out",
               argv[0]);
  IdArgs a;
  app.add_option("model,--model", a.model_file, "OpenSim model (.osim), positional or --model")->capture_default_str();
  app.add_option("--motion", a.motion_file, "coordinates (.mot/.sto)")->capture_default_str();
  app.add_option("--reserves", a.reserves_file, "reserve CoordinateActuators (e.g. arm26_Reserve_Actuators.xml)");
  app.add_option("--external-loads", a.external_loads_file,
                 "OpenSim ExternalLoads XML (ground reactions; its datafile relative to the XML)");
  app.add_option("--start", a.start, "first time [s]");
  app.add_option("--end", a.end, "last time [s]");
  app.add_option("--lowpass", a.lowpass, "low-pass cutoff for coordinates [Hz] or 'none'")->capture_default_str();
  app.add_option("--in-degrees", a.in_degrees, "yes|no: override the motion's angle unit")
      ->check(CLI::IsMember({"yes", "no"}));
  app.add_option("--out", a.out_dir, "output directory")->capture_default_str()->check(sinew::app::checkOutputPath);
  app.add_option("--format", a.format, "sto|csv")->check(CLI::IsMember({"sto", "csv"}))->capture_default_str();
  app.add_option("--criterion", a.criterion, "physiological|nonphysiological")
      ->check(CLI::IsMember({"physiological", "nonphysiological"}))->capture_default_str();
  app.add_option("--passive", a.passive, "on|off: passive fibre force in SO (default off, as OpenSim SO)")->check(CLI::IsMember({"on", "off"}));
  app.add_option("--exponent", a.exponent, "SO activation exponent p (>= 1)")->capture_default_str();
  app.add_flag("--no-so", a.no_so, "skip static optimization (reactions with zero muscle force)");
  app.add_option("--joints", a.joints, "reaction joints: all or j1,j2,...")->capture_default_str();
  app.add_option("--reactions-on", a.on, "child|parent")->check(CLI::IsMember({"child", "parent"}));
  app.add_option("--reactions-in", a.in, "ground|child|parent")->check(CLI::IsMember({"ground", "child", "parent"}));
  app.add_flag("--json", a.as_json, "print the summary as JSON on stdout");
  app.add_flag("--opensim-cylinders", a.opensim_cylinders,
               "WrapCylinder as OpenSim: one-sided by its quadrant, finite by its length (default: quadrant = start "
               "hint, infinite; smooth lengths)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return sinew::app::parseFailure(app, e);
  }
  a.lowpass_given = app.count("--lowpass") > 0;
  return runId(a);
}

const bool registered = sinew::app::registerCommand(
    {"id", "inverse dynamics + muscle analysis + static optimization + joint reactions", &run});

}  // namespace
