// Contact geometry for lift-off / touch-down and initialisation (not in Scholz2015).
//
// Initialisation. For an obstacle on which the path locally runs from A to B, the
// first geodesic is centred at the surface point p0 nearest an anchor (the hint,
// or the point of segment AB deepest in the obstacle), starting in the direction
// of B - A projected onto the tangent plane at p0. Its length is the turning angle
// of the polyline A -> p0 -> B divided by the normal curvature there, i.e. the arc
// a circle of that curvature needs to turn the path by that angle; it is then
// shifted back by half its length so that p0 lies mid-geodesic. A touch-down
// during motion uses the same construction with a tiny turning angle, so the new
// geodesic starts at (almost) zero length at the closest point and the path length
// is continuous.
#include "workspace.hpp"

#include <algorithm>
#include <cmath>

namespace sinew::wrapping::detail {

void neighbourPoints(const PathProblem& pb, const Workspace& ws, int i, Eigen::Vector3d& A_G,
                     Eigen::Vector3d& B_G) {
  A_G = pb.origin_G;
  B_G = pb.insertion_G;
  // ws.active is sorted; find the last active index < i and the first > i.
  const auto it = std::lower_bound(ws.active.begin(), ws.active.end(), i);
  const std::size_t pos = std::size_t(it - ws.active.begin());
  if (pos > 0) A_G = ws.geos[pos - 1].Q.x;
  std::size_t next = pos;
  if (next < ws.active.size() && ws.active[next] == i) ++next;
  if (next < ws.active.size()) B_G = ws.geos[next].P.x;
}

Eigen::Vector3d deepestPoint(const Obstacle& o, const Eigen::Vector3d& A_G, const Eigen::Vector3d& B_G,
                             double& min_distance) {
  const Eigen::Isometry3d X_SG = o.X_GS.inverse();
  double lambda = 0;
  min_distance = o.surface->minDistanceOnSegment(X_SG * A_G, X_SG * B_G, lambda);
  return A_G + lambda * (B_G - A_G);
}

// Hinted sides. A hint only chooses the side of a contact (Obstacle::hint_G): from
// the point c of the local segment A -> B deepest inside the obstacle (depth
// -d > 0), the anchor lies along v, the outward normal at the hint's projection
// onto the surface less its component along B - A. This keeps c's position along
// the surface (e.g. its height on a cylinder, whatever the hint's height). The
// anchor is c + (-d) v (the original rule). With reach_side, when that point's
// projection onto the surface is not on the hinted side (normal . v <= 0), the
// anchor is instead the point where the ray c + t v leaves the solid (t bisected
// to 1e-12 of the depth): stepping by the depth stays on c's side of a cylinder's
// axis when the segment passes more than R/2 off the axis on the side opposite the
// hint, and the projection then silently dropped the hint. reach_side is used only
// by the hinted contact set (path_solve_steps.cpp, hintedContactSet); the
// straight-line cold start keeps the original rule, on which the arm26 paths with
// OpenSim's quadrant hints depend (Arm26Validation.OneSidedTrilongglenWraps...,
// ObstacleSet.TrilongWithoutIdleEllipsoidMatchesEngine: the reached side there
// starts Newton on another branch).
bool hintedAnchor(const Obstacle& o, const Eigen::Vector3d& A_G, const Eigen::Vector3d& B_G,
                  const Eigen::Vector3d& c_G, Eigen::Vector3d& anchor_G, bool reach_side) {
  if (!o.hint_G) return false;
  const Surface& S = *o.surface;
  const Eigen::Isometry3d X_SG = o.X_GS.inverse();
  const Eigen::Vector3d c = X_SG * c_G;
  const double depth = -S.signedDistance(c);
  if (!(depth > 0)) return false;
  Eigen::Vector3d u = X_SG.linear() * (B_G - A_G);
  if (u.norm() > 0) u.normalize();
  Eigen::Vector3d v = S.normal(S.projectToSurface(X_SG * *o.hint_G));
  v -= v.dot(u) * u;
  if (!(v.norm() > 1e-9)) return false;
  v.normalize();
  const Eigen::Vector3d step = c + depth * v;
  if (!reach_side || S.normal(S.projectToSurface(step)).dot(v) > 0) {
    anchor_G = o.X_GS * step;
    return true;
  }
  double lo = 0, hi = depth;
  for (int k = 0; !(S.signedDistance(c + hi * v) > 0); ++k) {
    if (k > 40) return false;  // the ray never leaves (unbounded solid along v)
    lo = hi;
    hi *= 2;
  }
  for (int it = 0; it < 80 && hi - lo > 1e-12 * depth; ++it) {
    const double mid = 0.5 * (lo + hi);
    (S.signedDistance(c + mid * v) > 0 ? hi : lo) = mid;
  }
  anchor_G = o.X_GS * (c + hi * v);
  return anchor_G.allFinite();
}

GeodesicParams makeContactGeodesic(const Obstacle& o, const Eigen::Vector3d& A_G,
                                   const Eigen::Vector3d& B_G, const Eigen::Vector3d& anchor_G) {
  const Eigen::Isometry3d X_SG = o.X_GS.inverse();
  const Surface& S = *o.surface;
  const Eigen::Vector3d A = X_SG * A_G, B = X_SG * B_G;
  GeodesicParams g;
  g.p_S = S.projectToSurface(X_SG * anchor_G);
  const Eigen::Vector3d N = S.normal(g.p_S);
  Eigen::Vector3d d = B - A;
  d -= d.dot(N) * N;
  if (d.norm() < 1e-12 * (1.0 + (B - A).norm())) {  // segment along the normal: any tangent
    d = N.unitOrthogonal();
  }
  g.t_S = d.normalized();
  g.length = 0;
  // Turning angle of A -> p0 -> B and the arc length to turn it at curvature |kn|.
  const Eigen::Vector3d u = g.p_S - A, w = B - g.p_S;
  const double nu = u.norm(), nw = w.norm();
  if (nu < 1e-12 || nw < 1e-12) return g;
  const double turn = std::acos(std::clamp(u.dot(w) / (nu * nw), -1.0, 1.0));
  double kn = 0, tau = 0;
  S.curvatures(g.p_S, g.t_S, kn, tau);
  if (!(std::abs(kn) > 1e-12) || !(turn > 1e-9)) return g;
  // 0.8: the turn at p0 overestimates the turn of the tangent-to-tangent path.
  // Capped by the neighbour distances: a nearly straight direction (kn ~ 0, e.g.
  // along a cylinder's axis) must not produce a huge first geodesic.
  const double l0 = std::min(0.8 * turn / std::abs(kn), 0.5 * std::min(nu, nw));
  // Centre the geodesic on p0: shoot backwards by l0/2 and start from there.
  GeodesicParams back = g;
  back.length = -0.5 * l0;
  GeodesicEnds ends;
  S.shoot(back, ends, nullptr);
  if (!ends.Q.x.allFinite() || !ends.Q.t.allFinite()) return g;
  g.p_S = ends.Q.x;
  g.t_S = ends.Q.t;
  g.length = l0;
  return g;
}

}  // namespace sinew::wrapping::detail
