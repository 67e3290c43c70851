// The steps of solvePath that act on the warm start and the workspace:
// validation, loading and storing the active obstacles, the cold start, the
// outputs (Scholz2015 Eqs. 74, 81) and the Jacobi-field check of a contact.
// The solve loop that calls them is path_solve.cpp.
#include "path_solve_steps.hpp"

#include <sinew/wrapping/errors.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace sinew::wrapping::detail {

namespace {

Eigen::Vector3d pointVelocity(const Obstacle& o, const Eigen::Vector3d& p_G) {
  return o.v_GS + o.w_GS.cross(p_G - o.X_GS.translation());
}

}  // namespace

std::string obstacleLabel(const PathProblem& pb, std::size_t i) {
  const Obstacle& o = pb.obstacles[i];
  std::string s = "obstacle " + std::to_string(i);
  if (!o.name.empty()) s += " ('" + o.name + "')";
  if (o.surface) s += " [" + o.surface->typeName() + "]";
  return s;
}

// ---- End points on a surface -------------------------------------------------
// An end point within kOnSurface |I - O| of an obstacle's surface (either side)
// is on it, not inside. solvePath moves it exactly onto the surface (by at most
// that tolerance, 2e-11 m on a 0.2 m path: the length changes by at most as much,
// the solver's own accuracy) and, when that obstacle is the first (last) contact,
// the contact starts (ends) at the end point: P = O (Q = I). The straight segment
// O -> P then has zero length and no direction, so the conditions of Scholz2015
// Eq. (14) at that end are replaced by P = O (newton.cpp, pinEnd), and the rate
// of Eq. (81) takes the geodesic's tangent there as the segment direction (its
// limit as O lifts off the surface). Going outwards from an end on a surface, the
// straight line does not enter the obstacle and the path has no contact there.
// Not covered: sensitivities (sensitivity.hpp) of a path with a pinned end.
constexpr double kOnSurface = 1e-10;

double onSurfaceTolerance(const PathProblem& pb) {
  return kOnSurface * ((pb.insertion_G - pb.origin_G).norm() + 1e-9);
}

EndPins validate(const PathProblem& pb) {
  if (!pb.origin_G.allFinite() || !pb.insertion_G.allFinite())
    throw WrappingError("solvePath: origin and insertion must be finite");
  const double tol = onSurfaceTolerance(pb);
  EndPins pins;
  for (std::size_t i = 0; i < pb.obstacles.size(); ++i) {
    const Obstacle& o = pb.obstacles[i];
    if (!o.surface) throw WrappingError("solvePath: " + obstacleLabel(pb, i) + " has no surface");
    if (!o.X_GS.matrix().allFinite())
      throw WrappingError("solvePath: " + obstacleLabel(pb, i) + " has a non-finite pose");
    const Eigen::Isometry3d X_SG = o.X_GS.inverse();
    const double d_O = o.surface->signedDistance(X_SG * pb.origin_G);
    const double d_I = o.surface->signedDistance(X_SG * pb.insertion_G);
    if (!(d_O >= -tol)) throw WrappingError("solvePath: the origin lies inside " + obstacleLabel(pb, i));
    if (!(d_I >= -tol)) throw WrappingError("solvePath: the insertion lies inside " + obstacleLabel(pb, i));
    if (d_O <= tol && pins.origin < 0) pins.origin = int(i);
    if (d_I <= tol && pins.insertion < 0) pins.insertion = int(i);
  }
  return pins;
}

PathProblem snapEndsToSurfaces(const PathProblem& pb, const EndPins& pins) {
  PathProblem out = pb;
  auto snap = [&](int i, Eigen::Vector3d& p_G) {
    if (i < 0) return;
    const Obstacle& o = pb.obstacles[std::size_t(i)];
    const Eigen::Vector3d x = o.X_GS * o.surface->projectToSurface(o.X_GS.inverse() * p_G);
    if (x.allFinite()) p_G = x;
  };
  snap(pins.origin, out.origin_G);
  snap(pins.insertion, out.insertion_G);
  return out;
}

