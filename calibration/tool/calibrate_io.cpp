// `sinew calibrate` data (see calibrate_io.hpp).
#include <sinew/calibration/errors.hpp>
#include "calibrate_io.hpp"

#include <sinew/models/io.hpp>

#include <sinew/engine/engine.hpp>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace sinew::calibration::tool {

namespace fs = std::filesystem;

TargetSet readTargets(const models::Model& model, const std::string& motion_file,
                      const std::vector<std::string>& arm_files) {
  TargetSet t;
  t.motion = models::readStorage(motion_file);
  models::convertToRadiansIfInDegrees(t.motion, model.rotationalCoordinateNames());
  std::vector<std::string> coords;
  for (const auto* c : model.coordinates()) coords.push_back(c->name);
  const std::regex re(".*MomentArm_(.+)\\.(sto|mot)$");
  for (const auto& f : arm_files) {
    models::Storage s = models::readStorage(f);
    std::smatch m;
    const std::string base = fs::path(f).filename().string();
    std::string coord;
    if (std::regex_match(base, m, re)) coord = m[1];
    for (const auto& c : coords)
      if (base.size() > c.size() + 4 && base.find("MomentArm_" + c + ".") != std::string::npos) coord = c;
    if (std::find(coords.begin(), coords.end(), coord) == coords.end() && s.name.rfind("MomentArm_", 0) == 0)
      coord = s.name.substr(10);
    if (std::find(coords.begin(), coords.end(), coord) == coords.end())
      throw CalibrationError(f + ": cannot tell the coordinate (expected a name ending in MomentArm_<coord>.sto "
                                  "with <coord> one of the model's coordinates)");
    if (s.rows() != t.motion.rows())
      throw CalibrationError(f + ": " + std::to_string(s.rows()) + " rows, expected " +
                                  std::to_string(t.motion.rows()) + " (one per row of " + motion_file + ")");
    for (size_t i = 0; i < s.rows(); ++i)
      if (std::abs(s.time[i] - t.motion.time[i]) > 1e-6)
        throw CalibrationError(f + ": row " + std::to_string(i + 1) + ": time " + std::to_string(s.time[i]) +
                                    " differs from the motion's " + std::to_string(t.motion.time[i]));
    t.arms[coord] = std::move(s);
  }
  return t;
}

std::unique_ptr<TargetSet> readValidationTargets(const models::Model& model, const std::vector<std::string>& validate) {
  if (validate.empty()) return nullptr;
  return std::make_unique<TargetSet>(
      readTargets(model, validate[0], std::vector<std::string>(validate.begin() + 1, validate.end())));
}

std::vector<std::string> muscleNames(const models::Model& model, const std::string& arg) {
  if (arg != "all") return split(arg, ',');
  std::vector<std::string> muscles;
  for (const auto& m : model.muscles) muscles.push_back(m.name);
  return muscles;
}

std::string muscleTableHeader() {
  return "| muscle | dim(p) | N x m | starts | stage | J/(N m) [mm^2] | wall [s] | validation mean |e| per moment arm "
         "[mm] |\n"
         "|---|---|---|---|---|---|---|---|\n";
}

