// solvePath: NGV Newton (Scholz2015) on a changing contact set, with automatic
// initialisation, lift-off / touch-down and a shortest-path check; outputs the
// length (Eq. 74) and its exact rate of change (Eq. 81).
#include <sinew/wrapping/errors.hpp>
#include "path_solve_steps.hpp"
#include "workspace.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace sinew::wrapping {

const char* toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::Converged: return "converged";
    case SolveStatus::MaxIterations: return "max_iterations";
    case SolveStatus::Failed: return "failed";
  }
  return "failed";
}

const char* toString(ColdStartRule r) {
  switch (r) {
    case ColdStartRule::None: return "none";
    case ColdStartRule::StraightLine: return "straight_line";
    case ColdStartRule::Hint: return "hint";
    case ColdStartRule::Forced: return "forced";
    case ColdStartRule::NearestPerpendicular: return "nearest_perpendicular";
  }
  return "none";
}

using namespace detail;  // the steps (path_solve_steps.hpp) and the workspace

// ---------------------------------------------------------------------------
// solvePathUnguarded, phase by phase. One solve runs NGV Newton (Scholz2015 Eq.
// 63) on a contact set, then checks the converged path and changes the set
// (lift-off, touch-down, release, repair, restart) until it settles:
//   1. set up the workspace and the contact tolerances;
//   2. initial guess: the warm start (saved, reprojected) or a cold start;
//   3. contact rounds: Newton, restart decisions, contact changes, shortest-path
//      checks and repairs;
//   4. status, fallback to the previous path on failure, outputs (Eqs. 74, 81).
// ---------------------------------------------------------------------------
namespace {

// Contact tolerances, scaled by the straight-line distance |I - O|.
struct Tolerances {
  double len;  // [m]
  double kn;   // [1/m]
};

Tolerances contactTolerances(const PathProblem& pb) {
  const double scale = (pb.insertion_G - pb.origin_G).norm() + 1e-9;
  const double tol_len = 1e-12 * scale;
  const double tol_kn = 1e-9 / scale;
  return {tol_len, tol_kn};
}

// Everything the contact rounds of one solve read and change.
struct SolveState {
  const PathProblem& pb;
  const SolverOptions& opt;
  WarmStart& warm;
  Workspace& ws;
  std::string& msg;
  Tolerances tol;
  bool cold;                   // the current contact set comes from a cold start
  int restarts = 0;            // 0: none, 1: cold start with hints, 2: cold start without hints
  int local_fixes = 0;         // contacts repaired one at a time
  std::vector<char> unforced;  // forced obstacles released in this solve: not forced again
  bool recovering = false;     // after a repair: allow the full iteration count
  bool hinted_set_tried = false;  // the cold start with the hinted contact set was run
};

// What to do after a round's Newton run.
enum class RoundVerdict { Rerun, Stop, CheckContacts };

// ---- Phase 1: workspace ----------------------------------------------------
// pins: the end points on a surface (validate), pinned to their contacts.
Workspace& prepareWorkspace(const PathProblem& pb, WarmStart& warm, const EndPins& pins) {
  const std::size_t n = pb.obstacles.size();
  if (!warm.workspace) warm.workspace.reset(new Workspace());
  Workspace& ws = *warm.workspace;
  ws.reserve(int(n));
  ws.events.assign(n, ContactEvent::None);
  ws.cold_rules.assign(n, ColdStartRule::None);
  ws.pin_origin = pins.origin;
  ws.pin_insertion = pins.insertion;
  ws.pin_scale = (pb.insertion_G - pb.origin_G).norm() + 1e-9;
  return ws;
}

EndPins pinsOf(const Workspace& ws) { return EndPins{ws.pin_origin, ws.pin_insertion}; }

// ---- Phase 2: initial guess ------------------------------------------------
// Returns whether warm held a previous path of this problem (kept in ws as the
// fallback on failure and reprojected onto the current surfaces); otherwise warm
// is replaced by a cold start.
bool initialGuess(const PathProblem& pb, WarmStart& warm, Workspace& ws, const Tolerances& tol,
                  std::string& note) {
  const std::size_t n = pb.obstacles.size();
  const bool cold = !(warm.valid && warm.geodesics.size() == n && warm.in_contact.size() == n);
  const bool had_previous = !cold;
  if (had_previous) {
    ws.saved_geodesics = warm.geodesics;
    ws.saved_in_contact = warm.in_contact;
    reprojectWarmStart(pb, warm, 1e3 * tol.len);
  } else {
    note = coldStart(pb, warm, tol.len, true, ws.cold_rules, pinsOf(ws));
  }
  return had_previous;
}

// ---- Phase 3a: Newton on the current contact set ----------------------------
// Returns the iteration cap used: a warm start gets opt.max_warm_iterations (if
// set), a cold start or a repair the full opt.max_iterations.
int runNewtonRound(SolveState& st, detail::NewtonOutcome& nout, int& iterations) {
  loadActive(st.warm, st.ws);
  const int cap = (!st.cold && !st.recovering && st.opt.max_warm_iterations > 0) ? st.opt.max_warm_iterations
                                                                                  : st.opt.max_iterations;
  nout = detail::runNewton(st.pb, st.ws, cap, st.opt);
  iterations += nout.iterations;
  storeActive(st.warm, st.ws);
  return cap;
}

// A hinted cold start that did not give a path on the hinted sides (no convergence,
// a repair that would drop the hints, or a hinted side lost): once per solve, a cold
// start with hints whose hinted contacts are placed from their neighbours' anchors
// (coldStart with hinted_set, docs/wrapping_surfaces.md "Hinted sides"), before the
// cold start without hints. False if already tried or no unforced obstacle has a hint.
bool restartWithHintedSet(SolveState& st, const std::string& why) {
  bool any = false;
  for (const Obstacle& o : st.pb.obstacles) any = any || (o.hint_G && !o.forced);
  if (st.hinted_set_tried || !any) return false;
  st.hinted_set_tried = true;
  appendMessage(st.msg, why + ": restarted with each hinted contact placed from its neighbours");
  appendMessage(st.msg, coldStart(st.pb, st.warm, st.tol.len, true, st.ws.cold_rules, pinsOf(st.ws), true));
  st.restarts = 1;
  st.local_fixes = 0;
  st.cold = st.recovering = true;
  return true;
}

// ---- Phase 3b: after Newton: restart from a cold start, stop, or go on ------
RoundVerdict judgeNewtonRound(SolveState& st, const detail::NewtonOutcome& nout, int cap, int round,
                              int max_rounds) {
  const PathProblem& pb = st.pb;
  if (st.cold && !nout.converged && st.restarts <= 1 && round < max_rounds) {
    // A cold start that did not converge: retry once with the hinted contact set,
    // then once from the straight line without hints (the side the line passes),
    // then give up.
    if (restartWithHintedSet(st, "no convergence from the hinted start")) return RoundVerdict::Rerun;
    const bool used_hints = st.restarts == 0 || st.hinted_set_tried;
    bool any_hint = false;
    for (const auto& o : pb.obstacles) any_hint = any_hint || o.hint_G.has_value();
    if (used_hints && any_hint) {
      appendMessage(st.msg, "no convergence from the hinted start: restarted without hints");
      appendMessage(st.msg, coldStart(pb, st.warm, st.tol.len, false, st.ws.cold_rules, pinsOf(st.ws)));
      st.restarts = 2;
      return RoundVerdict::Rerun;
    }
  }
  if (!st.cold && !nout.converged && !nout.stalled && cap == st.opt.max_iterations && st.restarts == 0 &&
      round < max_rounds) {
    // A warm start that the full iteration budget did not converge (e.g. the
    // configuration jumped far since the last solve and Newton runs off along a
    // cylinder) would be returned and then poison every later warm start:
    // start again from the straight line and the hints instead.
    appendMessage(st.msg, "warm start did not converge in " + std::to_string(cap) +
                              " iterations: restarted from the straight line with hints");
    appendMessage(st.msg, coldStart(pb, st.warm, st.tol.len, true, st.ws.cold_rules, pinsOf(st.ws)));
    st.restarts = 1;
    st.cold = st.recovering = true;
    return RoundVerdict::Rerun;
  }
  if (nout.stalled && !nout.converged) return RoundVerdict::Stop;
  if (st.cold && !nout.converged) return RoundVerdict::Stop;
  if (round >= max_rounds) {
    appendMessage(st.msg, "contact set did not settle in " + std::to_string(max_rounds) + " rounds");
    return RoundVerdict::Stop;
  }
  return RoundVerdict::CheckContacts;
}

// ---- Phase 3c: lift-off and touch-down (SolverOptions::contact_changes) ------
// Lift-off: a geodesic whose length went negative is released (its straight
// replacement is then tangent to the surface: length stays continuous).
bool liftOff(SolveState& st) {
  Workspace& ws = st.ws;
  bool changed = false;
  for (std::size_t k = 0; k < ws.active.size(); ++k)
    if (ws.geos[k].ends.length < -st.tol.len) {
      const std::size_t i = std::size_t(ws.active[k]);
      st.warm.in_contact[i] = false;
      st.unforced[i] = 1;
      ws.events[i] = ContactEvent::LiftOff;
      changed = true;
    }
  return changed;
}

// Touch-down: an inactive obstacle penetrated by its straight segment starts a
// contact at the deepest point of that segment (a forced obstacle not released in
// this solve always does, at forcedAnchor).
bool touchDown(SolveState& st) {
  const PathProblem& pb = st.pb;
  Workspace& ws = st.ws;
  WarmStart& warm = st.warm;
  bool changed = false;
  for (std::size_t i = 0; i < pb.obstacles.size(); ++i) {
    if (warm.in_contact[i]) continue;
    Eigen::Vector3d A, B;
    detail::neighbourPoints(pb, ws, int(i), A, B);
    double d = 0;
    const Eigen::Vector3d c = detail::deepestPoint(pb.obstacles[i], A, B, d);
    const bool force = pb.obstacles[i].forced && !st.unforced[i];
    if (d < -st.tol.len || force) {
      const Eigen::Vector3d anchor = force                                 ? forcedAnchor(pb.obstacles[i], c)
                                     : (st.cold && pb.obstacles[i].hint_G) ? *pb.obstacles[i].hint_G
                                                                           : c;
      warm.geodesics[i] = detail::makeContactGeodesic(pb.obstacles[i], A, B, anchor);
      warm.in_contact[i] = true;
      ws.events[i] = ContactEvent::TouchDown;
      changed = true;
    }
  }
  return changed;
}

// ---- Phase 3d: shortest, not merely stationary (SolverOptions::check_shortest)
// Each contact must press on its surface: the path curves into it, kn <= 0 at
// both ends (outward normal).
bool releaseNotPressing(SolveState& st) {
  Workspace& ws = st.ws;
  bool changed = false;
  for (std::size_t k = 0; k < ws.active.size(); ++k) {
    const GeodesicEnds& e = ws.geos[k].ends;
    if (e.kn_P > st.tol.kn || e.kn_Q > st.tol.kn) {
      const std::size_t i = std::size_t(ws.active[k]);
      st.warm.in_contact[i] = false;
      st.unforced[i] = 1;
      ws.events[i] = ContactEvent::Released;
      appendMessage(st.msg, "released " + obstacleLabel(st.pb, i) + ": contact does not press on the surface");
      changed = true;
    }
  }
  return changed;
}

// Each contact on a convex obstacle must be pushed by it: the straight segment AB
// between its neighbouring path points (previous Q or O, next P or I) must pass
// through the obstacle. Not in Scholz2015: on a flat surface (a cylinder, K = 0)
// a wrap the wrong way round is a true local minimum with no conjugate point, so
// neither kn nor Jacobi rejects it; if AB clears a convex obstacle, AB itself is
// the shortest path around it (OpenSim does not wrap an unconstrained cylinder
// the line misses either). It released no correct wrap in 20466 random cold-solved
// paths over two cylinders or two spheres (docs/measurements/wrapping_solver.md).
// Exempt: a hinted or forced obstacle (the user's wrap side), a non-convex one,
// and a contact winding at least one full turn (normal turn l |dN/ds| >= 2 pi,
// |dN/ds| = sqrt(kn^2 + tau^2), Scholz2015 Eq. 23, averaged over P and Q; e.g. a
// multi-turn helix, Scholz2015 Sec. 6.2, Fig. 8). The margin 1e3 tol_len keeps a
// tangent contact in place; touch-down only fires for distance < -tol_len, so the
// two rules cannot alternate on one segment.
bool releaseWrongWayWraps(SolveState& st) {
  const PathProblem& pb = st.pb;
  Workspace& ws = st.ws;
  bool changed = false;
  for (std::size_t k = 0; k < ws.active.size(); ++k) {
    const std::size_t i = std::size_t(ws.active[k]);
    const Obstacle& o = pb.obstacles[i];
    if (o.hint_G || o.forced || !o.surface->isConvex()) continue;
    const GeodesicEnds& e = ws.geos[k].ends;
    const double normal_turn = e.length * 0.5 * (std::hypot(e.kn_P, e.tau_P) + std::hypot(e.kn_Q, e.tau_Q));
    if (normal_turn >= 6.283185307179586) continue;  // 2 pi
    Eigen::Vector3d A, B;
    detail::neighbourPoints(pb, ws, int(i), A, B);
    double d = 0;
    detail::deepestPoint(o, A, B, d);
    if (d > 1e3 * st.tol.len) {
      st.warm.in_contact[i] = false;
      ws.events[i] = ContactEvent::Released;
      char clear[32];
      std::snprintf(clear, sizeof clear, "%.3g", d);
      appendMessage(st.msg, "released " + obstacleLabel(pb, i) +
                                ": the straight segment between its neighbours clears it by " + clear +
                                " m (wrapped the wrong way round)");
      changed = true;
      st.recovering = true;  // the neighbours may move far: allow the full iteration count
    }
  }
  return changed;
}

// Each contact must be traversed forwards (eps = 0 also holds with the segment
// antiparallel to the geodesic tangent). Returns the first active index k that
// is not, or -1.
int firstReversedContact(const PathProblem& pb, const Workspace& ws) {
  int bad = -1;
  for (std::size_t k = 0; k < ws.active.size() && bad < 0; ++k) {
    Eigen::Vector3d A, B;
    A = k == 0 ? pb.origin_G : ws.geos[k - 1].Q.x;
    B = k + 1 < ws.active.size() ? ws.geos[k + 1].P.x : pb.insertion_G;
    // A pinned end's segment has zero length: nothing to traverse there.
    const bool check_P = !(k == 0 && ws.pinnedStart()), check_Q = !(k + 1 == ws.active.size() && ws.pinnedEnd());
    if ((check_P && (ws.geos[k].P.x - A).dot(ws.geos[k].P.t) < 0) ||
        (check_Q && (B - ws.geos[k].Q.x).dot(ws.geos[k].Q.t) < 0))
      bad = int(k);
  }
  return bad;
}

// Remedies for a contact (active index bad) that fails the forward or the Jacobi
// check, mildest first: re-initialise or release it alone (twice per solve), then
// a cold start with hints (a warm solve only), then one without hints. Returns
// whether the contact set changed.
bool repairContact(SolveState& st, int bad, const std::string& why) {
  const PathProblem& pb = st.pb;
  Workspace& ws = st.ws;
  WarmStart& warm = st.warm;
  bool changed = false;
  const std::size_t bi = std::size_t(ws.active[std::size_t(bad)]);
  const std::string who = obstacleLabel(pb, bi);
  if (st.local_fixes < 2) {
    // First remedy: restart this contact alone from the straight segment
    // between its neighbours (the side that segment passes), or release it
    // if that segment clears the obstacle.
    Eigen::Vector3d A = bad == 0 ? pb.origin_G : ws.geos[std::size_t(bad) - 1].Q.x;
    Eigen::Vector3d B =
        std::size_t(bad) + 1 < ws.active.size() ? ws.geos[std::size_t(bad) + 1].P.x : pb.insertion_G;
    double d = 0;
    const Eigen::Vector3d c = detail::deepestPoint(pb.obstacles[bi], A, B, d);
    if (pb.obstacles[bi].forced && !st.unforced[bi]) {
      warm.geodesics[bi] = detail::makeContactGeodesic(pb.obstacles[bi], A, B, forcedAnchor(pb.obstacles[bi], c));
      appendMessage(st.msg, why + " at " + who + ": forced contact re-initialised on its hint's side");
    } else if (d < -st.tol.len) {
      warm.geodesics[bi] = detail::makeContactGeodesic(pb.obstacles[bi], A, B, c);
      appendMessage(st.msg, why + " at " + who + ": contact re-initialised from its neighbours");
    } else {
      warm.in_contact[bi] = false;
      ws.events[bi] = ContactEvent::Released;
      appendMessage(st.msg, why + " at " + who + ": contact released");
    }
    ++st.local_fixes;
    changed = true;
  } else if (st.restarts == 0 && !st.cold) {
    appendMessage(st.msg, why + " at " + who + ": restarted from the straight line with hints");
    appendMessage(st.msg, coldStart(pb, warm, st.tol.len, true, ws.cold_rules, pinsOf(ws)));
    st.restarts = 1;
    st.cold = changed = true;
  } else if (st.restarts <= 1 && restartWithHintedSet(st, why + " at " + who)) {
    changed = true;
  } else if (st.restarts <= 1) {
    appendMessage(st.msg, why + " at " + who + ": restarted from the straight line without hints");
    appendMessage(st.msg, coldStart(pb, warm, st.tol.len, false, ws.cold_rules, pinsOf(ws)));
    st.restarts = 2;
    st.cold = changed = true;
  } else {
    appendMessage(st.msg, why + " at " + who + ": no shortest path found");
  }
  st.recovering = true;
  return changed;
}

// The shortest-path checks in order (press, convex clearance, forwards, no
// conjugate point by jacobiPositive); the first that changes the contact set
// ends the round.
bool enforceShortest(SolveState& st) {
  bool changed = releaseNotPressing(st);
  if (!changed) changed = releaseWrongWayWraps(st);
  if (changed) return true;
  std::string why;
  int bad = firstReversedContact(st.pb, st.ws);
  if (bad >= 0) why = "path reverses direction";
  // The path must also be a local length minimum: no conjugate point.
  if (bad < 0 && !jacobiPositive(st.pb, st.ws, bad)) why = "conjugate point (stationary, not shortest)";
  if (bad >= 0) changed = repairContact(st, bad, why);
  return changed;
}

// ---- Phase 3: contact rounds -------------------------------------------------
// Newton on the contact set, then restart, change or check it, until a round
// leaves it unchanged. Returns the last round's Newton outcome.
detail::NewtonOutcome solveContactRounds(SolveState& st, int& iterations) {
  const int max_rounds = 8 + 2 * int(st.pb.obstacles.size());
  detail::NewtonOutcome nout;
  for (int round = 0;; ++round) {
    const int cap = runNewtonRound(st, nout, iterations);
    const RoundVerdict verdict = judgeNewtonRound(st, nout, cap, round, max_rounds);
    if (verdict == RoundVerdict::Rerun) continue;
    if (verdict == RoundVerdict::Stop) break;
    bool changed = false;
    if (st.opt.contact_changes) {
      changed = liftOff(st);
      if (!changed) changed = touchDown(st);
    }
    if (!changed && st.opt.check_shortest && nout.converged) changed = enforceShortest(st);
    if (!changed) break;
  }
  return nout;
}

// ---- Phase 3e: hinted sides (docs/wrapping_surfaces.md, "Hinted sides") ------
// A path from a cold start that converged with a hinted contact on the other side:
// solve again from the hinted contact set (restartWithHintedSet) and keep that path
// if it converges with every hinted side; else keep the first path. Either way a
// side that is not kept is named in the message, never switched silently.
// Not solved again when the first path has one contact and the hinted set has the
// same contacts: the retry would then differ from the first start only by the anchor
// reaching the hinted side (hintedAnchor's reach_side), and a single wrap that Newton
// took to the other side is the path a warm start follows there (arm26 TRIlongglen
// with OpenSim's quadrant as a start hint: ObstacleSet.TrilongWithoutIdleEllipsoid...,
// cold and warm engine paths agree). The S paths this retry is for have two contacts
// or a contact set the straight line does not give.
detail::NewtonOutcome keepHintedSides(SolveState& st, const detail::NewtonOutcome& first, int& iterations) {
  std::string lost = hintedSidesLost(st.pb, st.ws);
  if (lost.empty()) return first;
  const std::vector<GeodesicParams> geodesics = st.warm.geodesics;
  const std::vector<bool> in_contact = st.warm.in_contact;
  const std::vector<ContactEvent> events = st.ws.events;
  const std::vector<ColdStartRule> rules = st.ws.cold_rules;
  const std::string msg = st.msg;
  auto restoreFirst = [&] {
    st.warm.geodesics = geodesics;
    st.warm.in_contact = in_contact;
    st.ws.events = events;
    st.ws.cold_rules = rules;
    st.msg = msg;
    loadActive(st.warm, st.ws);
    detail::evaluate(st.pb, st.ws, false, false);
  };
  if (restartWithHintedSet(st, "hinted side lost at " + lost)) {
    if (std::count(in_contact.begin(), in_contact.end(), true) <= 1 && st.warm.in_contact == in_contact) {
      restoreFirst();
      appendMessage(st.msg, "the path ended on the other side of the hint at " + lost +
                                " (one contact, the hinted start has the same contact: not solved again)");
      return first;
    }
    const detail::NewtonOutcome again = solveContactRounds(st, iterations);
    const std::string lost_again = again.converged ? hintedSidesLost(st.pb, st.ws) : lost;
    if (again.converged && lost_again.empty()) return again;
    restoreFirst();  // the retry is no better: back to the first path
  }
  appendMessage(st.msg, "no locally shortest path found on the hinted side of " + lost +
                            ": it ended on the other side");
  return first;
}

// ---- Phase 4: status, failure fallback, outputs -------------------------------
SolveStatus statusOf(const detail::NewtonOutcome& nout) {
  if (nout.converged) return SolveStatus::Converged;
  if (nout.stalled) return SolveStatus::Failed;
  return SolveStatus::MaxIterations;
}

// Newton failed: go back to the previous path if there was one (else keep the
// best iterate) and re-evaluate ws for it.
void fallBackAfterFailure(const PathProblem& pb, WarmStart& warm, Workspace& ws, bool had_previous,
                          std::string& msg) {
  if (had_previous) {
    warm.geodesics = ws.saved_geodesics;
    warm.in_contact = ws.saved_in_contact;
    for (auto& ev : ws.events) ev = ContactEvent::None;
    ws.cold_rules.assign(pb.obstacles.size(), ColdStartRule::None);  // the previous path: no cold start
    appendMessage(msg, "Newton failed (singular Jacobian or no descent); kept the previous path");
  } else {
    appendMessage(msg, "Newton failed from the straight-line start; returned the best iterate");
  }
  loadActive(warm, ws);
  detail::evaluate(pb, ws, false, false);
}

// Outputs (Eqs. 74, 81); never NaN: a non-finite path falls back to the straight line.
void writeFiniteOutputs(const PathProblem& pb, WarmStart& warm, Workspace& ws, PathSolution& sol) {
  writeOutputs(pb, ws, sol);
  if (!std::isfinite(sol.length) || !std::isfinite(sol.length_dot) || !std::isfinite(sol.path_error)) {
    warm.in_contact.assign(pb.obstacles.size(), false);
    loadActive(warm, ws);
    writeOutputs(pb, ws, sol);
    sol.status = SolveStatus::Failed;
    appendMessage(sol.message, "non-finite path; returned the straight line");
    warm.valid = false;
    return;
  }
  warm.valid = true;
}

PathSolution solvePathUnguarded(const PathProblem& pb, WarmStart& warm, const SolverOptions& opt,
                                const EndPins& pins) {
  const std::size_t n = pb.obstacles.size();
  Workspace& ws = prepareWorkspace(pb, warm, pins);              // phase 1
  const Tolerances tol = contactTolerances(pb);
  PathSolution sol;
  const bool had_previous = initialGuess(pb, warm, ws, tol, sol.message);  // phase 2
  if (!had_previous) sol.iterations += settleNearEnds(pb, warm, ws, opt);
  SolveState st{pb, opt, warm, ws, sol.message, tol, !had_previous, 0, 0, std::vector<char>(n, 0), false};
  detail::NewtonOutcome nout = solveContactRounds(st, sol.iterations);  // phase 3
  if (st.cold && nout.converged) nout = keepHintedSides(st, nout, sol.iterations);
  sol.status = statusOf(nout);                                   // phase 4
  if (sol.status == SolveStatus::Failed) fallBackAfterFailure(pb, warm, ws, had_previous, sol.message);
  writeFiniteOutputs(pb, warm, ws, sol);
  return sol;
}

}  // namespace