void loadActive(const WarmStart& warm, Workspace& ws) {
  ws.active.clear();
  for (std::size_t i = 0; i < warm.in_contact.size(); ++i)
    if (warm.in_contact[i]) {
      ws.params[ws.active.size()] = warm.geodesics[i];
      ws.active.push_back(int(i));
    }
}

// A warm start kept from another surface (the caller resized or reshaped an obstacle
// between solves, e.g. during calibration) may hold start points off the surface: put
// them back on it, with the start direction made tangent, so Newton starts from a
// geodesic of the current surface instead of failing its first line search.
void reprojectWarmStart(const PathProblem& pb, WarmStart& warm, double tol) {
  for (std::size_t i = 0; i < warm.in_contact.size(); ++i) {
    if (!warm.in_contact[i]) continue;
    const Surface& s = *pb.obstacles[i].surface;
    GeodesicParams& g = warm.geodesics[i];
    if (!(std::abs(s.signedDistance(g.p_S)) > tol)) continue;
    const Eigen::Vector3d p = s.projectToSurface(g.p_S);
    const Eigen::Vector3d N = s.normal(p);
    const Eigen::Vector3d t = g.t_S - g.t_S.dot(N) * N;
    if (!p.allFinite() || !(t.norm() > 1e-12)) continue;  // leave it to the repair rounds
    g.p_S = p;
    g.t_S = t.normalized();
  }
}

void storeActive(WarmStart& warm, const Workspace& ws) {
  for (std::size_t k = 0; k < ws.active.size(); ++k)
    warm.geodesics[std::size_t(ws.active[k])] = ws.params[k];
}


