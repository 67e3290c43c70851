// `sinew batch` per-trial metrics (peak reactions, reserve shares) and summary files.
#include <sinew/engine/errors.hpp>

#include "batch_internal.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace sinew::engine {

namespace fs = std::filesystem;
using nlohmann::json;

namespace batch_detail {

namespace {

double maxAbsColumn(const models::Storage& s, const std::string& label) {
  const int c = s.columnIndex(label);
  if (c < 0) return 0;
  double m = 0;
  for (const auto& row : s.data) m = std::max(m, std::abs(row[c]));
  return m;
}

// Weight [N] of `body` and every body distal to it (joints are in tree order).
double distalWeight(const models::Model& model, const std::string& body) {
  std::set<std::string> distal{body};
  for (const auto& j : model.joints)
    if (distal.count(j.parent_frame.body)) distal.insert(j.child_frame.body);
  const double g = std::sqrt(model.gravity[0] * model.gravity[0] + model.gravity[1] * model.gravity[1] +
                             model.gravity[2] * model.gravity[2]);
  double w = 0;
  for (const auto& b : model.bodies)
    if (distal.count(b.name)) w += b.mass * g;
  return w;
}

}  // namespace

void computeMetrics(const models::Model& model, const PipelineOptions& opt, const PipelineResult& r,
                    TrialResult& res) {
  res.frames = r.frames;
  res.so_failures = static_cast<int>(r.so_failure_times.size());
  res.path_failures = static_cast<int>(r.path_failure_times.size());
  res.joints.clear();
  const auto& R = r.reactions;
  // JointReaction_ReactionLoads: per reaction 9 columns <prefix>_{fx,fy,fz,mx,my,mz,px,py,pz}.
  for (size_t c = 0; c + 5 < R.labels.size(); c += 9) {
    JointMetrics m;
    const std::string& l = R.labels[c];
    m.reaction = l.size() > 3 ? l.substr(0, l.size() - 3) : l;
    const size_t on = m.reaction.find("_on_");
    m.joint = m.reaction.substr(0, on);
    double sum = 0;
    for (size_t k = 0; k < R.data.size(); ++k) {
      const auto& row = R.data[k];
      const double f = std::sqrt(row[c] * row[c] + row[c + 1] * row[c + 1] + row[c + 2] * row[c + 2]);
      const double mo = std::sqrt(row[c + 3] * row[c + 3] + row[c + 4] * row[c + 4] + row[c + 5] * row[c + 5]);
      sum += f;
      if (f > m.peak_force) {
        m.peak_force = f;
        m.peak_force_time = R.time[k];
      }
      m.peak_moment = std::max(m.peak_moment, mo);
    }
    m.mean_force = R.data.empty() ? 0 : sum / static_cast<double>(R.data.size());
    for (const auto& j : model.joints) {
      if (j.name != m.joint) continue;
      m.distal_weight = distalWeight(model, j.child_frame.body);
      if (j.coordinate) m.coordinate = j.coordinate->name;
    }
    m.peak_force_bw = m.distal_weight > 0 ? m.peak_force / m.distal_weight : 0;
    if (!m.coordinate.empty()) {
      m.peak_joint_moment = std::max(maxAbsColumn(r.inverse_dynamics, m.coordinate + "_moment"),
                                     maxAbsColumn(r.inverse_dynamics, m.coordinate + "_force"));
      // Reserve generalized force = the SO force column of each CoordinateActuator on the coordinate.
      for (const auto& a : opt.reserves)
        if (a.coordinate == m.coordinate) m.max_reserve = std::max(m.max_reserve, maxAbsColumn(r.so_force, a.name));
      m.reserve_share = m.peak_joint_moment > 0 ? m.max_reserve / m.peak_joint_moment : 0;
      m.reserve_flag = m.reserve_share > 0.10;
    }
    res.joints.push_back(m);
  }
}

std::string trialSummaryJson(const TrialResult& res, bool in_degrees, const PipelineResult& r) {
  json s;
  s["trial"] = res.trial.id;
  s["model"] = res.trial.model;
  s["motion"] = res.trial.motion;
  s["reserves"] = res.trial.reserves;
  s["frames"] = r.frames;
  s["lowpass_hz"] = r.lowpass_hz ? json(*r.lowpass_hz) : json("none");
  s["in_degrees"] = in_degrees;
  s["static_optimization"] = {{"ran", r.so_ran},
                              {"criterion", res.trial.physiological ? "physiological" : "nonphysiological"},
                              {"exponent", res.trial.exponent},
                              {"failed_frames", r.so_failure_times},
                              {"failure_messages", r.so_failure_messages}};
  s["path_failures"] = r.path_failure_times;
  s["max_path_error"] = r.max_path_error;
  s["max_newton_iterations"] = r.max_newton_iterations;
  json peaks = json::object();
  for (const auto& j : res.joints) peaks[j.reaction] = j.peak_force;
  s["peak_reactions"] = peaks;
  json wa = json::array();
  for (const auto& a : r.assignments) wa.push_back(a.describe());
  s["wrap_assignments"] = wa;
  s["warnings"] = r.warnings;
  s["note"] = "written by sinew batch; timings are in the batch's summary.json only";
  return s.dump(2);
}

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
  if (!f) throw InputError(path + ": cannot open (rerun with --force)");
  try {
    const json j = json::parse(f);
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
    throw InputError(path + ": malformed batch metrics (" + e.what() + "); rerun with --force");
  }
}

}  // namespace batch_detail