namespace {

// Post-check of a converged path (docs/reliability.md, NGV findings 2 and 6): Newton
// can converge, from a bad warm start, to a stationary path that is not a wrapping
// path at all: a straight segment through an obstacle it passes in order, or a
// negative geodesic making the path shorter than the straight line. Segment k (O or
// Q_a to P_b or I) is checked against the obstacles a..b it spans in path order
// other than a and b (O(n) in all) and, for up to kAllPairs obstacles, against every
// other obstacle (a segment
// through an obstacle out of path order cannot be repaired by the ordered method, but
// it is reported). A segment end point inside an obstacle (overlapping obstacles,
// outside the method's scope) is not checked against that obstacle.
constexpr int kAllPairs = 32;
std::string invalidConvergedPath(const PathProblem& pb, const PathSolution& sol, bool check_crossing) {
  const double scale = (pb.insertion_G - pb.origin_G).norm() + 1e-9;
  if (!(sol.length >= scale * (1 - 1e-12) - 1e-9))
    return "the converged path (" + std::to_string(sol.length) + " m) is shorter than the straight line (" +
           std::to_string(scale) + " m)";
  for (std::size_t i = 0; i < sol.obstacles.size(); ++i)
    if (sol.obstacles[i].in_contact && sol.obstacles[i].geodesic_length < -1e-9 * scale)
      return obstacleLabel(pb, i) + " has a negative geodesic length";
  const int n = check_crossing ? int(pb.obstacles.size()) : 0;
  for (std::size_t k = 0; n > 0 && k + 1 < sol.points_G.size(); k += 2) {
    const int a = sol.point_owner[k], b = sol.point_owner[k + 1];
    const bool all = n <= kAllPairs;
    const int first = all || a < 0 ? 0 : a, last = all || b < 0 ? n - 1 : b;
    const double tol = 1e-6 * (1 + (sol.points_G[k + 1] - sol.points_G[k]).norm());
    for (int j = first; j <= last; ++j) {
      // A segment leaves its own contacts tangentially; re-entering its own obstacle
      // (possible on a non-convex torus) is not checked.
      if (j == a || j == b) continue;
      const Obstacle& o = pb.obstacles[std::size_t(j)];
      const Eigen::Isometry3d X_SG = o.X_GS.inverse();
      const Eigen::Vector3d a_S = X_SG * sol.points_G[k], b_S = X_SG * sol.points_G[k + 1];
      if (o.surface->signedDistance(a_S) < -tol || o.surface->signedDistance(b_S) < -tol) continue;
      double lambda = 0;
      const double d = o.surface->minDistanceOnSegment(a_S, b_S, lambda);
      if (d < -tol)
        return "a straight segment passes " + std::to_string(-d) + " m deep through " + obstacleLabel(pb, std::size_t(j));
    }
  }
  return "";
}

}  // namespace

