// Side and extent of each calibrated cylinder's wraps (see osim_output.hpp).
#include <sinew/calibration/calibrate.hpp>
#include <sinew/calibration/obstacle_set.hpp>
#include <sinew/calibration/osim_output.hpp>

#include <cmath>

namespace sinew::calibration {

std::vector<WrittenCylinder> writtenCylinders(const MuscleProblem& prob, const Eigen::VectorXd& p) {
  const MusclePath& mp = *prob.path;
  std::vector<WrittenCylinder> out(mp.cylinders.size());
  std::vector<Eigen::Vector2d> mid_sum(mp.cylinders.size(), Eigen::Vector2d::Zero());
  std::vector<double> max_z(mp.cylinders.size(), 0.0);
  Smoothing hard = prob.smoothing;
  hard.smooth = false;
  // A wrap arc runs counter-clockwise from Q to T, less than half a turn (s > 0,
  // Eq. 9): its middle is along Q_xy + T_xy.
  auto add = [&](int c, const detail::CylinderWrap<double>& W) {
    if (!(W.weight > 0.5)) return;
    const Eigen::Vector2d m = W.Q.head<2>() + W.Tp.head<2>();
    if (!(m.norm() > 0) || !m.allFinite()) return;
    mid_sum[static_cast<size_t>(c)] += m.normalized();
    max_z[static_cast<size_t>(c)] = std::max({max_z[static_cast<size_t>(c)], std::abs(W.Q.z()), std::abs(W.Tp.z())});
    ++out[static_cast<size_t>(c)].wraps;
  };
  const double* pp = p.data();
  for (const ChainPose& pose : prob.poses)
    for (const SegmentDef& sd : mp.segments) {
      if (sd.cylinders.empty()) continue;
      const AnchorDef& A = mp.anchors[static_cast<size_t>(sd.anchor_a)];
      const AnchorDef& B = mp.anchors[static_cast<size_t>(sd.anchor_b)];
      auto anchorG = [&](const AnchorDef& a) -> V3<double> {
        const V3<double> u(1e-3 * pp[a.param], 1e-3 * pp[a.param + 1], 1e-3 * pp[a.param + 2]);
        return pose.R_GB[a.body] * u + pose.p_GB[a.body];
      };
      const V3<double> P = anchorG(A), S = anchorG(B);
      const CylinderDef& c1 = mp.cylinders[static_cast<size_t>(sd.cylinders[0])];
      M3<double> R1;
      V3<double> o1;
      detail::cylinderFrame<double>(pose, c1, pp, R1, o1);
      const double rad1 = 1e-3 * pp[c1.param];
      if (sd.cylinders.size() == 1) {
        add(sd.cylinders[0], detail::wrapCylinder<double>(R1.transpose() * (P - o1), R1.transpose() * (S - o1), rad1, hard));
        continue;
      }
      const CylinderDef& c2 = mp.cylinders[static_cast<size_t>(sd.cylinders[1])];
      M3<double> R2;
      V3<double> o2;
      detail::cylinderFrame<double>(pose, c2, pp, R2, o2);
      detail::CylinderWrap<double> W1, W2;
      const detail::TwoCylinders<double> g{R1, R2, o1, o2, rad1, 1e-3 * pp[c2.param], P, S};
      detail::solveTwoCylinders<double>(g, hard, W1, W2);
      add(sd.cylinders[0], W1);
      add(sd.cylinders[1], W2);
    }
  for (size_t c = 0; c < out.size(); ++c) {
    if (out[c].wraps == 0) continue;
    out[c].gamma = std::atan2(mid_sum[c].y(), mid_sum[c].x());
    out[c].length = 2 * max_z[c] + 0.02;  // 10 mm beyond the farthest contact at each end
  }
  return out;
}

}  // namespace sinew::calibration
