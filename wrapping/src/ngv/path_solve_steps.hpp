// Internal: the steps of solvePath outside its contact loop (path_solve_steps.cpp).
#pragma once

#include <sinew/wrapping/path.hpp>

#include "workspace.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace sinew::wrapping::detail {

// Where a contact on a forced obstacle (Obstacle::forced) starts: at its hint (the
// caller's point on the wanted side, e.g. the middle of OpenSim's wrap; projected
// onto the surface by makeContactGeodesic); without a hint, at c, the point of the
// segment between its neighbours nearest the obstacle.
inline Eigen::Vector3d forcedAnchor(const Obstacle& o, const Eigen::Vector3d& c) { return o.hint_G ? *o.hint_G : c; }

/// "obstacle i" plus its name, for messages.
std::string obstacleLabel(const PathProblem& pb, std::size_t i);
/// The obstacles whose surfaces hold the origin / the insertion (-1: none), see
/// "End points on a surface" in path_solve_steps.cpp.
struct EndPins {
  int origin = -1, insertion = -1;
  bool any() const { return origin >= 0 || insertion >= 0; }
};
/// Throws WrappingError for an invalid problem (non-finite ends, missing surface,
/// non-finite pose, an end point inside an obstacle); returns the end points that
/// lie on a surface (within onSurfaceTolerance).
EndPins validate(const PathProblem& pb);
/// kOnSurface |I - O| [m]: an end point this close to a surface is on it.
double onSurfaceTolerance(const PathProblem& pb);
/// pb with each pinned end point moved exactly onto its surface.
PathProblem snapEndsToSurfaces(const PathProblem& pb, const EndPins& pins);
/// Active obstacles of `warm` into the workspace, and back.
void loadActive(const WarmStart& warm, Workspace& ws);
void storeActive(WarmStart& warm, const Workspace& ws);
/// Puts a warm start kept from another surface back onto the current one.
void reprojectWarmStart(const PathProblem& pb, WarmStart& warm, double tol);
/// Cold start from the straight line origin -> insertion (hints fix the side; a
/// start with no preferred side is decided by a fixed rule, named in the returned
/// note). `rules` receives, per obstacle, the rule that placed its contact. With
/// hinted_set (and use_hints), each hinted obstacle's contact is decided from the
/// segment between its neighbours' anchors instead of the line ("Hinted sides").
std::string coldStart(const PathProblem& pb, WarmStart& warm, double tol, bool use_hints,
                      std::vector<ColdStartRule>& rules, const EndPins& pins, bool hinted_set = false);
/// Hinted obstacles (unforced, in contact) whose contact lies on the side opposite
/// their hint (the geodesic's mid-point normal against the hint's normal, both
/// less their components along the neighbours' segment): their labels, or "".
std::string hintedSidesLost(const PathProblem& pb, const Workspace& ws);
/// After a cold start: a contact whose end point is near (not on) its surface is
/// first solved pinned to it, then moved to the tangent point. Returns iterations.
int settleNearEnds(const PathProblem& pb, WarmStart& warm, Workspace& ws, const SolverOptions& opt);
/// Geometric outputs (points, length Eq. 74, rate Eq. 81) from the workspace.
void writeOutputs(const PathProblem& pb, const Workspace& ws, PathSolution& sol);
/// False (and `bad` = the contact) if a contact's Jacobi field has a conjugate point.
bool jacobiPositive(const PathProblem& pb, const Workspace& ws, int& bad);
/// Appends "; s" (or s) to a message; nothing for an empty s.
void appendMessage(std::string& msg, const std::string& s);

}  // namespace sinew::wrapping::detail
