// Static optimization infeasible at some frames: arm26 with its
// muscles weakened and no reserves. The frames that cannot be balanced are
// listed with the violated constraint (coordinate) in the message, the other
// frames are written, and nothing written is NaN.
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

bool allFinite(const sinew::models::Storage& s) {
  for (const auto& row : s.data)
    for (double v : row)
      if (!std::isfinite(v)) return false;
  return true;
}

TEST(SOInfeasible, WeakenedMusclesReportFramesAndWriteTheRest) {
  sinew::models::Model m = sinew::models::readOsim(SINEW_DATA_DIR "/arm26/arm26.osim");
  const auto motion = sinew::models::readStorage(SINEW_DATA_DIR "/arm26/arm26_InverseKinematics.mot");
  // Strength scale chosen so that only the frames with the largest shoulder
  // and elbow moments exceed what the muscles can give (searched once,
  // asserted below rather than assumed).
  for (auto& mu : m.muscles) mu.params.max_isometric_force *= SINEW_SO_WEAKEN;
  sinew::engine::PipelineOptions opt;
  const auto r = sinew::engine::runPipeline(m, motion, true, opt);
  ASSERT_TRUE(r.so_ran);
  ASSERT_GT(r.frames, 0);
  const size_t failed = r.so_failure_times.size();
  EXPECT_GT(failed, 0u) << "weakening did not make any frame infeasible";
  EXPECT_LT(failed, size_t(r.frames)) << "every frame failed: no feasible frames to write";
  ASSERT_EQ(r.so_failure_messages.size(), failed);
  for (const auto& msg : r.so_failure_messages) {
    EXPECT_NE(msg.find("constraint violation"), std::string::npos) << msg;
    EXPECT_TRUE(msg.find("r_shoulder_elev") != std::string::npos || msg.find("r_elbow_flex") != std::string::npos)
        << "message does not name the coordinate: " << msg;
  }
  // The rest is written: one SO row per feasible frame, none at a failed time.
  EXPECT_EQ(r.so_activation.rows() + failed, size_t(r.frames));
  EXPECT_EQ(r.so_force.rows(), r.so_activation.rows());
  for (double t : r.so_failure_times)
    EXPECT_EQ(std::count(r.so_activation.time.begin(), r.so_activation.time.end(), t), 0) << t;
  EXPECT_TRUE(allFinite(r.so_activation));
  EXPECT_TRUE(allFinite(r.so_force));
  EXPECT_TRUE(allFinite(r.reactions));
  EXPECT_TRUE(allFinite(r.inverse_dynamics));
  EXPECT_EQ(r.reactions.rows(), size_t(r.frames));
}

}  // namespace
