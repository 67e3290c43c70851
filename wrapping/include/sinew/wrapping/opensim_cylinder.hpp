// OpenSim's WrapCylinder semantics that an NGV cylinder lacks: a quadrant makes
// the cylinder one-sided, and its length makes it finite. Rules as read from
// OpenSim's WrapCylinder::wrapLine (opensim-core, OpenSim/Simulation/Wrap/;
// facts only, no code taken):
//  * Constrained (quadrant +-x or +-y, "wrap axis" a, sign s): if either end point
//    lies on the constrained side (sign of its a-coordinate = s), the path wraps
//    when the segment intersects the cylinder (the closest point of the segment's
//    line to the axis is within the radius and inside the segment), or when the end
//    points lie on opposite sides of the plane a = 0 and that closest point lies on
//    the unconstrained side; otherwise it does not wrap. If neither end point lies
//    on the constrained side, it wraps. A wrap is always around the constrained side.
//  * Finite: when both tangent points lie beyond +-length/2 along the axis there is
//    no wrap (checked after the wrap is computed).
// The engine uses the first rule to decide, per frame, whether a one-sided cylinder
// is in the path (Obstacle::forced on its quadrant's side) or left out, and the
// second to leave out a contact that lies wholly off the cylinder.
#pragma once

#include <sinew/wrapping/surface.hpp>

#include <Eigen/Core>

namespace sinew::wrapping {

/// OpenSim's wrap decision for a quadrant-constrained cylinder (axis z through the
/// origin, radius R) and a segment A -> B given in the cylinder frame. `axis` is
/// 0 (x) or 1 (y), `sign` +1 or -1. End points inside the cylinder are the
/// caller's business (no wrap in OpenSim; the engine skips such a wrap).
bool openSimConstrainedCylinderWraps(const Eigen::Vector3d& A, const Eigen::Vector3d& B, double R, int axis,
                                     double sign);

/// The side of a one-sided cylinder's wrap, chosen as OpenSim chooses its tangent
/// points: of the two tangent points from A, the one on the constrained side; if
/// both or neither are, the one from B on that side. `sense` is the winding of
/// the wrap about +z (+1 counter-clockwise), `mid` the middle of the helical arc
/// between the two tangent points (in the cylinder frame). decided = false when
/// no tangent point of A or B is on the constrained side (or an end point is
/// within R of the axis).
///
/// `helix` is that wrap itself, the shortest path from A to B on that side of the
/// infinite cylinder: straight to the tangent point P, a helix of `helix.length`
/// starting at P in direction `helix.t_S` (unit), straight from its end to B. The
/// helix is the straight line of the unrolled cylinder (its height changes at a
/// constant rate along the whole unrolled path), so it is the NGV solution of a
/// segment whose only obstacle is this cylinder, and a start for any other.
struct CylinderWrapSide {
  bool decided = false;
  double sense = 0;
  Eigen::Vector3d mid = Eigen::Vector3d::Zero();
  GeodesicParams helix;
};
CylinderWrapSide openSimCylinderWrapSide(const Eigen::Vector3d& A, const Eigen::Vector3d& B, double R, int axis,
                                         double sign);

/// Winding about +z of a geodesic through P with tangent t (cylinder frame): +1
/// counter-clockwise, -1 clockwise.
inline double windingSense(const Eigen::Vector3d& P, const Eigen::Vector3d& t) {
  return P.x() * t.y() - P.y() * t.x() >= 0 ? 1.0 : -1.0;
}

/// True when a contact from P to Q (cylinder frame) lies wholly beyond the finite
/// cylinder: both |z| > half_length on the same or opposite ends.
inline bool offFiniteCylinder(const Eigen::Vector3d& P, const Eigen::Vector3d& Q, double half_length) {
  return (P.z() < -half_length || P.z() > half_length) && (Q.z() < -half_length || Q.z() > half_length);
}

}  // namespace sinew::wrapping
