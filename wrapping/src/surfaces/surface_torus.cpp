// TorusSurface, EllipticTorusSurface and ParametricCylinderSurface: single periodic
// charts (the torus seam is periodicity only, no chart switch is needed).
#include <sinew/wrapping/errors.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include "surface_closest_point.hpp"

#include <cmath>
#include <stdexcept>

namespace sinew::wrapping {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {
// Meridian-plane coordinates of p: (rho - R, z) and the unit radial direction.
void meridian(const Vector3d& p, double R, double& w, double& z, Vector3d& e_rho) {
  const double rho = std::hypot(p[0], p[1]);
  e_rho = rho > 0 ? Vector3d(p[0] / rho, p[1] / rho, 0) : Vector3d::UnitX();
  w = rho - R;
  z = p[2];
}

// Surface of revolution ((R + a cos v) cos u, (R + a cos v) sin u, b sin v).
void evalTube(double R, double a, double b, double u, double v, SurfacePointDerivs& d) {
  const double su = std::sin(u), cu = std::cos(u), sv = std::sin(v), cv = std::cos(v);
  const double rho = R + a * cv;
  d.x = Vector3d(rho * cu, rho * su, b * sv);
  d.xu = Vector3d(-rho * su, rho * cu, 0);
  d.xv = Vector3d(-a * sv * cu, -a * sv * su, b * cv);
  d.xuu = Vector3d(-rho * cu, -rho * su, 0);
  d.xuv = Vector3d(a * sv * su, -a * sv * cu, 0);
  d.xvv = Vector3d(-a * cv * cu, -a * cv * su, -b * sv);
}
}  // namespace

// --- TorusSurface -------------------------------------------------------------------

TorusSurface::TorusSurface(double major_radius, double minor_radius, NumericShootOptions options)
    : ParametricSurface(options), R_(major_radius), r_(minor_radius) {
  if (!(minor_radius > 0) || !(major_radius > minor_radius) || !std::isfinite(major_radius))
    throw WrappingError("torus: need major_radius > minor_radius > 0, got major_radius " +
                                std::to_string(major_radius) + ", minor_radius " +
                                std::to_string(minor_radius));
}

void TorusSurface::evaluate(int, double u, double v, SurfacePointDerivs& d) const {
  evalTube(R_, r_, r_, u, v, d);
}

Vector2d TorusSurface::chartCoordinates(int, const Vector3d& x_S) const {
  double w, z;
  Vector3d e;
  meridian(x_S, R_, w, z, e);
  return {std::atan2(x_S[1], x_S[0]), std::atan2(z, w)};
}

double TorusSurface::signedDistance(const Vector3d& p_S) const {
  double w, z;
  Vector3d e;
  meridian(p_S, R_, w, z, e);
  return std::hypot(w, z) - r_;
}

Vector3d TorusSurface::projectToSurface(const Vector3d& p_S) const {
  double w, z;
  Vector3d e;
  meridian(p_S, R_, w, z, e);
  const double n = std::hypot(w, z);
  const double cw = n > 0 ? w / n : 1, cz = n > 0 ? z / n : 0;
  return e * (R_ + r_ * cw) + Vector3d::UnitZ() * (r_ * cz);
}

// --- EllipticTorusSurface ------------------------------------------------------------

EllipticTorusSurface::EllipticTorusSurface(double major_radius, const Vector2d& tube_radii,
                                           NumericShootOptions options)
    : ParametricSurface(options), R_(major_radius), ab_(tube_radii) {
  if (!(tube_radii.minCoeff() > 0) || !(major_radius > tube_radii[0]) ||
      !std::isfinite(major_radius) || !tube_radii.allFinite())
    throw WrappingError(
        "elliptic_torus: need major_radius > tube_radii[0] > 0 and tube_radii[1] > 0, got "
        "major_radius " + std::to_string(major_radius) + ", tube_radii (" +
        std::to_string(tube_radii[0]) + ", " + std::to_string(tube_radii[1]) + ")");
}

void EllipticTorusSurface::evaluate(int, double u, double v, SurfacePointDerivs& d) const {
  evalTube(R_, ab_[0], ab_[1], u, v, d);
}

Vector2d EllipticTorusSurface::chartCoordinates(int, const Vector3d& x_S) const {
  double w, z;
  Vector3d e;
  meridian(x_S, R_, w, z, e);
  return {std::atan2(x_S[1], x_S[0]), std::atan2(z / ab_[1], w / ab_[0])};
}

Vector3d EllipticTorusSurface::projectToSurface(const Vector3d& p_S) const {
  double w, z;
  Vector3d e;
  meridian(p_S, R_, w, z, e);
  const Vector3d y =
      detail::closestPointOnEllipsoid(Vector3d(ab_[0], ab_[1], 1), Vector3d(w, z, 0), 2);
  return e * (R_ + y[0]) + Vector3d::UnitZ() * y[1];
}

double EllipticTorusSurface::signedDistance(const Vector3d& p_S) const {
  double w, z;
  Vector3d e;
  meridian(p_S, R_, w, z, e);
  const double d = (p_S - projectToSurface(p_S)).norm();
  return (w / ab_[0]) * (w / ab_[0]) + (z / ab_[1]) * (z / ab_[1]) >= 1 ? d : -d;
}

// --- ParametricCylinderSurface --------------------------------------------------------

ParametricCylinderSurface::ParametricCylinderSurface(double radius, NumericShootOptions options)
    : ParametricSurface(options), R_(radius) {
  if (!(radius > 0) || !std::isfinite(radius))
    throw WrappingError("parametric_cylinder: radius must be > 0, got " +
                                std::to_string(radius));
}

void ParametricCylinderSurface::evaluate(int, double u, double v, SurfacePointDerivs& d) const {
  const double su = std::sin(u), cu = std::cos(u);
  d.x = Vector3d(R_ * cu, R_ * su, v);
  d.xu = Vector3d(-R_ * su, R_ * cu, 0);
  d.xv = Vector3d::UnitZ();
  d.xuu = Vector3d(-R_ * cu, -R_ * su, 0);
  d.xuv = Vector3d::Zero();
  d.xvv = Vector3d::Zero();
}

Vector2d ParametricCylinderSurface::chartCoordinates(int, const Vector3d& x_S) const {
  return {std::atan2(x_S[1], x_S[0]), x_S[2]};
}

double ParametricCylinderSurface::signedDistance(const Vector3d& p_S) const {
  return std::hypot(p_S[0], p_S[1]) - R_;
}

Vector3d ParametricCylinderSurface::projectToSurface(const Vector3d& p_S) const {
  const double rho = std::hypot(p_S[0], p_S[1]);
  if (rho == 0) return {R_, 0, p_S[2]};
  return {R_ * p_S[0] / rho, R_ * p_S[1] / rho, p_S[2]};
}

}  // namespace sinew::wrapping
