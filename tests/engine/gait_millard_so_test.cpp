// Static optimization on the two Millard2012EquilibriumMuscle gait models
// (gait10dof18musc: 18 muscles; Rajagopal walk: 80) with the Millard curves of
// each muscle's file properties: every frame solved, and each muscle's SO
// force per unit activation is F_iso fL fV cos(phi) of muscles/millard2012.hpp at
// the frame's musculotendon length and speed (an independent recomputation
// from the model's parameters). The Thelen 2003 curves used before give other
// activations (printed: how much the curves matter).
#include <gtest/gtest.h>

#include <sinew/engine/pipeline.hpp>
#include <sinew/models/external_loads.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/model.hpp>
#include <sinew/muscles/millard2012.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace {

namespace se = sinew::engine;
namespace sm = sinew::models;
namespace mu = sinew::muscles;

const std::string kGait = std::string(SINEW_DATA_DIR) + "/gait/";

struct Case {
  std::string model, motion, loads, reserves;
  double t0, t1;
};
const Case kG10{"gait10dof18musc/subject01.osim", "gait10dof18musc/subject01_walk_IK.mot",
                "gait10dof18musc/subject01_walk_grf.xml", "gait10dof18musc/gait10dof_Reserve_Actuators.xml", 0.6, 1.2};
const Case kRaj{"rajagopal-walk/subject_walk_scaled.osim", "rajagopal-walk/coordinates.sto",
                "rajagopal-walk/grf_walk.xml", "rajagopal-walk/rajagopal_residuals_reserves.xml", 0.5, 0.8};

se::PipelineResult runSO(const sm::Model& model_in, const Case& c) {
  sm::Model model = model_in;
  se::PipelineOptions opt;
  opt.start_time = c.t0;
  opt.end_time = c.t1;
  opt.reactions.clear();
  const sm::ActuatorFile af = sm::readActuatorFile(kGait + c.reserves, model);
  opt.reserves = af.coordinate;
  model.body_actuators.insert(model.body_actuators.end(), af.body.begin(), af.body.end());
  opt.external_loads = sm::readExternalLoads(kGait + c.loads);
  sm::Motion motion = sm::readMotion(kGait + c.motion, std::nullopt);
  // The coupled (dependent) coordinates follow their couplers; the Rajagopal
  // file's knee_angle_r_beta column holds unrelated numbers (up to 72 rad).
  for (const auto& cp : model.couplers) {
    sm::Storage& t = motion.table;
    for (size_t j = 0; j < t.labels.size(); ++j) {
      if (t.labels[j].find("/" + cp.dependent + "/") == std::string::npos && t.labels[j] != cp.dependent) continue;
      t.labels.erase(t.labels.begin() + long(j));
      for (auto& row : t.data) row.erase(row.begin() + long(j));
      break;
    }
  }
  return se::runPipeline(model, motion.table, motion.in_degrees, opt);
}

void expectMillardSO(const Case& c) {
  const sm::Model model = sm::readOsim(kGait + c.model);
  for (const auto& w : model.warnings) EXPECT_EQ(w.find("Curve"), std::string::npos) << "no curve warning: " << w;
  const se::PipelineResult r = runSO(model, c);
  ASSERT_TRUE(r.so_ran) << c.model;
  EXPECT_TRUE(r.so_failure_times.empty()) << c.model << ": " << r.so_failure_times.size() << " frames failed";
  ASSERT_GT(r.frames, 10);
  // Independent recomputation of F_iso fL fV cos(phi) per muscle and frame.
  int checked = 0;
  double max_rel = 0;
  for (size_t i = 0; i < model.muscles.size(); ++i) {
    const sm::Muscle& m = model.muscles[i];
    ASSERT_EQ(m.type, sm::MuscleType::Millard2012Equilibrium) << m.name;
    const mu::Millard2012Muscle ref(mu::millardParamsFrom(m.params), m.name);
    const int cl = r.length.columnIndex(m.name), cs = r.lengthening_speed.columnIndex(m.name);
    const int ca = r.so_activation.columnIndex(m.name), cf = r.so_force.columnIndex(m.name);
    ASSERT_TRUE(cl >= 0 && cs >= 0 && ca >= 0 && cf >= 0) << m.name;
    for (size_t k = 0; k < r.so_force.rows(); ++k) {
      const double a = r.so_activation.data[k][size_t(ca)];
      if (a < 1e-3) continue;
      const double per_a = r.so_force.data[k][size_t(cf)] / a;
      const double want =
          ref.calcRigidTendonForces(r.length.data[k][size_t(cl)], r.lengthening_speed.data[k][size_t(cs)])
              .active_per_activation;
      const double rel = std::abs(per_a - want) / m.params.max_isometric_force;
      max_rel = std::max(max_rel, rel);
      EXPECT_LE(rel, 1e-9) << m.name << " at t = " << r.so_force.time[k];
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
  // The Thelen 2003 curves (what Sinew used for these muscles before): other activations.
  sm::Model thelen = model;
  for (auto& m : thelen.muscles) m.type = sm::MuscleType::Thelen2003;
  const se::PipelineResult rt = runSO(thelen, c);
  ASSERT_TRUE(rt.so_ran);
  double max_da = 0, sum_da = 0;
  size_t n = 0;
  for (size_t k = 0; k < std::min(rt.so_activation.rows(), r.so_activation.rows()); ++k)
    for (size_t j = 0; j < model.muscles.size(); ++j) {
      const int col = r.so_activation.columnIndex(model.muscles[j].name);
      const double d = std::abs(r.so_activation.data[k][size_t(col)] - rt.so_activation.data[k][size_t(col)]);
      max_da = std::max(max_da, d);
      sum_da += d;
      ++n;
    }
  std::printf("%s: %d frames, SO solved on all; force/activation = Millard curves to %.1e F_iso (%d checks); "
              "activations vs Thelen curves: max |da| %.3f, mean %.4f\n",
              c.model.c_str(), r.frames, max_rel, checked, max_da, sum_da / double(std::max<size_t>(n, 1)));
  EXPECT_GT(max_da, 1e-3) << "the curve family must matter";
}

}  // namespace

TEST(GaitMillardSO, Gait10dofUsesTheMillardCurvesOfTheFile) { expectMillardSO(kG10); }
TEST(GaitMillardSO, RajagopalUsesTheMillardCurvesOfTheFile) { expectMillardSO(kRaj); }
