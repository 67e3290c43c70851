// Batch report: reading OUT/summary.json and the per-trial tables back.
#include <sinew/report/errors.hpp>

#include "batch_report_internal.hpp"

#include <sinew/models/io.hpp>
#include <sinew/models/json_read.hpp>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>

namespace sinew::report::detail {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// The file in `dir` whose name ends with `suffix` (model-name prefixed tables), or "".
fs::path findEnding(const fs::path& dir, const std::string& suffix) {
  std::vector<fs::path> hits;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.size() >= suffix.size() && n.compare(n.size() - suffix.size(), suffix.size(), suffix) == 0)
      hits.push_back(e.path());
  }
  std::sort(hits.begin(), hits.end());
  return hits.empty() ? fs::path() : hits.front();
}

TrialResult::Status statusFrom(const std::string& s, const std::string& where) {
  if (s == "ok" || s == "solver-failures") return TrialResult::Status::Ok;  // the counts say which
  if (s == "skipped") return TrialResult::Status::Skipped;
  if (s == "failed") return TrialResult::Status::Failed;
  throw ReportError(where + ": unknown trial status '" + s + "'");
}

void readTables(const fs::path& dir, ReportTrial& rt) {
  auto note = [&](const std::string& what) { rt.notes.push_back(rt.result.trial.id + ": " + what); };
  try {
    rt.reactions = models::readStorage((dir / "JointReaction_ReactionLoads.sto").string());
    rt.has_data = true;
  } catch (const std::exception& e) {
    note(std::string("no reaction table (") + e.what() + ")");
    return;
  }
  if (const fs::path p = findEnding(dir, "StaticOptimization_activation.sto"); !p.empty()) {
    try {
      rt.activation = models::readStorage(p.string());
    } catch (const std::exception& e) {
      note(e.what());
    }
  }
  if (const fs::path p = findEnding(dir, "MuscleAnalysis_Length.sto"); !p.empty()) {
    try {
      rt.muscles = models::readStorage(p.string()).labels;
    } catch (const std::exception& e) {
      note(e.what());
    }
  }
  std::vector<fs::path> arms;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.find("MuscleAnalysis_MomentArm_") != std::string::npos && e.path().extension() == ".sto")
      arms.push_back(e.path());
  }
  std::sort(arms.begin(), arms.end());
  for (const auto& p : arms) {
    try {
      models::Storage s = models::readStorage(p.string());
      const std::string n = p.stem().string();
      s.name = n.substr(n.find("MuscleAnalysis_MomentArm_") + std::string("MuscleAnalysis_MomentArm_").size());
      rt.moment_arms.push_back(std::move(s));
    } catch (const std::exception& e) {
      note(e.what());
    }
  }
  // Coordinate values for "moment arm vs angle": the trial's motion file (per-trial summary.json).
  try {
    const json s = models::readJsonFile((dir / "summary.json").string());
    const std::string motion = s.at("motion").get<std::string>();
    rt.motion_in_degrees = s.value("in_degrees", true);
    rt.motion = models::readStorage(motion);
  } catch (const std::exception& e) {
    note(std::string("motion file not readable, no moment-arm curves (") + e.what() + ")");
  }
}

}  // namespace

double sampleAt(const models::Storage& s, int c, double t) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (c < 0 || s.time.empty()) return nan;
  const double eps = 1e-9;
  if (t < s.time.front() - eps || t > s.time.back() + eps) return nan;
  const auto it = std::lower_bound(s.time.begin(), s.time.end(), t);
  const size_t k = static_cast<size_t>(it - s.time.begin());
  if (k == 0) return s.data[0][c];
  if (k >= s.time.size()) return s.data.back()[c];
  const double t0 = s.time[k - 1], t1 = s.time[k];
  if (std::abs(t1 - t) < eps) return s.data[k][c];
  const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 0;
  return (1 - w) * s.data[k - 1][c] + w * s.data[k][c];
}

std::vector<ReportTrial> readReportTrials(const fs::path& out, const fs::path& summary_json) {
  const fs::path& sp = summary_json;
  std::ifstream f(sp);
  if (!f) throw ReportError(sp.string() + ": cannot open (is this a `sinew batch` output directory?)");
  json js;
  try {
    js = models::parseJsonText(models::readTextFile(sp.string()), sp.string());  // bounded depth
  } catch (const std::exception& e) {
    throw ReportError(sp.string() + ": malformed JSON (" + e.what() + ")");
  }
  if (!js.is_object() || !js.contains("trials") || !js.at("trials").is_array()) {
    const bool id_run = js.is_object() && js.contains("static_optimization") && js.contains("motion");
    throw ReportError(sp.string() + ": not a `sinew batch` summary (expected a \"trials\" list" +
                      std::string(id_run ? "; this is a `sinew id` result folder: its tables are the .sto files, "
                                           "`sinew report` draws batch folders"
                                         : "") +
                      ")");
  }
  std::vector<ReportTrial> trials;
  try {
    for (const auto& jt : js.at("trials")) {
      ReportTrial rt;
      TrialResult& r = rt.result;
      r.trial.id = jt.at("trial").get<std::string>();
      r.trial.model = jt.value("model", "");
      r.trial.motion = jt.value("motion", "");
      r.status = statusFrom(jt.at("status").get<std::string>(), sp.string() + ", trial '" + r.trial.id + "'");
      r.error = jt.value("error", "");
      r.wall_s = jt.value("wall_s", 0.0);
      r.frames = jt.value("frames", 0);
      r.so_failures = jt.value("so_failures", 0);
      r.path_failures = jt.value("path_failures", 0);
      const fs::path dir = out / r.trial.id;
      if (r.status != TrialResult::Status::Failed) {
        try {
          batch::readMetrics((dir / "batch_metrics.json").string(), r);
          readTables(dir, rt);
        } catch (const batch::BatchError& e) {
          rt.notes.push_back(r.trial.id + ": " + e.what());
        }
      }
      trials.push_back(std::move(rt));
    }
  } catch (const json::exception& e) {
    throw ReportError(sp.string() + ": unexpected content (" + e.what() + ")");
  }
  return trials;
}

}  // namespace sinew::report::detail
