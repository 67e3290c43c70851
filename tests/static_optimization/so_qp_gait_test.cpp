// The exact QP against Ipopt on a real gait problem: gait2392 (92 muscles, GRF,
// the joint-reaction tutorial's pelvis residuals as body actuators, folded and
// dropped rows), 0.5–1.6 s, the whole `sinew id` pipeline run twice.
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include <gtest/gtest.h>

#include <sinew/engine/pipeline.hpp>
#include <sinew/models/external_loads.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

namespace {

namespace se = sinew::engine;
namespace sm = sinew::models;

const std::string kDir = std::string(SINEW_DATA_DIR) + "/gait/gait2392/";

se::PipelineResult runGait2392(bool ipopt_only) {
  sm::Model model = sm::readOsim(kDir + "subject01_simbody.osim");
  const sm::Motion motion = sm::readMotion(kDir + "subject01_walk1_ik.mot", std::nullopt);
  se::PipelineOptions opt;
  opt.start_time = 0.5;
  opt.end_time = 1.6;
  opt.external_loads = sm::readExternalLoads(kDir + "subject01_walk1_grf.xml");
  const sm::ActuatorFile f = sm::readActuatorFile(kDir + "gait2392_SO_Residual_Actuators.xml", model);
  opt.reserves = f.coordinate;
  model.body_actuators.insert(model.body_actuators.end(), f.body.begin(), f.body.end());  // as sinew id --reserves
  opt.so_ipopt_only = ipopt_only;
  return se::runPipeline(model, motion.table, motion.in_degrees, opt);
}

TEST(SOQPGait, Gait2392QPMatchesIpoptFrameByFrame) {
  const se::PipelineResult qp = runGait2392(false);
  const se::PipelineResult ip = runGait2392(true);
  ASSERT_TRUE(qp.so_ran && ip.so_ran);
  EXPECT_EQ(qp.so_qp_frames, qp.frames) << "every frame by the exact QP";
  EXPECT_EQ(ip.so_qp_frames, 0);
  ASSERT_TRUE(qp.so_failure_times.empty());
  ASSERT_TRUE(ip.so_failure_times.empty());
  ASSERT_EQ(qp.so_activation.rows(), ip.so_activation.rows());
  ASSERT_EQ(qp.so_activation.labels, ip.so_activation.labels);
  const size_t nm = 92;  // muscles first, then reserves and residuals (controls)
  double worst_a = 0, cost_qp = 0, cost_ip = 0;
  for (size_t k = 0; k < qp.so_activation.rows(); ++k) {
    const auto& a = qp.so_activation.data[k];
    const auto& b = ip.so_activation.data[k];
    for (size_t i = 0; i < a.size(); ++i) {
      if (i < nm) worst_a = std::max(worst_a, std::abs(a[i] - b[i]));
      cost_qp += a[i] * a[i];  // Eq. (1), p = 2: activations and controls alike
      cost_ip += b[i] * b[i];
    }
  }
  std::printf("gait2392: %zu frames, max |a_QP - a_Ipopt| %.2e, cost QP %.9g vs Ipopt %.9g\n",
              qp.so_activation.rows(), worst_a, cost_qp, cost_ip);
  // Ipopt stops at OpenSim's tolerance 1e-4: activations agree to that order; the
  // exact solution is never costlier.
  EXPECT_LT(worst_a, 1e-3);  // measured 1.0e-4
  EXPECT_LE(cost_qp, cost_ip * (1 + 1e-12));
}

}  // namespace
