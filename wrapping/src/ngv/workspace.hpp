// Private: reusable buffers of one path's solve (held by WarmStart).
#pragma once

#include <sinew/wrapping/ngv.hpp>
#include <sinew/wrapping/path.hpp>

#include <Eigen/Core>

#include <vector>

namespace sinew::wrapping::detail {

struct Workspace {
  // Active (in-contact) obstacles in path order, and their geodesics.
  std::vector<int> active;
  std::vector<GeodesicParams> params, trial;
  std::vector<ngv::GeodesicState> geos, geos_trial;
  Eigen::VectorXd eps, eps_trial, dxi;
  ngv::BandMatrix J, J_trial;
  // Copy of the warm start at entry (fallback on failure).
  std::vector<GeodesicParams> saved_geodesics;
  std::vector<bool> saved_in_contact;
  std::vector<ContactEvent> events;
  // Per obstacle: the rule that placed its contact at the last cold start.
  std::vector<ColdStartRule> cold_rules;
  // An end point on a surface (path_solve_steps.cpp, "End points on a surface"):
  // the obstacle whose surface holds the origin / the insertion, or -1. Its
  // contact, when it is the first / last active one, starts / ends at that point.
  int pin_origin = -1, pin_insertion = -1;
  double pin_scale = 1;  // [m] |I - O|: the pinned residuals are (P - O).t / pin_scale etc.
  bool pinnedStart() const { return pin_origin >= 0 && !active.empty() && active.front() == pin_origin; }
  bool pinnedEnd() const { return pin_insertion >= 0 && !active.empty() && active.back() == pin_insertion; }

  /// Size every buffer for n obstacles; allocates only when n grows.
  void reserve(int n);
  int m() const { return int(active.size()); }
};

/// Result of one Newton run on a fixed contact set.
struct NewtonOutcome {
  int iterations = 0;
  double error = 0;        // ||eps||_inf at the returned parameters
  bool converged = false;  // error <= tolerance
  bool stalled = false;    // singular Jacobian or no decrease along the Newton direction
};

/// Shoot all active geodesics of ws.params (or ws.trial) and evaluate eps (and J),
/// with the pinned-end conditions of ws.pin_origin / ws.pin_insertion.
bool evaluate(const PathProblem& pb, Workspace& ws, bool trial, bool with_jacobian);

/// Damped Newton on the current contact set (Scholz2015 Eq. 63 + Sec. 4.3 update).
NewtonOutcome runNewton(const PathProblem& pb, Workspace& ws, int max_iterations,
                        const SolverOptions& opt);

/// Straight segment of the current path around obstacle i (active or not; its own
/// contact is skipped): from the previous active Q (or O) to the next active P (or I), in G.
/// Uses ws.active and ws.geos (valid after evaluate).
void neighbourPoints(const PathProblem& pb, const Workspace& ws, int i, Eigen::Vector3d& A_G,
                     Eigen::Vector3d& B_G);

/// Initial geodesic on obstacle o for a path locally running A_G -> B_G, centred at
/// the surface point nearest `anchor_G` (Sec. "Initialisation" in contacts.cpp).
GeodesicParams makeContactGeodesic(const Obstacle& o, const Eigen::Vector3d& A_G,
                                   const Eigen::Vector3d& B_G, const Eigen::Vector3d& anchor_G);

/// A hinted obstacle's anchor on its hint's side, for a path locally running
/// A_G -> B_G whose point c_G (deepestPoint of A-B) lies inside o (contacts.cpp,
/// "Hinted sides"). False (anchor_G unchanged) without a usable hint direction.
/// reach_side: where the depth step does not reach the hinted side, the anchor is
/// where the ray along the hint direction leaves o (else the depth step as is).
bool hintedAnchor(const Obstacle& o, const Eigen::Vector3d& A_G, const Eigen::Vector3d& B_G,
                  const Eigen::Vector3d& c_G, Eigen::Vector3d& anchor_G, bool reach_side);

/// Anchor for a touch-down: the point of segment A-B deepest in (or nearest to) o.
Eigen::Vector3d deepestPoint(const Obstacle& o, const Eigen::Vector3d& A_G, const Eigen::Vector3d& B_G,
                             double& min_distance);

}  // namespace sinew::wrapping::detail
