// OUT/moment_arms.csv (see calibrate_moment_arms.hpp).
#include "calibrate_moment_arms.hpp"

#include <sinew/models/io.hpp>

#include <sinew/calibration/calibrate.hpp>
#include <sinew/engine/engine.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace sinew::calibration::tool {

namespace fs = std::filesystem;
namespace cal = sinew::calibration;

namespace {

constexpr double kRadToDeg = 57.29577951308232;

std::string g10(double v) {
  if (!std::isfinite(v)) return "";
  char b[40];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

// Engine moment arms [mm] (coordinate x muscle of `names`) of every configuration of `t`.
std::vector<Eigen::MatrixXd> engineArms(engine::Engine* e, const cal::Chain& chain, const TargetSet& t,
                                        const std::vector<std::string>& names) {
  std::vector<Eigen::MatrixXd> out;
  if (!e) return out;
  const int nc = chain.numCoordinates();
  std::vector<int> ec(static_cast<size_t>(nc), -1), mc(static_cast<size_t>(nc), -1), em;
  for (int j = 0; j < nc; ++j) {
    const auto& cn = chain.coordinateNames()[static_cast<size_t>(j)];
    const auto it = std::find(e->coordinateNames().begin(), e->coordinateNames().end(), cn);
    if (it != e->coordinateNames().end()) ec[static_cast<size_t>(j)] = static_cast<int>(it - e->coordinateNames().begin());
    mc[static_cast<size_t>(j)] = t.motion.columnIndex(cn);
  }
  for (const auto& n : names) {
    const auto it = std::find(e->muscleNames().begin(), e->muscleNames().end(), n);
    em.push_back(it == e->muscleNames().end() ? -1 : static_cast<int>(it - e->muscleNames().begin()));
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(e->numCoordinates());
  const Eigen::VectorXd q0 = chain.defaultQ();
  for (size_t i = 0; i < t.motion.rows(); ++i) {
    for (int j = 0; j < nc; ++j) {
      const int k = ec[static_cast<size_t>(j)];
      if (k < 0) continue;
      const int c = mc[static_cast<size_t>(j)];
      q[k] = c >= 0 ? t.motion.data[i][static_cast<size_t>(c)] : q0[j];
    }
    Eigen::MatrixXd r = Eigen::MatrixXd::Constant(nc, static_cast<Eigen::Index>(names.size()), nan);
    e->resetWarmStarts();  // unrelated configurations, solved cold as engineValidation does
    e->setFrame(0, q, Eigen::VectorXd::Zero(q.size()));
    for (size_t m = 0; m < names.size(); ++m) {
      if (em[m] < 0 || !e->pathDiagnostics(em[m]).converged) continue;
      for (int j = 0; j < nc; ++j)
        if (ec[static_cast<size_t>(j)] >= 0)
          r(j, static_cast<Eigen::Index>(m)) = 1e3 * e->momentArms()(ec[static_cast<size_t>(j)], em[m]);
    }
    out.push_back(std::move(r));
  }
  return out;
}

}  // namespace

std::string writeMomentArmsCsv(const std::string& out_dir, const models::Model& model, const cal::Chain& chain,
                               const std::vector<cal::CalibratedMuscle>& muscles, const TargetSet& calibration,
                               const TargetSet* validation, double noise_rel, double noise_abs_mm, std::uint64_t seed,
                               const std::string& calibrated_osim, bool inside_anchor_unwraps) {
  const auto rot = model.rotationalCoordinateNames();
  const int nc = chain.numCoordinates();
  std::vector<bool> is_rot(static_cast<size_t>(nc));
  std::ostringstream o;
  o << "muscle,coordinate,set,configuration";
  for (int j = 0; j < nc; ++j) {
    const auto& cn = chain.coordinateNames()[static_cast<size_t>(j)];
    is_rot[static_cast<size_t>(j)] = std::find(rot.begin(), rot.end(), cn) != rot.end();
    o << "," << cn << (is_rot[static_cast<size_t>(j)] ? "_deg" : "_m");
  }
  o << ",target_mm,model_mm,engine_mm,model_smooth_mm\n";

  std::unique_ptr<models::Model> cm;
  std::unique_ptr<engine::Engine> e;
  if (!calibrated_osim.empty()) {
    cm = std::make_unique<models::Model>(models::readOsim(calibrated_osim));
    engine::EngineOptions options;
    options.one_sided_cylinders = true;  // the written cylinders carry the obstacle set's side as a quadrant
    e = std::make_unique<engine::Engine>(*cm, options);
  }
  std::vector<std::string> names;
  for (const auto& m : muscles) names.push_back(m.path ? m.path->muscle : "");
  cal::Smoothing hard;
  hard.smooth = false;  // Chen2025 Fig. 1 middle: the validation model (Eq. 17)
  hard.inside_anchor_unwraps = inside_anchor_unwraps;

  const std::pair<const char*, const TargetSet*> sets[] = {{"calibration", &calibration}, {"validation", validation}};
  for (const auto& [set_name, t] : sets) {
    if (!t) continue;
    const bool cal_set = set_name == std::string("calibration");
    const auto eng = engineArms(e.get(), chain, *t, names);
    std::vector<int> mc(static_cast<size_t>(nc));
    for (int j = 0; j < nc; ++j) mc[static_cast<size_t>(j)] = t->motion.columnIndex(chain.coordinateNames()[static_cast<size_t>(j)]);
    const Eigen::VectorXd q0 = chain.defaultQ();
    for (size_t mi = 0; mi < muscles.size(); ++mi) {
      const cal::MusclePath* path = muscles[mi].path;
      if (!path) continue;
      const cal::MuscleProblem prob = makeProblem(*path, chain, *t, cal_set ? noise_rel : 0, cal_set ? noise_abs_mm : 0,
                                                  cal_set ? seed * 977 + mi : 0);
      const Eigen::MatrixXd model_mm = cal::evalMomentArmsMm(prob, muscles[mi].p, hard);
      cal::Smoothing smooth = prob.smoothing;  // the fit's model, with the fit's inside-anchor rule
      smooth.inside_anchor_unwraps = inside_anchor_unwraps;
      if (muscles[mi].step_gain > 0) smooth.step_gain = muscles[mi].step_gain;  // the polished model's gain
      const Eigen::MatrixXd smooth_mm = cal::evalMomentArmsMm(prob, muscles[mi].p, smooth);
      for (size_t k = 0; k < path->coordinates.size(); ++k) {
        const int c = path->coordinates[k];
        for (size_t i = 0; i < t->motion.rows(); ++i) {
          o << path->muscle << "," << chain.coordinateNames()[static_cast<size_t>(c)] << "," << set_name << "," << i;
          for (int j = 0; j < nc; ++j) {
            const int col = mc[static_cast<size_t>(j)];
            const double q = col >= 0 ? t->motion.data[i][static_cast<size_t>(col)] : q0[j];
            o << "," << g10(is_rot[static_cast<size_t>(j)] ? q * kRadToDeg : q);
          }
          const auto ii = static_cast<Eigen::Index>(i), kk = static_cast<Eigen::Index>(k);
          o << "," << g10(prob.target_mm(ii, kk)) << "," << g10(model_mm(ii, kk)) << ","
            << (eng.empty() ? "" : g10(eng[i](c, static_cast<Eigen::Index>(mi)))) << "," << g10(smooth_mm(ii, kk))
            << "\n";
        }
      }
    }
  }
  const fs::path dst = fs::path(out_dir) / "moment_arms.csv";
  models::writeTextFileAtomically(dst.string(), o.str());
  return dst.string();
}

}  // namespace sinew::calibration::tool
