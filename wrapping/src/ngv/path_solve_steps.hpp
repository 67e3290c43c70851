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
/// Throws WrappingError for an invalid problem (non-finite ends, missing surface,
/// non-finite pose, an end point inside an obstacle).
void validate(const PathProblem& pb);
/// Active obstacles of `warm` into the workspace, and back.
void loadActive(const WarmStart& warm, Workspace& ws);
void storeActive(WarmStart& warm, const Workspace& ws);
/// Puts a warm start kept from another surface back onto the current one.
void reprojectWarmStart(const PathProblem& pb, WarmStart& warm, double tol);
/// Cold start from the straight line origin -> insertion (hints fix the side; a
/// start with no preferred side is decided by a fixed rule, named in the returned
/// note). `rules` receives, per obstacle, the rule that placed its contact.
std::string coldStart(const PathProblem& pb, WarmStart& warm, double tol, bool use_hints,
                      std::vector<ColdStartRule>& rules);
/// Geometric outputs (points, length Eq. 74, rate Eq. 81) from the workspace.
void writeOutputs(const PathProblem& pb, const Workspace& ws, PathSolution& sol);
/// False (and `bad` = the contact) if a contact's Jacobi field has a conjugate point.
bool jacobiPositive(const PathProblem& pb, const Workspace& ws, int& bad);
/// Appends "; s" (or s) to a message; nothing for an empty s.
void appendMessage(std::string& msg, const std::string& s);

}  // namespace sinew::wrapping::detail