namespace {

// The rule for a cold start with no preferred side (docs/wrapping_surfaces.md,
// "Cold starts with no preferred side"). The contact of a penetrated obstacle
// starts at the surface point nearest c, the point of the line O -> I deepest
// inside it, i.e. on the side the line passes. When c lies on (within 1e-6 of the
// penetration depth of) the set where that nearest point is not unique -- a
// cylinder's axis, a sphere's or ellipsoid's centre, a torus's core circle -- the
// side is undefined (the projection falls back to an arbitrary point, e.g. one on
// the line itself, from which Newton cannot start). Detected by probing: c moved
// by +-eta along either of two perpendiculars w1, w2 of the line projects to
// surface points whose normals point apart (dot < 0). Then the side is fixed by:
//   w1 = normalize(e_k x u), e_k the S-frame axis least aligned with the line
//        direction u (lowest index on ties), w2 = u x w1;
//   among the 16 directions e_j = cos(j pi/8) w1 + sin(j pi/8) w2 (j = 0..15),
//   the one along which the surface is nearest to c (ray distance; ties within
//   kSideTie relative go to the lowest j), i.e. the side needing the least push;
//   the contact is anchored at that surface point.
// Non-degenerate starts only run the probe: their anchor (and result) is unchanged.
// kSideTie: ray distances are bisected to 1e-15 relative; a line offset by delta
// from the axis/centre changes two opposite ray distances by -+delta, so a line
// inside the probe (|delta| < 1e-6 depth) but more than ~1e-12 R off the axis
// still starts on the side it passes (the side is continuous in the offset); only
// round-off-level offsets are ties.
constexpr int kSideDirections = 16;
constexpr double kSideTie = 1e-12;

double rayDistance(const Surface& s, const Eigen::Vector3d& c, const Eigen::Vector3d& e, double depth) {
  double lo = 0, hi = depth;
  int k = 0;
  while (!(s.signedDistance(c + hi * e) > 0)) {
    lo = hi;
    hi *= 2;
    if (++k > 40) return std::numeric_limits<double>::infinity();
  }
  for (int it = 0; it < 80 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (s.signedDistance(c + mid * e) > 0 ? hi : lo) = mid;
  }
  return hi;
}

// If c (deepest point of O -> I in obstacle o, depth -d > 0) has no preferred
// side, returns true with anchor_G on the side chosen by the rule above and a
// description of the choice in `why`.
bool noPreferredSide(const Obstacle& o, const Eigen::Vector3d& O_G, const Eigen::Vector3d& I_G,
                     const Eigen::Vector3d& c_G, double d, Eigen::Vector3d& anchor_G, std::string& why) {
  const Surface& S = *o.surface;
  const Eigen::Isometry3d X_SG = o.X_GS.inverse();
  const Eigen::Vector3d c = X_SG * c_G;
  const Eigen::Vector3d line = X_SG.linear() * (I_G - O_G);
  if (!(line.norm() > 0) || !(d < 0)) return false;
  const Eigen::Vector3d u = line.normalized();
  int k = 0;
  for (int j = 1; j < 3; ++j)
    if (std::abs(u[j]) < std::abs(u[k])) k = j;
  const Eigen::Vector3d w1 = Eigen::Vector3d::Unit(k).cross(u).normalized();
  const Eigen::Vector3d w2 = u.cross(w1);
  const double depth = -d, eta = 1e-6 * depth;
  bool degenerate = false;
  for (const Eigen::Vector3d& w : {w1, w2}) {
    const Eigen::Vector3d np = S.normal(S.projectToSurface(c + eta * w));
    const Eigen::Vector3d nm = S.normal(S.projectToSurface(c - eta * w));
    if (!np.allFinite() || !nm.allFinite() || np.dot(nm) < 0) degenerate = true;
  }
  if (!degenerate) return false;
  int best = -1;
  double tbest = std::numeric_limits<double>::infinity();
  Eigen::Vector3d ebest = w1;
  for (int j = 0; j < kSideDirections; ++j) {
    const double a = 2 * M_PI * j / kSideDirections;
    const Eigen::Vector3d e = std::cos(a) * w1 + std::sin(a) * w2;
    const double t = rayDistance(S, c, e, depth);
    if (best < 0 || t < tbest * (1 - kSideTie)) {
      best = j;
      tbest = t;
      ebest = e;
    }
  }
  if (!std::isfinite(tbest)) return false;
  anchor_G = o.X_GS * (c + tbest * ebest);
  why = "direction " + std::to_string(best) + "/" + std::to_string(kSideDirections) +
        " about the line from its first perpendicular, surface at " + std::to_string(tbest) + " m";
  return true;
}

// First geodesic of a contact that starts at the end point A (from_A) and/or ends
// at the end point B (to_B) lying on, or near (at height h >= 0 above), the surface
// of o ("End points on a surface"). Starting from A: at the surface point A0
// nearest A, in the direction of B - A made tangent, long enough to turn the path
// by the angle phi at which the segment A -> B dips below the tangent plane
// (phi / |kn|, at most half of |B - A|); for h > 0 first moved along the surface by
// sqrt(2 h / |kn|), where a sphere of radius 1/|kn| has the tangent point from A.
// Ending at B: the same from B shot backwards. Both: from A, the chord length.
// An end point E near the surface of o: 0 <= signed distance <= kNearEnd |I - O|.
// Its contact then starts from endGeodesic: from the deepest point of the line,
// Newton had converged to wrong stationary paths (the path reversing at the
// contact) for a sphere with E at 1e-9 ... 1e-5 m over it.
constexpr double kNearEnd = 1e-3;
bool nearEnd(const PathProblem& pb, const Obstacle& o, const Eigen::Vector3d& E_G) {
  const double h = o.surface->signedDistance(o.X_GS.inverse() * E_G);
  return h >= 0 && h <= kNearEnd * (pb.insertion_G - pb.origin_G).norm();
}

GeodesicParams endGeodesic(const Obstacle& o, const Eigen::Vector3d& A_G, const Eigen::Vector3d& B_G,
                           bool from_A, bool to_B) {
  const Surface& S = *o.surface;
  const Eigen::Isometry3d X_SG = o.X_GS.inverse();
  const Eigen::Vector3d A = X_SG * A_G, B = X_SG * B_G, D = B - A;
  const Eigen::Vector3d E = from_A ? A : B;  // the end point on (or near) the surface
  GeodesicParams g;
  g.p_S = S.projectToSurface(E);
  const Eigen::Vector3d N = S.normal(g.p_S);
  Eigen::Vector3d d = D - D.dot(N) * N;
  if (d.norm() < 1e-12 * (1.0 + D.norm())) d = N.unitOrthogonal();  // along the normal: any tangent
  g.t_S = d.normalized();
  if (from_A && to_B) {
    g.length = D.norm();
    return g;
  }
  const double dip = std::atan2(from_A ? -D.dot(N) : D.dot(N), d.norm());  // > 0 when the segment enters
  double kn = 0, tau = 0;
  S.curvatures(g.p_S, g.t_S, kn, tau);
  double l0 = 0.5 * D.norm();
  if (std::abs(kn) > 1e-12 && dip > 0) l0 = std::min(dip / std::abs(kn), l0);
  const double h = std::max(0.0, S.signedDistance(E));
  const double s0 = std::abs(kn) > 1e-12 ? std::min(std::sqrt(2 * h / std::abs(kn)), 0.5 * l0) : 0.0;
  // From A: shoot s0 forwards to the start; to B: shoot l0 + s0 backwards.
  GeodesicParams shot = g;
  shot.length = from_A ? s0 : -(l0 + s0);
  if (shot.length != 0) {
    GeodesicEnds ends;
    S.shoot(shot, ends, nullptr);
    if (ends.Q.x.allFinite() && ends.Q.t.allFinite()) {
      g.p_S = ends.Q.x;
      g.t_S = ends.Q.t;
    }
  }
  g.length = l0;
  return g;
}

// After the hinted contact set: block Gauss-Seidel on the contacts (the "tangent
// points with the neighbours' positions"). Each contact alone is solved by NGV
// Newton (Scholz2015 Eq. 63) as a one-obstacle path between its neighbours' current
// end points (the previous contact's Q or O, the next contact's P or I), in path
// order, three sweeps; a contact keeps its new geodesic only if that solve
// converged with a positive length. The whole path's Newton then starts from
// geodesics that are each tangent to their neighbours on the hinted sides, where
// from the anchors alone it could wander to the other side or not converge.
void relaxContacts(const PathProblem& pb, WarmStart& warm) {
  const std::size_t n = pb.obstacles.size();
  std::vector<std::size_t> on;
  for (std::size_t i = 0; i < n; ++i)
    if (warm.in_contact[i]) on.push_back(i);
  if (on.size() < 2) return;
  auto endPoint = [&](std::size_t i, bool at_Q) {
    const Obstacle& o = pb.obstacles[i];
    GeodesicParams g = warm.geodesics[i];
    if (!at_Q) return Eigen::Vector3d(o.X_GS * g.p_S);
    GeodesicEnds e;
    o.surface->shoot(g, e, nullptr);
    return Eigen::Vector3d(o.X_GS * e.Q.x);
  };
  Workspace sub;
  sub.reserve(1);
  SolverOptions opt;
  for (int sweep = 0; sweep < 3; ++sweep)
    for (std::size_t k = 0; k < on.size(); ++k) {
      PathProblem one;
      one.origin_G = k == 0 ? pb.origin_G : endPoint(on[k - 1], true);
      one.insertion_G = k + 1 < on.size() ? endPoint(on[k + 1], false) : pb.insertion_G;
      one.obstacles = {pb.obstacles[on[k]]};
      sub.active.assign(1, 0);
      sub.params[0] = warm.geodesics[on[k]];
      const NewtonOutcome out = runNewton(one, sub, 20, opt);
      if (out.converged && sub.params[0].length > 0 && sub.params[0].p_S.allFinite())
        warm.geodesics[on[k]] = sub.params[0];
    }
}

// Hinted contact set of a cold start (docs/wrapping_surfaces.md, "Hinted sides").
// The straight line O -> I decides which obstacles it touches, but a path held on
// its hinted sides does not follow that line: e.g. an S-shaped path over the top
// of a sphere and under the following cylinder reaches the cylinder although the
// line misses it, and the sphere alone (without the cylinder) has no locally
// shortest path on its hinted side, so Newton on the line's contact set drifts to
// the other side. So each hinted, unforced obstacle is decided again from the
// segment between its neighbours' anchors (the previous and next contacts' anchors,
// or O and I): in contact if that segment enters it, anchored on its hinted side
// (hintedAnchor), else not in contact. Two Gauss-Seidel sweeps in path order (the
// second sees the first's anchors); the geodesics are then built from the anchors
// as before (makeContactGeodesic: the tangent directions from the neighbours).
void hintedContactSet(const PathProblem& pb, double tol, std::vector<bool>& in_contact,
                      std::vector<Eigen::Vector3d>& anchor, std::vector<ColdStartRule>& rules) {
  const std::size_t n = pb.obstacles.size();
  bool any = false;
  for (const Obstacle& o : pb.obstacles) any = any || (o.hint_G && !o.forced);
  if (!any) return;
  for (int sweep = 0; sweep < 2; ++sweep)
    for (std::size_t i = 0; i < n; ++i) {
      const Obstacle& o = pb.obstacles[i];
      if (!o.hint_G || o.forced) continue;
      Eigen::Vector3d A = pb.origin_G, B = pb.insertion_G;
      for (std::size_t j = i; j-- > 0;)
        if (in_contact[j]) {
          A = anchor[j];
          break;
        }
      for (std::size_t j = i + 1; j < n; ++j)
        if (in_contact[j]) {
          B = anchor[j];
          break;
        }
      double d = 0;
      const Eigen::Vector3d c = detail::deepestPoint(o, A, B, d);
      const bool was = in_contact[i];
      in_contact[i] = d < -tol;
      if (!in_contact[i]) {
        rules[i] = ColdStartRule::None;
      } else if (detail::hintedAnchor(o, A, B, c, anchor[i], true)) {
        rules[i] = ColdStartRule::Hint;
      } else if (!was) {  // no usable hint direction: the side the segment passes
        anchor[i] = c;
        rules[i] = ColdStartRule::StraightLine;
      }  // else: keep the straight line's anchor and rule (e.g. nearest-perpendicular)
    }
}

}  // namespace

