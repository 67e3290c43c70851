// OpenSim's one-sided WrapCylinder rule (see opensim_cylinder.hpp for the source).
#include <sinew/wrapping/opensim_cylinder.hpp>

#include <cmath>

namespace sinew::wrapping {

namespace {
// OpenSim's DSIGN: +1 for x >= 0, else -1.
double sideOf(double x) { return x >= 0 ? 1.0 : -1.0; }
}  // namespace

bool openSimConstrainedCylinderWraps(const Eigen::Vector3d& A, const Eigen::Vector3d& B, double R, int axis,
                                     double sign) {
  const double sA = sideOf(A[axis]), sB = sideOf(B[axis]);
  if (sA != sign && sB != sign) return true;  // both on the unconstrained side
  // Closest point of line A + t (B - A) to the z axis: minimise |(A + t d)_xy|^2.
  const Eigen::Vector3d d = B - A;
  const double dd = d.x() * d.x() + d.y() * d.y();
  // A segment along the axis (dd = 0) keeps its distance: take A.
  const double t = dd > 0 ? -(A.x() * d.x() + A.y() * d.y()) / dd : 0.0;
  const Eigen::Vector3d near = A + t * d;
  const bool intersects = near.x() * near.x() + near.y() * near.y() < R * R && t > 0 && t < 1;
  if (intersects) return true;
  return sA != sB && sideOf(near[axis]) != sign;
}

CylinderWrapSide openSimCylinderWrapSide(const Eigen::Vector3d& A, const Eigen::Vector3d& B, double R, int axis,
                                         double sign) {
  CylinderWrapSide out;
  const double rhoA = std::hypot(A.x(), A.y()), rhoB = std::hypot(B.x(), B.y());
  if (!(rhoA > R) || !(rhoB > R)) return out;
  // Tangent points of the circle r = R from an outside point X: angles phi +- acos(R / rho).
  auto tangents = [R](const Eigen::Vector3d& X, double rho, Eigen::Vector2d r[2]) {
    const double phi = std::atan2(X.y(), X.x()), a = std::acos(R / rho);
    r[0] = R * Eigen::Vector2d(std::cos(phi + a), std::sin(phi + a));
    r[1] = R * Eigen::Vector2d(std::cos(phi - a), std::sin(phi - a));
  };
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) { return u.x() * v.y() - u.y() * v.x(); };
  Eigen::Vector2d rA[2], rB[2];
  tangents(A, rhoA, rA);
  tangents(B, rhoB, rB);
  const Eigen::Vector2d a2 = A.head<2>(), b2 = B.head<2>();
  // Arriving at r from A winds as (r - A) about the axis; leaving r towards B as (B - r).
  auto senseFromA = [&](const Eigen::Vector2d& r) { return cross(r, r - a2) >= 0 ? 1.0 : -1.0; };
  auto senseToB = [&](const Eigen::Vector2d& r) { return cross(r, b2 - r) >= 0 ? 1.0 : -1.0; };
  const bool onA0 = sideOf(rA[0][axis]) == sign, onA1 = sideOf(rA[1][axis]) == sign;
  const bool onB0 = sideOf(rB[0][axis]) == sign, onB1 = sideOf(rB[1][axis]) == sign;
  if (onA0 != onA1) {
    out.sense = senseFromA(onA0 ? rA[0] : rA[1]);
  } else if (onB0 != onB1 || onB0) {
    out.sense = senseToB(onB0 ? rB[0] : rB[1]);
  } else {
    return out;
  }
  out.decided = true;
  const Eigen::Vector2d r1 = senseFromA(rA[0]) == out.sense ? rA[0] : rA[1];
  const Eigen::Vector2d r2 = senseToB(rB[0]) == out.sense ? rB[0] : rB[1];
  // Swept angle from r1 to r2 in the winding direction, and the unrolled helix
  // (tangent lengths tA, tB plus the arc) for the height of its middle.
  const double kTwoPi = 6.283185307179586;
  double sweep = out.sense * (std::atan2(r2.y(), r2.x()) - std::atan2(r1.y(), r1.x()));
  sweep = std::fmod(std::fmod(sweep, kTwoPi) + kTwoPi, kTwoPi);
  const double mid_angle = std::atan2(r1.y(), r1.x()) + out.sense * 0.5 * sweep;
  const double tA = std::sqrt(rhoA * rhoA - R * R), tB = std::sqrt(rhoB * rhoB - R * R);
  const double total = tA + R * sweep + tB;
  const double rate = (B.z() - A.z()) / total;  // dz per unrolled length
  const double z = A.z() + rate * (tA + 0.5 * R * sweep);
  out.mid = Eigen::Vector3d(R * std::cos(mid_angle), R * std::sin(mid_angle), z);
  const double arc = R * sweep, dz = rate * arc;
  out.helix.p_S = Eigen::Vector3d(r1.x(), r1.y(), A.z() + rate * tA);
  out.helix.length = std::hypot(arc, dz);
  const Eigen::Vector3d along(-out.sense * r1.y() / R, out.sense * r1.x() / R, 0.0);  // unit, in the winding sense
  out.helix.t_S = Eigen::Vector3d(along.x(), along.y(), rate).normalized();
  return out;
}

}  // namespace sinew::wrapping