TargetSet makeTargets(const models::Model& model, int n, std::uint64_t seed, int* rejected) {
  engine::Engine e(model);
  const auto& names = e.coordinateNames();
  const int nc = e.numCoordinates(), nm = e.numMuscles();
  std::mt19937_64 rng(seed);
  TargetSet t;
  t.motion.name = "Coordinates";
  t.motion.labels = names;
  t.motion.in_degrees = false;
  for (int j = 0; j < nc; ++j) {
    models::Storage s;
    s.name = "MomentArm_" + names[j];
    s.labels = e.muscleNames();
    s.in_degrees = false;
    t.arms[names[j]] = s;
  }
  const auto coords = model.coordinates();
  int rej = 0;
  for (int row = 0; row < n;) {
    Eigen::VectorXd q(nc);
    for (int j = 0; j < nc; ++j) {
      double lo = coords[j]->range_min, hi = coords[j]->range_max;
      if (lo < -1e3 || hi > 1e3) lo = -3.14159, hi = 3.14159;  // unbounded coordinate
      q[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    // Sampled configurations are unrelated: each is solved cold (straight line and
    // hints), so a target does not depend on the one drawn before it (BIClong's
    // ellipsoid has two geodesics near r_shoulder_elev -60..-90 deg, and the warm
    // start picked either: moment arms +19 and -11 mm at neighbouring angles).
    e.resetWarmStarts();
    e.setFrame(row, q, Eigen::VectorXd::Zero(nc));
    bool ok = true;
    for (int i = 0; i < nm; ++i) ok = ok && e.pathDiagnostics(i).converged;
    if (!ok) {
      if (++rej > 50 * n) throw CalibrationError("--make-targets: too many configurations where a path fails");
      continue;
    }
    t.motion.time.push_back(row);
    t.motion.data.emplace_back(q.data(), q.data() + nc);
    for (int j = 0; j < nc; ++j) {
      auto& s = t.arms[names[j]];
      s.time.push_back(row);
      std::vector<double> r(nm);
      for (int i = 0; i < nm; ++i) r[i] = e.momentArms()(j, i);
      s.data.push_back(r);
    }
    ++row;
  }
  if (rejected) *rejected = rej;
  return t;
}

std::vector<std::string> writeTargets(const TargetSet& t, const std::string& dir, const std::string& stem) {
  fs::create_directories(dir);
  std::vector<std::string> out;
  const std::string mot = (fs::path(dir) / (stem + "_q.mot")).string();
  models::writeStorage(t.motion, mot);
  out.push_back(mot);
  for (const auto& [c, s] : t.arms) {
    const std::string f = (fs::path(dir) / (stem + "_MuscleAnalysis_MomentArm_" + c + ".sto")).string();
    models::writeStorage(s, f);
    out.push_back(f);
  }
  return out;
}

calibration::MuscleProblem makeProblem(const calibration::MusclePath& path, const calibration::Chain& chain,
                                       const TargetSet& t, double noise_rel, double noise_abs_mm,
                                       std::uint64_t noise_seed) {
  calibration::MuscleProblem prob;
  prob.path = &path;
  prob.chain = &chain;
  const int nc = chain.numCoordinates();
  std::vector<int> col(nc, -1);
  for (int j = 0; j < nc; ++j) col[j] = t.motion.columnIndex(chain.coordinateNames()[j]);
  const Eigen::VectorXd q0 = chain.defaultQ();
  const size_t n = t.motion.rows();
  prob.target_mm.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(path.coordinates.size()));
  std::mt19937_64 rng(noise_seed);
  auto U = [&](double a) { return a > 0 ? std::uniform_real_distribution<double>(-a, a)(rng) : 0.0; };
  for (size_t k = 0; k < path.coordinates.size(); ++k) {
    const std::string& cname = chain.coordinateNames()[path.coordinates[k]];
    auto it = t.arms.find(cname);
    if (it == t.arms.end())
      throw CalibrationError("muscle '" + path.muscle + "' crosses '" + cname +
                                  "': give its MomentArm_" + cname + " file with --moment-arms");
    const int mc = it->second.columnIndex(path.muscle);
    if (mc < 0)
      throw CalibrationError((it->second.source_file.empty() ? "MomentArm_" + cname : it->second.source_file) +
                                  ": no column for muscle '" + path.muscle + "'");
    for (size_t i = 0; i < n; ++i) {
      const double r = 1e3 * it->second.data[i][static_cast<size_t>(mc)];
      prob.target_mm(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) = r * (1 + U(noise_rel)) + U(noise_abs_mm);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    Eigen::VectorXd q = q0;
    for (int j = 0; j < nc; ++j)
      if (col[j] >= 0) q[j] = t.motion.data[i][static_cast<size_t>(col[j])];
    prob.poses.push_back(chain.calcPose(q));
  }
  return prob;
}

std::map<std::string, int> engineWrapSegments(const models::Model& model, const std::string& muscle) {
  engine::Engine e(model);
  std::map<std::string, int> out;
  for (const auto& a : e.wrapAssignments())
    if (a.muscle == muscle) out[a.pathwrap] = a.segment;
  return out;
}

Eigen::MatrixXd configurations(const models::Model& model, const TargetSet& t, const std::vector<std::string>& qnames) {
  const auto coords = model.coordinates();
  const Eigen::Index N = Eigen::Index(t.motion.rows()), nq = Eigen::Index(qnames.size());
  Eigen::MatrixXd Q(N, nq);
  for (Eigen::Index j = 0; j < nq; ++j) {
    const std::string& name = qnames[std::size_t(j)];
    double q0 = 0;
    for (const auto* c : coords)
      if (c->name == name) q0 = c->default_value;
    const int c = t.motion.columnIndex(name);
    for (Eigen::Index i = 0; i < N; ++i) Q(i, j) = c >= 0 ? t.motion.data[std::size_t(i)][std::size_t(c)] : q0;
  }
  return Q;
}

std::map<std::string, std::set<std::string>> idleWrapObjects(const models::Model& model, const TargetSet& t) {
  engine::Engine e(model);
  const int nm = e.numMuscles();
  std::vector<std::vector<bool>> touched(static_cast<size_t>(nm));
  for (int m = 0; m < nm; ++m)
    touched[static_cast<size_t>(m)].assign(e.paths()[static_cast<size_t>(m)].obstacles.size(), false);
  const Eigen::MatrixXd Q = configurations(model, t, e.coordinateNames());
  for (Eigen::Index i = 0; i < Q.rows(); ++i) {
    e.setFrame(static_cast<double>(i), Q.row(i).transpose(), Eigen::VectorXd::Zero(Q.cols()), false);
    for (int m = 0; m < nm; ++m) {
      const auto& d = e.pathDiagnostics(m);
      auto& tm = touched[static_cast<size_t>(m)];
      for (size_t k = 0; k < tm.size() && k < d.in_contact.size(); ++k) tm[k] = tm[k] || d.in_contact[k];
    }
  }
  std::map<std::string, std::set<std::string>> idle;
  for (int m = 0; m < nm; ++m) {
    auto& out = idle[e.muscleNames()[static_cast<size_t>(m)]];
    const auto& obstacles = e.paths()[static_cast<size_t>(m)].obstacles;
    for (size_t k = 0; k < obstacles.size(); ++k)
      if (!touched[static_cast<size_t>(m)][k]) out.insert(obstacles[k].name);
  }
  return idle;
}

std::vector<double> engineValidation(const std::string& osim, const TargetSet& t,
                                     const std::vector<std::pair<std::string, std::vector<std::string>>>& fitted,
                                     nlohmann::json& by_name, bool one_sided_cylinders) {
  const models::Model model = models::readOsim(osim);
  engine::EngineOptions options;
  options.one_sided_cylinders = one_sided_cylinders;
  engine::Engine e(model, options);
  const auto& qn = e.coordinateNames();
  const auto& mn = e.muscleNames();
  struct Pair {
    int muscle, coord, column;
    const models::Storage* arms;
    double sum = 0;
  };
  std::vector<Pair> pairs;
  for (const auto& [muscle, coords] : fitted) {
    const auto mi = std::find(mn.begin(), mn.end(), muscle);
    if (mi == mn.end()) throw CalibrationError(osim + ": no muscle '" + muscle + "'");
    for (const std::string& c : coords) {
      const auto ci = std::find(qn.begin(), qn.end(), c);
      const auto at = t.arms.find(c);
      if (ci == qn.end() || at == t.arms.end())
        throw CalibrationError(osim + ": coordinate '" + c + "' missing from the model or the targets");
      const int col = at->second.columnIndex(muscle);
      if (col < 0) throw CalibrationError("MomentArm_" + c + ": no column for muscle '" + muscle + "'");
      pairs.push_back({static_cast<int>(mi - mn.begin()), static_cast<int>(ci - qn.begin()), col, &at->second});
    }
  }
  const Eigen::MatrixXd Q = configurations(model, t, qn);
  for (Eigen::Index i = 0; i < Q.rows(); ++i) {
    e.resetWarmStarts();
    e.setFrame(0, Q.row(i).transpose(), Eigen::VectorXd::Zero(Q.cols()));
    for (auto& p : pairs)
      p.sum += 1e3 * std::abs(e.momentArms()(p.coord, p.muscle) -
                              p.arms->data[static_cast<size_t>(i)][static_cast<size_t>(p.column)]);
  }
  std::vector<double> out;
  size_t k = 0;
  for (const auto& [muscle, coords] : fitted)
    for (const std::string& c : coords) {
      const double mean = pairs[k++].sum / static_cast<double>(std::max<size_t>(1, t.motion.rows()));
      out.push_back(mean);
      by_name[muscle + "/" + c] = mean;
    }
  return out;
}

void writeText(const std::filesystem::path& f, const std::string& text) {
  models::writeTextFileAtomically(f.string(), text);
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t i = static_cast<size_t>(pos);
  const double f = pos - static_cast<double>(i);
  return i + 1 < v.size() ? v[i] * (1 - f) + v[i + 1] * f : v[i];
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  for (std::string x; std::getline(ss, x, sep);)
    if (!x.empty()) out.push_back(x);
  return out;
}

nlohmann::json historyJson(const std::vector<calibration::IterationRecord>& h) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& r : h) a.push_back({r.iteration, r.cost, r.fevals, r.time_s});
  return a;
}