// Cold start from the straight line O -> I: every obstacle the line penetrates is
// in contact, centred at its hint (fixes the wrap side) or else at the point of the
// line deepest inside it (the side the straight line passes; if that side is
// undefined, the side of the nearest surface point in the plane perpendicular to
// the line, see noPreferredSide). A forced obstacle the line misses starts in
// contact at forcedAnchor. Returns a note naming each obstacle whose side the
// no-preferred-side rule decided (empty otherwise); rules[i] says which rule
// placed obstacle i's contact (ColdStartRule::None: no contact).
std::string coldStart(const PathProblem& pb, WarmStart& warm, double tol, bool use_hints,
                      std::vector<ColdStartRule>& rules, const EndPins& pins, bool hinted_set) {
  const std::size_t n = pb.obstacles.size();
  warm.geodesics.assign(n, GeodesicParams{});
  warm.in_contact.assign(n, false);
  rules.assign(n, ColdStartRule::None);
  std::vector<Eigen::Vector3d> anchor(n);
  std::string note;
  for (std::size_t i = 0; i < n; ++i) {
    double d = 0;
    const Eigen::Vector3d c = detail::deepestPoint(pb.obstacles[i], pb.origin_G, pb.insertion_G, d);
    bool sided = false;  // a hint chose the side
    if (pb.obstacles[i].forced && (use_hints || !(d < -tol))) {
      warm.in_contact[i] = true;
      anchor[i] = use_hints ? forcedAnchor(pb.obstacles[i], c) : c;
      sided = use_hints && pb.obstacles[i].hint_G.has_value();
      rules[i] = sided ? ColdStartRule::Forced : ColdStartRule::StraightLine;
    } else if (d < -tol) {
      warm.in_contact[i] = true;
      anchor[i] = c;
      rules[i] = ColdStartRule::StraightLine;
      // The hint only chooses the side (contacts.cpp, "Hinted sides").
      const Obstacle& o = pb.obstacles[i];
      if (use_hints && detail::hintedAnchor(o, pb.origin_G, pb.insertion_G, c, anchor[i], false)) {
        sided = true;
        rules[i] = ColdStartRule::Hint;
      }
    }
    std::string why;
    if (warm.in_contact[i] && !sided && d < -tol &&
        noPreferredSide(pb.obstacles[i], pb.origin_G, pb.insertion_G, c, d, anchor[i], why)) {
      rules[i] = ColdStartRule::NearestPerpendicular;
      appendMessage(note, "cold start: the straight line has no preferred side at " + obstacleLabel(pb, i) +
                              " (its deepest point is on the axis/centre); side chosen by the "
                              "nearest-perpendicular rule: " + why);
    }
  }
  if (use_hints && hinted_set) hintedContactSet(pb, tol, warm.in_contact, anchor, rules);
  Eigen::Vector3d A = pb.origin_G;
  bool first = true;
  for (std::size_t i = 0; i < n; ++i) {
    if (!warm.in_contact[i]) continue;
    Eigen::Vector3d B = pb.insertion_G;
    bool last = true;
    for (std::size_t j = i + 1; j < n; ++j)
      if (warm.in_contact[j]) {
        B = anchor[j];
        last = false;
        break;
      }
    const bool from_O = first && (int(i) == pins.origin || nearEnd(pb, pb.obstacles[i], pb.origin_G));
    const bool to_I = last && (int(i) == pins.insertion || nearEnd(pb, pb.obstacles[i], pb.insertion_G));
    warm.geodesics[i] = from_O || to_I ? endGeodesic(pb.obstacles[i], A, B, from_O, to_I)
                                       : detail::makeContactGeodesic(pb.obstacles[i], A, B, anchor[i]);
    A = anchor[i];
    first = false;
  }
  if (use_hints && hinted_set) relaxContacts(pb, warm);
  warm.valid = true;
  return note;
}