PathSolution solvePath(const PathProblem& given, WarmStart& warm, const SolverOptions& opt) {
  // Bad problems (e.g. an end point inside an obstacle) throw WrappingError; an end
  // point on a surface is put exactly onto it (path_solve_steps.cpp, "End points on a surface").
  const EndPins pins = validate(given);
  PathProblem snapped;
  if (pins.any()) snapped = snapEndsToSurfaces(given, pins);
  const PathProblem& pb = pins.any() ? snapped : given;
  try {
    const bool was_warm = warm.valid;
    PathSolution sol = solvePathUnguarded(pb, warm, opt, pins);
    if (sol.status != SolveStatus::Converged) return sol;
    std::string why = invalidConvergedPath(pb, sol, opt.check_crossing);
    if (why.empty()) return sol;
    if (was_warm) {  // recover: solve again from the straight line and the hints
      warm.valid = false;
      const int iterations = sol.iterations;
      sol = solvePathUnguarded(pb, warm, opt, pins);
      sol.iterations += iterations;
      const std::string again = sol.status == SolveStatus::Converged ? invalidConvergedPath(pb, sol, opt.check_crossing) : "";
      const std::string note = "warm start rejected (" + why + "); solved again from a cold start";
      sol.message = sol.message.empty() ? note : note + "; " + sol.message;
      if (again.empty()) return sol;
      why = again;
    }
    sol.status = SolveStatus::Failed;
    sol.message = "converged to an invalid path: " + why + (sol.message.empty() ? "" : "; " + sol.message);
    warm.valid = false;
    return sol;
  } catch (const std::exception& e) {
    // A solver never throws past here (e.g. a numeric surface's GeodesicShootingError):
    // report a failure and return the straight line, never a NaN.
    const std::size_t n = pb.obstacles.size();
    if (!warm.workspace) warm.workspace.reset(new Workspace());
    Workspace& ws = *warm.workspace;
    ws.reserve(int(n));
    ws.events.assign(n, ContactEvent::None);
    ws.cold_rules.assign(n, ColdStartRule::None);
    warm.geodesics.resize(n);
    warm.in_contact.assign(n, false);
    PathSolution sol;
    loadActive(warm, ws);
    writeOutputs(pb, ws, sol);
    sol.status = SolveStatus::Failed;
    sol.message = std::string("solver exception: ") + e.what() + "; returned the straight line";
    warm.valid = false;
    return sol;
  }
}

std::vector<Eigen::Vector3d> samplePath(const PathProblem& pb, const WarmStart& warm, int per_geodesic) {
  std::vector<Eigen::Vector3d> pts{pb.origin_G};
  if (warm.valid && warm.in_contact.size() == pb.obstacles.size()) {
    for (std::size_t i = 0; i < pb.obstacles.size(); ++i) {
      if (!warm.in_contact[i]) continue;
      const Obstacle& o = pb.obstacles[i];
      std::vector<Eigen::Vector3d> s;
      GeodesicEnds e;
      o.surface->shoot(warm.geodesics[i], e, &s);
      const int m = int(s.size());
      const int stride = std::max(1, m / std::max(1, per_geodesic));
      for (int k = 0; k < m; k += stride) pts.push_back(o.X_GS * s[std::size_t(k)]);
      pts.push_back(o.X_GS * e.Q.x);
    }
  }
  pts.push_back(pb.insertion_G);
  return pts;
}

}  // namespace sinew::wrapping