namespace {

const char* statusName(TrialResult::Status s) {
  return s == TrialResult::Status::Ok ? "ok" : s == TrialResult::Status::Failed ? "failed" : "skipped";
}

std::string csvCell(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  if (s.find_first_of(",\"") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void writeAtomic(const fs::path& p, const std::string& text) {
  const fs::path tmp = p.string() + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    f << text;
    if (!f) throw InputError(tmp.string() + ": write failed");
  }
  fs::rename(tmp, p);
}

}  // namespace

void writeBatchSummary(const BatchSummary& s, const std::string& dir) {
  std::ostringstream csv;
  csv << "trial,status,joint,reaction,peak_force_N,peak_force_time_s,peak_force_per_distal_weight,mean_force_N,"
         "peak_moment_Nm,max_abs_reserve,reserve_share,reserve_flag,so_failures,path_failures,frames,wall_s,error\n";
  json js;
  js["total"] = s.trials.size();
  js["failed"] = s.failed;
  js["skipped"] = s.skipped;
  js["wall_s"] = s.wall_s;
  js["trials"] = json::array();
  char buf[512];
  for (const auto& t : s.trials) {
    json jt = {{"trial", t.trial.id},        {"status", statusName(t.status)}, {"model", t.trial.model},
               {"motion", t.trial.motion},   {"frames", t.frames},             {"so_failures", t.so_failures},
               {"path_failures", t.path_failures}, {"wall_s", t.wall_s}, {"cpu_s", t.cpu_s}};
    if (!t.error.empty()) jt["error"] = t.error;
    jt["joints"] = json::parse(batch_detail::metricsJson(t)).at("joints");
    js["trials"].push_back(jt);
    if (t.joints.empty()) {
      std::snprintf(buf, sizeof buf, "%s,%s,,,,,,,,,,,%d,%d,%d,%.3f,", csvCell(t.trial.id).c_str(),
                    statusName(t.status), t.so_failures, t.path_failures, t.frames, t.wall_s);
      csv << buf << csvCell(t.error) << "\n";
    }
    for (const auto& m : t.joints) {
      std::snprintf(buf, sizeof buf, "%s,%s,%s,%s,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%d,%d,%d,%.3f,",
                    csvCell(t.trial.id).c_str(), statusName(t.status), csvCell(m.joint).c_str(),
                    csvCell(m.reaction).c_str(), m.peak_force, m.peak_force_time, m.peak_force_bw, m.mean_force,
                    m.peak_moment, m.max_reserve, m.reserve_share, m.reserve_flag ? 1 : 0, t.so_failures,
                    t.path_failures, t.frames, t.wall_s);
      csv << buf << csvCell(t.error) << "\n";
    }
  }
  const fs::path d(dir);
  writeAtomic(d / "summary.csv", csv.str());
  writeAtomic(d / "summary.json", js.dump(2) + "\n");
}

}  // namespace sinew::engine