// A cold start's first (last) contact with the origin (insertion) near, not on,
// its surface (nearEnd): the tangent segment to the end is short (sqrt(2 h / |kn|)
// at height h), and Newton's first steps could carry the contact's end past the
// tangent point onto the reversed path (the segment antiparallel to the geodesic,
// also eps = 0). So first solve with that end pinned to its foot on the surface
// (pinEnd, newton.cpp), then move the contact's end back along the geodesic by
// sqrt(2 h / |kn|), to where a sphere of radius 1/|kn| has the tangent point, and
// let the free solve finish from there. Returns the Newton iterations used.
int settleNearEnds(const PathProblem& pb, WarmStart& warm, Workspace& ws, const SolverOptions& opt) {
  int first = -1, last = -1;
  for (std::size_t i = 0; i < warm.in_contact.size(); ++i)
    if (warm.in_contact[i]) {
      if (first < 0) first = int(i);
      last = int(i);
    }
  if (first < 0) return 0;
  const Obstacle& of = pb.obstacles[std::size_t(first)];
  const Obstacle& ol = pb.obstacles[std::size_t(last)];
  const bool near_O = first != ws.pin_origin && nearEnd(pb, of, pb.origin_G);
  const bool near_I = last != ws.pin_insertion && nearEnd(pb, ol, pb.insertion_G);
  if (!near_O && !near_I) return 0;
  const int keep_O = ws.pin_origin, keep_I = ws.pin_insertion;
  if (near_O) ws.pin_origin = first;
  if (near_I) ws.pin_insertion = last;
  loadActive(warm, ws);
  const NewtonOutcome out = runNewton(pb, ws, opt.max_iterations, opt);
  storeActive(warm, ws);
  ws.pin_origin = keep_O;
  ws.pin_insertion = keep_I;
  if (!out.converged) return out.iterations;
  auto backOff = [](double h, double kn) {
    return std::abs(kn) > 1e-12 && h > 0 ? std::sqrt(2 * h / std::abs(kn)) : 0.0;
  };
  if (near_O) {
    GeodesicParams& g = warm.geodesics[std::size_t(first)];
    double kn = 0, tau = 0;
    of.surface->curvatures(g.p_S, g.t_S, kn, tau);
    const double s0 = backOff(of.surface->signedDistance(of.X_GS.inverse() * pb.origin_G), kn);
    if (s0 > 0 && s0 < 0.5 * g.length) {
      GeodesicParams shot = g;
      shot.length = s0;
      GeodesicEnds e;
      of.surface->shoot(shot, e, nullptr);
      if (e.Q.x.allFinite() && e.Q.t.allFinite()) {
        g.p_S = e.Q.x;
        g.t_S = e.Q.t;
        g.length -= s0;
      }
    }
  }
  if (near_I) {
    GeodesicParams& g = warm.geodesics[std::size_t(last)];
    GeodesicEnds e;
    ol.surface->shoot(g, e, nullptr);
    const double s0 = backOff(ol.surface->signedDistance(ol.X_GS.inverse() * pb.insertion_G), e.kn_Q);
    if (s0 > 0 && s0 < 0.5 * g.length) g.length -= s0;
  }
  return out.iterations;
}

