// The files of a batch run: batch_metrics.json per trial, summary.csv and
// summary.json of the batch.
#include <sinew/batch/records.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/json_read.hpp>
#include <sinew/models/result_set.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sinew::batch {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

json jointJson(const JointMetrics& m) {
  return {{"reaction", m.reaction},
          {"joint", m.joint},
          {"peak_force_N", m.peak_force},
          {"peak_force_time_s", m.peak_force_time},
          {"distal_weight_N", m.distal_weight},
          {"peak_force_per_distal_weight", m.peak_force_bw},
          {"mean_force_N", m.mean_force},
          {"peak_moment_Nm", m.peak_moment},
          {"coordinate", m.coordinate},
          {"peak_joint_moment", m.peak_joint_moment},
          {"max_abs_reserve", m.max_reserve},
          {"reserve_share", m.reserve_share},
          {"reserve_flag", m.reserve_flag}};
}

}  // namespace

std::string metricsJson(const TrialResult& res) {
  json j;
  j["frames"] = res.frames;
  j["so_failures"] = res.so_failures;
  j["path_failures"] = res.path_failures;
  j["joints"] = json::array();
  for (const auto& m : res.joints) j["joints"].push_back(jointJson(m));
  return j.dump(2) + "\n";
}

void readMetrics(const std::string& path, TrialResult& res) {
  std::ifstream f(path);
  if (!f) throw BatchError(path + ": cannot open (rerun with --force)");
  try {
    const json j = models::readJsonFile(path);  // bounded depth (ParseError names the file)
    res.frames = j.at("frames").get<int>();
    res.so_failures = j.at("so_failures").get<int>();
    res.path_failures = j.at("path_failures").get<int>();
    res.joints.clear();
    for (const auto& e : j.at("joints")) {
      JointMetrics m;
      m.reaction = e.at("reaction").get<std::string>();
      m.joint = e.at("joint").get<std::string>();
      m.peak_force = e.at("peak_force_N").get<double>();
      m.peak_force_time = e.at("peak_force_time_s").get<double>();
      m.distal_weight = e.at("distal_weight_N").get<double>();
      m.peak_force_bw = e.at("peak_force_per_distal_weight").get<double>();
      m.mean_force = e.at("mean_force_N").get<double>();
      m.peak_moment = e.at("peak_moment_Nm").get<double>();
      m.coordinate = e.at("coordinate").get<std::string>();
      m.peak_joint_moment = e.at("peak_joint_moment").get<double>();
      m.max_reserve = e.at("max_abs_reserve").get<double>();
      m.reserve_share = e.at("reserve_share").get<double>();
      m.reserve_flag = e.at("reserve_flag").get<bool>();
      res.joints.push_back(m);
    }
  } catch (const json::exception& e) {
    throw BatchError(path + ": malformed batch metrics (" + e.what() + "); rerun with --force");
  }
}

namespace {

// A trial that ran but has failed static-optimization frames or non-converged
// paths is its own status, as `sinew id` exits 3 for it.
const char* statusName(const TrialResult& t) {
  if (t.status == TrialResult::Status::Ok && (t.so_failures > 0 || t.path_failures > 0)) return "solver-failures";
  return t.status == TrialResult::Status::Ok ? "ok" : t.status == TrialResult::Status::Failed ? "failed" : "skipped";
}

std::string csvCell(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

}  // namespace

void writeBatchSummary(const BatchSummary& s, models::StagedFiles& set) {
  std::ostringstream csv;
  csv << "trial,status,joint,reaction,peak_force_N,peak_force_time_s,peak_force_per_distal_weight,mean_force_N,"
         "peak_moment_Nm,max_abs_reserve,reserve_share,reserve_flag,so_failures,path_failures,frames,wall_s,error\n";
  json js;
  js["total"] = s.trials.size();
  js["failed"] = s.failed;
  js["skipped"] = s.skipped;
  js["solver_failures"] = s.solverFailures();
  js["wall_s"] = s.wall_s;
  js["trials"] = json::array();
  char buf[512];
  for (const auto& t : s.trials) {
    json jt = {{"trial", t.trial.id},        {"status", statusName(t)}, {"model", t.trial.model},
               {"motion", t.trial.motion},   {"frames", t.frames},             {"so_failures", t.so_failures},
               {"path_failures", t.path_failures}, {"wall_s", t.wall_s}, {"cpu_s", t.cpu_s}};
    if (!t.error.empty()) jt["error"] = t.error;
    jt["joints"] = json::parse(metricsJson(t)).at("joints");
    js["trials"].push_back(jt);
    if (t.joints.empty()) {
      std::snprintf(buf, sizeof buf, "%s,%s,,,,,,,,,,,%d,%d,%d,%.3f,", csvCell(t.trial.id).c_str(),
                    statusName(t), t.so_failures, t.path_failures, t.frames, t.wall_s);
      csv << buf << csvCell(t.error) << "\n";
    }
    for (const auto& m : t.joints) {
      std::snprintf(buf, sizeof buf, "%s,%s,%s,%s,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%d,%d,%d,%.3f,",
                    csvCell(t.trial.id).c_str(), statusName(t), csvCell(m.joint).c_str(),
                    csvCell(m.reaction).c_str(), m.peak_force, m.peak_force_time, m.peak_force_bw, m.mean_force,
                    m.peak_moment, m.max_reserve, m.reserve_share, m.reserve_flag ? 1 : 0, t.so_failures,
                    t.path_failures, t.frames, t.wall_s);
      csv << buf << csvCell(t.error) << "\n";
    }
  }
  set.addText("summary.csv", csv.str());
  set.addText("summary.json", js.dump(2) + "\n");
}

void readTrialMetrics(const std::string& out_dir, TrialResult& r) {
  readMetrics((fs::path(out_dir) / r.trial.id / "batch_metrics.json").string(), r);
}

}  // namespace sinew::batch