nlohmann::json validationStatsJson(const std::vector<double>& v) {
  const double mx = v.empty() ? 0 : *std::max_element(v.begin(), v.end());
  return nlohmann::json{{"median", percentile(v, 0.5)}, {"p95", percentile(v, 0.95)}, {"max", mx},
                        {"count_over_5mm", std::count_if(v.begin(), v.end(), [](double x) { return x > 5; })},
                        {"count_over_10mm", std::count_if(v.begin(), v.end(), [](double x) { return x > 10; })},
                        {"moment_arms", v.size()}};
}

void addValidationSummary(nlohmann::json& report, std::ostream& md, const ValidationSummary& s,
                          const std::vector<double>& val_errors, const std::vector<double>& engine_errors) {
  report["validation"] = validationStatsJson(val_errors);
  report["engine_validation"] = validationStatsJson(engine_errors);
  const nlohmann::json& v = report["validation"];
  const nlohmann::json& ev = report["engine_validation"];
  md << "| " << s.first_header
     << " | Calib. data | serial [s] | parallel [s] | median [mm] | 95-pct [mm] | max [mm] | >5 mm | >10 mm |\n"
        "|---|---|---|---|---|---|---|---|---|\n"
     << "| " << s.first_value << " | " << (s.noise.empty() ? "noise-free" : "noisy " + s.noise) << " | " << s.serial_s
     << " | " << s.parallel_s << " | " << v["median"] << " | " << v["p95"] << " | " << v["max"] << " | "
     << v["count_over_5mm"] << " | " << v["count_over_10mm"] << " |\n\n"
     << s.engine_what << " on the calibrated .osim, same held-out configurations: median " << ev["median"]
     << " mm, 95-pct " << ev["p95"] << " mm, max " << ev["max"] << " mm\n";
  std::printf("validation (Eq. 17, %zu moment arms): median %.3g mm, 95-pct %.3g mm, max %.3g mm; engine on the "
              "calibrated .osim: median %.3g, max %.3g mm\n",
              val_errors.size(), v["median"].get<double>(), v["p95"].get<double>(), v["max"].get<double>(),
              ev["median"].get<double>(), ev["max"].get<double>());
}