// Fill the geometric outputs from ws (evaluated for the active set of warm).
void writeOutputs(const PathProblem& pb, const Workspace& ws, PathSolution& sol) {
  const bool pin_start = ws.pinnedStart(), pin_end = ws.pinnedEnd();
  const std::size_t n = pb.obstacles.size();
  sol.obstacles.assign(n, ObstacleSolution{});
  const std::size_t npts = 2 * ws.active.size() + 2;
  sol.points_G.clear();
  sol.point_owner.clear();
  sol.points_G.reserve(npts);
  sol.point_owner.reserve(npts);
  sol.segment_lengths.reserve(npts / 2);
  sol.points_G.push_back(pb.origin_G);
  sol.point_owner.push_back(-1);
  std::vector<Eigen::Vector3d> vel;
  vel.reserve(npts);
  vel.push_back(pb.v_origin_G);
  double geodesic_total = 0;
  for (std::size_t k = 0; k < ws.active.size(); ++k) {
    const std::size_t i = std::size_t(ws.active[k]);
    const ngv::GeodesicState& g = ws.geos[k];
    ObstacleSolution& os = sol.obstacles[i];
    os.in_contact = true;
    os.geodesic_length = g.ends.length;
    os.P_G = g.P.x;
    os.Q_G = g.Q.x;
    os.t_P_G = g.P.t;
    os.t_Q_G = g.Q.t;
    geodesic_total += g.ends.length;
    sol.points_G.push_back(g.P.x);
    sol.point_owner.push_back(int(i));
    vel.push_back(pointVelocity(pb.obstacles[i], g.P.x));
    sol.points_G.push_back(g.Q.x);
    sol.point_owner.push_back(int(i));
    vel.push_back(pointVelocity(pb.obstacles[i], g.Q.x));
  }
  sol.cold_start_rule = ColdStartRule::None;
  for (std::size_t i = 0; i < n; ++i) {
    sol.obstacles[i].event = ws.events[i];
    const ColdStartRule r = i < ws.cold_rules.size() ? ws.cold_rules[i] : ColdStartRule::None;
    sol.obstacles[i].cold_start_rule = r;
    sol.cold_start_rule = std::max(sol.cold_start_rule, r);  // enum order: ordinary -> fallback
  }
  sol.points_G.push_back(pb.insertion_G);
  sol.point_owner.push_back(-2);
  vel.push_back(pb.v_insertion_G);
  // Eq. (74) and Eq. (81): L = sum l_seg + sum l_geo; Ldot = sum_seg e . (v_B - v_A),
  // v the velocity of the body-fixed point under each segment end.
  sol.segment_lengths.clear();
  double L = geodesic_total, Ldot = 0;
  for (std::size_t s = 0; s + 1 < sol.points_G.size(); s += 2) {
    const Eigen::Vector3d d = sol.points_G[s + 1] - sol.points_G[s];
    const double l = d.norm();
    sol.segment_lengths.push_back(l);
    L += l;
    // A pinned end's zero-length segment: the direction is the geodesic's tangent
    // there ("End points on a surface").
    if (s == 0 && pin_start) {
      Ldot += ws.geos.front().P.t.dot(vel[s + 1] - vel[s]);
    } else if (s + 2 == sol.points_G.size() && pin_end) {
      Ldot += ws.geos[ws.active.size() - 1].Q.t.dot(vel[s + 1] - vel[s]);
    } else if (l > 0) {
      Ldot += d.dot(vel[s + 1] - vel[s]) / l;
    }
  }
  sol.length = L;
  sol.length_dot = Ldot;
  const int m4 = 4 * ws.m();
  sol.path_error = m4 == 0 ? 0.0 : ws.eps.head(m4).lpNorm<Eigen::Infinity>();
}

