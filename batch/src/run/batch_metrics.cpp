// `sinew batch` per-trial metrics (peak reactions, reserve shares) and summary files.

#include "batch_internal.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace sinew::batch {

namespace fs = std::filesystem;
using nlohmann::json;

namespace detail {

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

void computeMetrics(const models::Model& model, const engine::PipelineOptions& opt, const engine::PipelineResult& r,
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

std::string trialSummaryJson(const TrialResult& res, bool in_degrees, const engine::PipelineResult& r) {
  json s;
  s["trial"] = res.trial.id;
  s["model"] = res.trial.model;
  s["motion"] = res.trial.motion;
  s["reserves"] = res.trial.reserves;
  s["external_loads"] = res.trial.external_loads;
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

}  // namespace detail

}  // namespace sinew::batch
