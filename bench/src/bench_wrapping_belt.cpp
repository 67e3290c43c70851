// Planar tangent - arc - tangent belt length (oracle of the weaving benchmark).
#include <sinew/error.hpp>
#include <sinew/bench/bench_wrapping_belt.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace sinew::bench {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

Eigen::Vector2d leftPerp(const Eigen::Vector2d& d) { return {-d.y(), d.x()}; }

// Common tangent from "circle" a to "circle" b (a point is a circle of radius 0).
// With signed radii rho = -turn * radius the touch points are T = c + rho * n,
// n = leftPerp(d) for the unit travel direction d; T_b - T_a parallel to d means
// (c_b - c_a) . n = rho_a - rho_b, solved here for d.
void commonTangent(const Eigen::Vector2d& ca, double rho_a, const Eigen::Vector2d& cb, double rho_b,
                   Eigen::Vector2d& d, Eigen::Vector2d& Ta, Eigen::Vector2d& Tb, int index) {
  const Eigen::Vector2d delta = cb - ca;
  const double D = delta.norm();
  const double k = rho_a - rho_b;  // requirement: delta . n = k
  if (!(D > std::abs(k)))
    throw Error("planar belt: no common tangent into circle " + std::to_string(index) +
                                " (centre distance " + std::to_string(D) + " <= |radius combination| " +
                                std::to_string(std::abs(k)) + ")");
  const Eigen::Vector2d u = delta / D;
  const Eigen::Vector2d u_perp = leftPerp(u);
  const double c = k / D;
  const double m = std::sqrt(1 - c * c);
  // n = c u + m' u_perp for m' = +-m; d = rightPerp(n); keep the one with d . delta > 0.
  for (double sign : {1.0, -1.0}) {
    const Eigen::Vector2d n = c * u + sign * m * u_perp;
    const Eigen::Vector2d dir(n.y(), -n.x());
    if (dir.dot(delta) > 0) {
      d = dir;
      Ta = ca + rho_a * n;
      Tb = cb + rho_b * n;
      return;
    }
  }
  throw std::logic_error("planar belt: tangent direction not found");
}

}  // namespace

BeltSolution solvePlanarBelt(const Eigen::Vector2d& origin, const std::vector<BeltCircle>& circles,
                             const Eigen::Vector2d& insertion) {
  const std::size_t n = circles.size();
  for (std::size_t i = 0; i < n; ++i)
    if (!(circles[i].radius > 0) || (circles[i].turn != 1 && circles[i].turn != -1))
      throw Error("planar belt: circle " + std::to_string(i) +
                                  " needs radius > 0 and turn = +-1");
  BeltSolution out;
  out.P.resize(n);
  out.Q.resize(n);
  out.arc_length.resize(n);
  out.s_P.resize(n);
  out.s_Q.resize(n);

  // Straight pieces k = 0..n: from node k-1 (origin for k = 0) to node k (insertion
  // for k = n). A point is a circle of radius 0. The touch point on a circle is
  // T = c + rho n with rho = -turn*radius: a circle on the path's left (turn = +1)
  // has its centre at T + radius*leftPerp(d).
  std::vector<Eigen::Vector2d> dir(n + 1);
  for (std::size_t k = 0; k <= n; ++k) {
    const Eigen::Vector2d ca = k == 0 ? origin : circles[k - 1].centre;
    const double rho_a = k == 0 ? 0.0 : -circles[k - 1].turn * circles[k - 1].radius;
    const Eigen::Vector2d cb = k == n ? insertion : circles[k].centre;
    const double rho_b = k == n ? 0.0 : -circles[k].turn * circles[k].radius;
    Eigen::Vector2d Ta, Tb;
    commonTangent(ca, rho_a, cb, rho_b, dir[k], Ta, Tb, static_cast<int>(k));
    if (k > 0) out.Q[k - 1] = Ta;
    if (k < n) out.P[k] = Tb;
  }
  // Arcs: the tangent turns from dir[i] to dir[i+1] in the circle's sense.
  double s = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d from = i == 0 ? origin : out.Q[i - 1];
    s += (out.P[i] - from).norm();
    out.s_P[i] = s;
    const Eigen::Vector2d &a = dir[i], &b = dir[i + 1];
    double angle = std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)) * circles[i].turn;
    if (angle < 0) angle += kTwoPi;
    out.arc_length[i] = angle * circles[i].radius;
    s += out.arc_length[i];
    out.s_Q[i] = s;
  }
  s += (insertion - (n == 0 ? origin : out.Q[n - 1])).norm();
  out.length = s;
  return out;
}

}  // namespace sinew::bench