// The side of a hinted contact (contacts.cpp, "Hinted sides"): the outward normal
// at the geodesic's mid-point and the normal at the hint's projection, each less
// its component along the segment A -> B between the neighbouring path points,
// point the same way. (Along that segment the side is undefined, e.g. the height on
// a cylinder.) Checked after a cold start: a hinted side must not be lost silently.
std::string hintedSidesLost(const PathProblem& pb, const Workspace& ws) {
  std::string lost;
  const std::size_t m = ws.active.size();
  for (std::size_t k = 0; k < m; ++k) {
    const std::size_t i = std::size_t(ws.active[k]);
    const Obstacle& o = pb.obstacles[i];
    if (!o.hint_G || o.forced) continue;
    const Eigen::Vector3d A = k == 0 ? pb.origin_G : ws.geos[k - 1].Q.x;
    const Eigen::Vector3d B = k + 1 < m ? ws.geos[k + 1].P.x : pb.insertion_G;
    Eigen::Vector3d u = B - A;
    if (u.norm() > 0) u.normalize();
    GeodesicParams half = ws.params[k];
    half.length *= 0.5;
    GeodesicEnds e;
    o.surface->shoot(half, e, nullptr);
    if (!e.Q.x.allFinite()) continue;
    Eigen::Vector3d n_mid = o.X_GS.linear() * o.surface->normal(e.Q.x);
    Eigen::Vector3d n_hint =
        o.X_GS.linear() * o.surface->normal(o.surface->projectToSurface(o.X_GS.inverse() * *o.hint_G));
    n_mid -= n_mid.dot(u) * u;
    n_hint -= n_hint.dot(u) * u;
    if (!(n_hint.norm() > 1e-9) || !(n_mid.norm() > 1e-9)) continue;
    if (n_mid.dot(n_hint) < 0) lost += (lost.empty() ? "" : ", ") + obstacleLabel(pb, i);
  }
  return lost;
}