nlohmann::json writeCalibratedOsimChoosingSides(
    const std::string& model_file, std::vector<calibration::CalibratedMuscle>& calibrated,
    const std::vector<std::string>& body_names, const TargetSet& t,
    const std::vector<std::pair<std::string, std::vector<std::string>>>& fitted, const std::filesystem::path& osim) {
  // Per muscle: sum of Eq. 17 means over its moment arms, with every cylinder
  // written one way, then the other (two engine passes over t).
  auto errors = [&](bool one_sided) {
    for (auto& cm : calibrated)
      for (auto& c : cm.cylinders) c.one_sided = one_sided;
    calibration::writeCalibratedOsim(model_file, calibrated, body_names, osim.string());
    nlohmann::json unused;
    const std::vector<double> e = engineValidation(osim.string(), t, fitted, unused, true);
    std::map<std::string, double> per;
    size_t k = 0;
    for (const auto& [muscle, coords] : fitted)
      for (size_t c = 0; c < coords.size(); ++c) per[muscle] += e[k++];
    return per;
  };
  const std::map<std::string, double> two = errors(false), one = errors(true);
  nlohmann::json out = nlohmann::json::object();
  for (auto& cm : calibrated) {
    if (!cm.path) continue;
    const std::string& m = cm.path->muscle;
    bool wraps = false;
    for (const auto& c : cm.cylinders) wraps = wraps || c.wraps > 0;
    if (!wraps || !one.count(m)) continue;
    const bool pick = one.at(m) <= two.at(m) + 1e-9;  // a tie keeps the obstacle set's one-sided wrap
    for (auto& c : cm.cylinders) c.one_sided = pick;
    int agree = 0, configs = 0;
    for (const auto& c : cm.cylinders) {
      agree += c.quadrant_agrees;
      configs += c.configurations;
    }
    out[m] = {{"quadrant", pick ? "x" : "all"}, {"engine_calibration_mm_one_sided", one.at(m)},
              {"engine_calibration_mm_two_sided", two.at(m)}, {"quadrant_rule_agrees", agree},
              {"quadrant_rule_configurations", configs}};
    std::printf("%-10s written cylinders: quadrant %s (engine at the calibration configurations: one-sided %.3g mm, "
                "two-sided %.3g mm, summed over its moment arms; OpenSim's one-sided rule decides as the obstacle "
                "set at %d of %d cylinder configurations)\n",
                m.c_str(), pick ? "x, one-sided" : "all, two-sided", one.at(m), two.at(m), agree, configs);
  }
  calibration::writeCalibratedOsim(model_file, calibrated, body_names, osim.string());
  return out;
}

}  // namespace sinew::calibration::tool
