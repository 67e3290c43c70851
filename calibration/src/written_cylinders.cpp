// Side and extent of each calibrated cylinder's wraps (see osim_output.hpp).
#include <sinew/calibration/calibrate.hpp>
#include <sinew/calibration/obstacle_set.hpp>
#include <sinew/calibration/osim_output.hpp>

#include <algorithm>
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
  auto add = [&](size_t c, const detail::CylinderWrap<double>& W) {
    if (!(W.weight > 0.5)) return;
    const Eigen::Vector2d m = W.Q.head<2>() + W.Tp.head<2>();
    if (!(m.norm() > 0) || !m.allFinite()) return;
    mid_sum[c] += m.normalized();
    max_z[c] = std::max({max_z[c], std::abs(W.Q.z()), std::abs(W.Tp.z())});
    ++out[c].wraps;
  };
  // The non-smooth path at each configuration (evalPath), keeping its wraps.
  std::vector<detail::CylinderWrap<double>> wraps(mp.cylinders.size());
  std::vector<double> r(mp.coordinates.size());
  for (const ChainPose& pose : prob.poses) {
    for (auto& W : wraps) W.weight = 0;  // a cylinder on no segment does not wrap
    evalPath<double>(mp, *prob.chain, pose, p.data(), hard, r.data(), nullptr, &wraps);
    for (size_t c = 0; c < wraps.size(); ++c) add(c, wraps[c]);
  }
  for (size_t c = 0; c < out.size(); ++c) {
    if (out[c].wraps == 0) continue;
    out[c].gamma = std::atan2(mid_sum[c].y(), mid_sum[c].x());
    out[c].length = 2 * max_z[c] + 0.02;  // 10 mm beyond the farthest contact at each end
  }
  return out;
}

}  // namespace sinew::calibration
