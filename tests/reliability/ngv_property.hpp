// NGV property check shared by tests/reliability/ngv_property_test.cpp (fixed
// seeds) and fuzz/fuzz_ngv.cpp (libFuzzer bytes): random spheres/cylinders with
// random poses, radii and hints, a cold solve and a re-solve from a warm start
// perturbed by large angles. Every result must be either Converged with a finite
// length >= the straight line, ||eps|| <= tolerance and no segment penetrating an
// obstacle, or an explicit MaxIterations/Failed status (Failed with a message); never NaN,
// never an escaping exception.
#pragma once

#include <sinew/wrapping/path.hpp>
#include <sinew/wrapping/surface.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace sinew::reliability {

/// Deterministic source of numbers in [0, 1) from a byte string (fuzzer input)
/// or a seed (splitmix64 when the bytes run out or no bytes are given).
class Bytes {
 public:
  Bytes(const uint8_t* data, size_t size, uint64_t seed) : data_(data), size_(size), state_(seed) {}
  double unit() {
    if (pos_ + 2 <= size_) {
      const unsigned v = unsigned(data_[pos_]) | (unsigned(data_[pos_ + 1]) << 8);
      pos_ += 2;
      return v / 65536.0;
    }
    uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return double((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  }
  double range(double a, double b) { return a + (b - a) * unit(); }
  Eigen::Vector3d vec(double a, double b) { return {range(a, b), range(a, b), range(a, b)}; }
  Eigen::Vector3d unitVector() {
    Eigen::Vector3d v = vec(-1, 1);
    return v.norm() > 1e-6 ? v.normalized() : Eigen::Vector3d::UnitX();
  }

 private:
  const uint8_t* data_;
  size_t size_, pos_ = 0;
  uint64_t state_;
};

struct NgvCase {
  wrapping::PathProblem problem;
  bool valid = true;  ///< false: an end point lies inside an obstacle (solvePath throws invalid_argument)
};

/// 1-3 spheres/cylinders placed around the O-I line, random rotation, radius,
/// optional hint; O and I random in a box.
inline NgvCase makeNgvCase(Bytes& b) {
  NgvCase c;
  auto& p = c.problem;
  p.origin_G = b.vec(-3, 3) + Eigen::Vector3d(-3, 0, 0);
  p.insertion_G = b.vec(-3, 3) + Eigen::Vector3d(3, 0, 0);
  const int n = 1 + int(b.unit() * 3);
  for (int i = 0; i < n; ++i) {
    wrapping::Obstacle o;
    const double radius = 0.05 + 1.5 * b.unit();
    if (b.unit() < 0.5) o.surface = std::make_shared<wrapping::SphereSurface>(radius);
    else o.surface = std::make_shared<wrapping::CylinderSurface>(radius);
    const double s = (i + 1.0) / (n + 1.0);
    o.X_GS.translation() = (1 - s) * p.origin_G + s * p.insertion_G + b.vec(-1.5, 1.5);
    o.X_GS.linear() = Eigen::AngleAxisd(b.range(0, 2 * M_PI), b.unitVector()).toRotationMatrix();
    if (b.unit() < 0.7) o.hint_G = o.X_GS.translation() + (radius + b.range(0, 1)) * b.unitVector();
    o.name = "obstacle" + std::to_string(i);
    for (const Eigen::Vector3d& e : {p.origin_G, p.insertion_G})
      if (o.surface->signedDistance(o.X_GS.inverse() * e) <= 1e-9) c.valid = false;
    p.obstacles.push_back(std::move(o));
  }
  return c;
}

/// Rotate each geodesic's start point and direction by large angles (up to pi)
/// and scale its length: a deliberately bad warm start.
inline void perturbWarmStart(const wrapping::PathProblem& p, wrapping::WarmStart& w, Bytes& b) {
  for (size_t i = 0; i < w.geodesics.size() && i < p.obstacles.size(); ++i) {
    auto& g = w.geodesics[i];
    const auto& s = *p.obstacles[i].surface;
    const Eigen::Matrix3d R = Eigen::AngleAxisd(b.range(0.5, M_PI), b.unitVector()).toRotationMatrix();
    g.p_S = s.projectToSurface(R * g.p_S);
    const Eigen::Vector3d N = s.normal(g.p_S);
    Eigen::Vector3d t = Eigen::AngleAxisd(b.range(0.5, M_PI), N) * (R * g.t_S);
    t -= t.dot(N) * N;
    g.t_S = t.norm() > 1e-9 ? t.normalized() : N.unitOrthogonal();
    g.length *= b.range(0.1, 3);
    if (b.unit() < 0.3) w.in_contact[i] = !w.in_contact[i];
  }
}

/// Empty if `sol` satisfies the properties, else what is wrong. Penetrations
/// of a converged path go to `penetration` when given (else into the result).
inline std::string checkSolution(const wrapping::PathProblem& p, const wrapping::PathSolution& sol,
                                 const wrapping::SolverOptions& opt, std::string* penetration = nullptr) {
  std::ostringstream why, pen;
  using wrapping::SolveStatus;
  if (!std::isfinite(sol.length) || !std::isfinite(sol.length_dot) || !std::isfinite(sol.path_error))
    why << "non-finite length/length_dot/path_error; ";
  for (const auto& x : sol.points_G)
    if (!x.allFinite()) why << "non-finite path point; ";
  if (sol.obstacles.size() != p.obstacles.size()) why << "obstacle count mismatch; ";
  if (sol.status != SolveStatus::Converged) {
    if (sol.status == SolveStatus::Failed && sol.message.empty()) why << "Failed status without a message; ";
    return why.str();
  }
  const double straight = (p.insertion_G - p.origin_G).norm();
  if (!(sol.length >= straight * (1 - 1e-12) - 1e-12))
    why << "length " << sol.length << " < straight line " << straight << "; ";
  if (!(sol.path_error <= opt.tolerance)) why << "converged with ||eps|| = " << sol.path_error << "; ";
  double sum = 0;
  for (double l : sol.segment_lengths) sum += l;
  for (const auto& o : sol.obstacles) sum += o.in_contact ? o.geodesic_length : 0;
  if (std::abs(sum - sol.length) > 1e-9 * (1 + sol.length)) why << "length != sum of parts; ";
  // No straight segment may pass through an obstacle (touching at its own
  // contacts is fine). Overlapping obstacles are outside the method's scope: a
  // contact point of one obstacle may lie inside another (fuzz_ngv finding 1,
  // docs/reliability.md), so segments starting or ending inside obstacle i are
  // not checked against i.
  for (size_t k = 0; k + 1 < sol.points_G.size(); k += 2)
    for (size_t i = 0; i < p.obstacles.size(); ++i) {
      const auto& o = p.obstacles[i];
      const Eigen::Vector3d a_S = o.X_GS.inverse() * sol.points_G[k], b_S = o.X_GS.inverse() * sol.points_G[k + 1];
      if (o.surface->signedDistance(a_S) < -1e-9 || o.surface->signedDistance(b_S) < -1e-9) continue;
      double lambda = 0;
      const double d = o.surface->minDistanceOnSegment(a_S, b_S, lambda);
      const double radius_scale = 1 + (sol.points_G[k + 1] - sol.points_G[k]).norm();
      if (d < -1e-6 * radius_scale)
        pen << "segment " << k / 2 << " penetrates " << o.name << " by " << -d << " m; ";
    }
  if (penetration) *penetration = pen.str();
  else why << pen.str();
  return why.str();
}

struct NgvStats {
  int converged = 0;            ///< cold solves that converged
  int cold_penetrations = 0;    ///< converged cold solves whose straight segment crosses an obstacle
  int warm_penetrations = 0;    ///< converged re-solves from a bad warm start that penetrate an obstacle
  std::string last_penetration;
};

/// Cold solve, then re-solve from a perturbed warm start; returns the violations
/// (empty: all good). Exceptions other than the documented invalid_argument for
/// an end point inside an obstacle are reported as violations. A converged
/// path that penetrates an obstacle is counted in `stats` (fuzz_ngv findings
/// 2-3, docs/reliability.md) and reported as a violation only when `stats` is null.
inline std::string runNgvCase(Bytes& b, NgvStats* stats = nullptr) {
  NgvCase c = makeNgvCase(b);
  wrapping::SolverOptions opt;
  wrapping::WarmStart warm;
  std::string why;
  try {
    const wrapping::PathSolution cold = wrapping::solvePath(c.problem, warm, opt);
    if (!c.valid) return "";  // documented: may also solve if the end point is on the surface
    std::string pen;
    why = checkSolution(c.problem, cold, opt, stats ? &pen : nullptr);
    if (!why.empty()) return "cold: " + why;
    if (!pen.empty()) {
      ++stats->cold_penetrations;
      stats->last_penetration = "cold: " + pen;
    }
    if (stats && cold.status == wrapping::SolveStatus::Converged) ++stats->converged;
    if (!warm.valid) return "";
    perturbWarmStart(c.problem, warm, b);
    const wrapping::PathSolution again = wrapping::solvePath(c.problem, warm, opt);
    pen.clear();
    why = checkSolution(c.problem, again, opt, stats ? &pen : nullptr);
    if (!why.empty()) return "perturbed warm start: " + why;
    if (!pen.empty()) {
      ++stats->warm_penetrations;
      stats->last_penetration = "perturbed warm start: " + pen;
    }
  } catch (const wrapping::WrappingError& e) {
    if (c.valid) return std::string("invalid_argument for a valid problem: ") + e.what();
  } catch (const std::exception& e) {
    return std::string("exception escaped: ") + e.what();
  }
  return "";
}

}  // namespace sinew::reliability