// Jacobi's criterion, contact by contact: with the neighbouring segment ends A
// (previous Q or O) and B (next P or I) held fixed, the path A -> P_k -> Q_k -> B
// is a single-obstacle problem whose transverse Jacobi field in the binormal
// direction is scalar: J(A) = 0, J'(A) = 1, linear on the straight segments
// (K = 0), and mapped by the geodesic as (J, J') -> (J a + J' r, J a' + J' r')
// with its Jacobi scalars (Scholz2015 Eqs. 33, 46). If J vanishes before B there
// is a conjugate point: a shorter neighbouring path exists even with A and B
// fixed, so the whole path is not a local minimum (this is exact for one
// obstacle, e.g. it rejects the long way round a sphere, and never rejects a
// true minimum of several; it may miss instabilities that need A or B to move).
// A conjugate point at B itself (|J(B)| <= kConjugateAtEnd times the local path
// length) is a non-strict minimum, accepted: a family of equally short paths joins
// A and B, e.g. every great circle over a sphere when A, its centre and B are
// collinear (a straight line through the centre), where J(B) = 0 up to round-off.
constexpr double kConjugateAtEnd = 1e-9;
bool jacobiPositive(const PathProblem& pb, const Workspace& ws, int& bad) {
  const std::size_t m = ws.active.size();
  for (std::size_t k = 0; k < m; ++k) {
    const ngv::GeodesicState& g = ws.geos[k];
    const Eigen::Vector3d A = k == 0 ? pb.origin_G : ws.geos[k - 1].Q.x;
    const Eigen::Vector3d B = k + 1 < m ? ws.geos[k + 1].P.x : pb.insertion_G;
    double J = (g.P.x - A).norm(), dJ = 1;
    const double Jq = J * g.ends.a + dJ * g.ends.r;
    dJ = J * g.ends.da + dJ * g.ends.dr;
    J = Jq;
    const double Jb = J + dJ * (B - g.Q.x).norm();
    const double local = (g.P.x - A).norm() + std::abs(g.ends.length) + (B - g.Q.x).norm();
    if (!(J > 0) || !(Jb > -kConjugateAtEnd * local)) {
      bad = int(k);
      return false;
    }
  }
  return true;
}

void appendMessage(std::string& msg, const std::string& s) {
  if (s.empty()) return;
  if (!msg.empty()) msg += "; ";
  msg += s;
}

}  // namespace sinew::wrapping::detail
