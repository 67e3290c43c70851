// Side and extent of each calibrated cylinder's wraps (see osim_output.hpp).
#include <sinew/calibration/calibrate.hpp>
#include <sinew/calibration/obstacle_set.hpp>
#include <sinew/calibration/osim_output.hpp>
#include <sinew/wrapping/opensim_cylinder.hpp>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace sinew::calibration {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kGammaSteps = 72;  // candidate turns of the frame about the axis: every 5 degrees

// One cylinder at one configuration: its segment's end points in its frame, the
// obstacle set's decision (a counter-clockwise wrap about +z, Eq. 9).
struct Sample {
  Eigen::Vector3d P, S;
  bool wraps = false;
};

// Configurations where OpenSim's rule for quadrant "x" in the frame turned by
// gamma about z (wrapping/opensim_cylinder.hpp) makes the same decision as the
// obstacle set and, where both wrap, winds the same way (counter-clockwise).
int agreements(const std::vector<Sample>& samples, double R, double gamma) {
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(-gamma, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  int n = 0;
  for (const Sample& s : samples) {
    const Eigen::Vector3d A = Rz * s.P, B = Rz * s.S;
    if (A.head<2>().norm() <= R || B.head<2>().norm() <= R) {  // OpenSim: no wrap with an end point inside
      n += s.wraps ? 0 : 1;
      continue;
    }
    const bool os = wrapping::openSimConstrainedCylinderWraps(A, B, R, 0, 1.0);
    if (os != s.wraps) continue;
    if (!os) {
      ++n;
      continue;
    }
    const wrapping::CylinderWrapSide side = wrapping::openSimCylinderWrapSide(A, B, R, 0, 1.0);
    n += side.decided && side.sense > 0 ? 1 : 0;
  }
  return n;
}

double angularDistance(double a, double b) { return std::abs(std::remainder(a - b, 2 * kPi)); }

}  // namespace

std::vector<WrittenCylinder> writtenCylinders(const MuscleProblem& prob, const Eigen::VectorXd& p) {
  const MusclePath& mp = *prob.path;
  std::vector<WrittenCylinder> out(mp.cylinders.size());
  std::vector<Eigen::Vector2d> mid_sum(mp.cylinders.size(), Eigen::Vector2d::Zero());
  std::vector<double> max_z(mp.cylinders.size(), 0.0);
  std::vector<std::vector<Sample>> samples(mp.cylinders.size());
  Smoothing hard = prob.smoothing;
  hard.smooth = false;
  // A wrap arc runs counter-clockwise from Q to T, less than half a turn (s > 0,
  // Eq. 9): its middle is along Q_xy + T_xy.
  auto add = [&](size_t c, const detail::CylinderWrap<double>& W, bool on_segment) {
    if (!on_segment) return;
    const bool wraps = W.weight > 0.5;
    samples[c].push_back({W.P, W.S, wraps});
    if (!wraps) return;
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
    for (auto& W : wraps) W.weight = -1;  // marks a cylinder on no segment
    evalPath<double>(mp, *prob.chain, pose, p.data(), hard, r.data(), nullptr, &wraps);
    for (size_t c = 0; c < wraps.size(); ++c) add(c, wraps[c], wraps[c].weight >= 0);
  }
  for (size_t c = 0; c < out.size(); ++c) {
    out[c].configurations = static_cast<int>(samples[c].size());
    if (out[c].wraps == 0) continue;
    // The turn that makes OpenSim's one-sided rule agree with the obstacle set at
    // the most configurations; of equals, the one nearest the mean middle of the
    // arcs (which alone fails when the arcs' middles spread over half a turn).
    const double mean_mid = std::atan2(mid_sum[c].y(), mid_sum[c].x());
    const double R = 1e-3 * p[mp.cylinders[c].param];
    double best = mean_mid;
    int best_n = agreements(samples[c], R, mean_mid);
    for (int k = 0; k < kGammaSteps; ++k) {
      const double g = -kPi + 2 * kPi * k / kGammaSteps;
      const int n = agreements(samples[c], R, g);
      if (n > best_n || (n == best_n && angularDistance(g, mean_mid) < angularDistance(best, mean_mid))) {
        best = g;
        best_n = n;
      }
    }
    out[c].gamma = best;
    out[c].quadrant_agrees = best_n;
    out[c].length = 2 * max_z[c] + 0.02;  // 10 mm beyond the farthest contact at each end
  }
  return out;
}

}  // namespace sinew::calibration
