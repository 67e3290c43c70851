// EllipsoidSurface: two-chart parametric ellipsoid with exact closest point.
#include <sinew/wrapping/errors.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include "surface_closest_point.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sinew::wrapping {

using Eigen::Vector2d;
using Eigen::Vector3d;

namespace detail {

Vector3d closestPointOnEllipsoid(const Vector3d& radii, const Vector3d& p, int dim) {
  // Work in the positive octant and restore signs at the end.
  Vector3d q = Vector3d::Zero(), r = Vector3d::Ones();
  int imin = 0;
  for (int i = 0; i < dim; ++i) {
    q[i] = std::abs(p[i]);
    r[i] = radii[i];
    if (r[i] < r[imin]) imin = i;
  }
  const double rmin2 = r[imin] * r[imin];
  auto F = [&](double t, double& dF) {
    double f = -1;
    dF = 0;
    for (int i = 0; i < dim; ++i) {
      const double w = r[i] * q[i] / (t + r[i] * r[i]);
      f += w * w;
      dF -= 2 * w * w / (t + r[i] * r[i]);
    }
    return f;
  };
  Vector3d y = Vector3d::Zero();
  const double tiny = 1e-12 * r[imin];
  if (q[imin] > tiny) {
    // F is convex and decreasing on (-rmin^2, inf); F(t0) >= 0 at t0 below.
    double t = -rmin2 + r[imin] * q[imin];
    for (int it = 0; it < 200; ++it) {
      double dF = 0;
      const double f = F(t, dF);
      const double step = f / dF;
      t -= step;
      if (!(std::abs(step) > 1e-16 * (std::abs(t) + rmin2))) break;
    }
    for (int i = 0; i < dim; ++i) y[i] = r[i] * r[i] * q[i] / (t + r[i] * r[i]);
  } else {
    // Point in the plane orthogonal to the shortest axis: either the regular root
    // (t > -rmin^2) exists, or the closest point leaves that plane.
    double sum = 0;
    for (int i = 0; i < dim; ++i) {
      if (i == imin) continue;
      const double d = r[i] * r[i] - rmin2;
      y[i] = d > 0 ? r[i] * r[i] * q[i] / d : 0.0;
      sum += (y[i] / r[i]) * (y[i] / r[i]);
    }
    if (sum < 1) {
      y[imin] = r[imin] * std::sqrt(1 - sum);
    } else {
      // Regular root with y_min = 0: solve the reduced problem by bisection-safe Newton.
      double t = 0, lo = -rmin2, hi = 0;  // F(hi) < 0 for hi = 2 max r_i q_i
      for (int i = 0; i < dim; ++i) hi = std::max(hi, 2 * r[i] * q[i]);
      for (int it = 0; it < 200; ++it) {
        t = 0.5 * (lo + hi);
        double dF = 0;
        (F(t, dF) > 0 ? lo : hi) = t;
      }
      for (int i = 0; i < dim; ++i) y[i] = r[i] * r[i] * q[i] / (t + r[i] * r[i]);
    }
  }
  for (int i = 0; i < dim; ++i) y[i] = std::copysign(y[i], p[i]);
  return y;
}

}  // namespace detail

namespace {
// Chart c expresses the point in permuted axes: chart 0 (x, y, z), chart 1 (y, z, x).
Vector3d toLocal(int chart, const Vector3d& x) {
  return chart == 0 ? x : Vector3d(x[1], x[2], x[0]);
}
Vector3d toGlobal(int chart, const Vector3d& X) {
  return chart == 0 ? X : Vector3d(X[2], X[0], X[1]);
}
}  // namespace

EllipsoidSurface::EllipsoidSurface(const Vector3d& radii, NumericShootOptions options)
    : ParametricSurface(options), radii_(radii) {
  if (!(radii.minCoeff() > 0) || !radii.allFinite())
    throw WrappingError("ellipsoid: radii must be finite and > 0, got (" +
                                std::to_string(radii[0]) + ", " + std::to_string(radii[1]) +
                                ", " + std::to_string(radii[2]) + ")");
}

void EllipsoidSurface::evaluate(int chart, double u, double v, SurfacePointDerivs& d) const {
  const Vector3d r = toLocal(chart, radii_);
  const double su = std::sin(u), cu = std::cos(u), sv = std::sin(v), cv = std::cos(v);
  // u: polar angle from the chart's pole axis, v: longitude (x_u x x_v outward).
  d.x = toGlobal(chart, Vector3d(r[0] * su * cv, r[1] * su * sv, r[2] * cu));
  d.xu = toGlobal(chart, Vector3d(r[0] * cu * cv, r[1] * cu * sv, -r[2] * su));
  d.xv = toGlobal(chart, Vector3d(-r[0] * su * sv, r[1] * su * cv, 0));
  d.xuu = toGlobal(chart, Vector3d(-r[0] * su * cv, -r[1] * su * sv, -r[2] * cu));
  d.xuv = toGlobal(chart, Vector3d(-r[0] * cu * sv, r[1] * cu * cv, 0));
  d.xvv = toGlobal(chart, Vector3d(-r[0] * su * cv, -r[1] * su * sv, 0));
}

Vector2d EllipsoidSurface::chartCoordinates(int chart, const Vector3d& x_S) const {
  const Vector3d X = toLocal(chart, x_S).cwiseQuotient(toLocal(chart, radii_));
  return {std::atan2(std::hypot(X[0], X[1]), X[2]), std::atan2(X[1], X[0])};
}

double EllipsoidSurface::chartQuality(int, double u, double) const { return std::abs(std::sin(u)); }

Vector3d EllipsoidSurface::projectToSurface(const Vector3d& p_S) const {
  return detail::closestPointOnEllipsoid(radii_, p_S, 3);
}

double EllipsoidSurface::signedDistance(const Vector3d& p_S) const {
  const double d = (p_S - projectToSurface(p_S)).norm();
  return p_S.cwiseQuotient(radii_).squaredNorm() >= 1 ? d : -d;
}

Vector3d EllipsoidSurface::normal(const Vector3d& x_S) const {
  return x_S.cwiseQuotient(radii_.cwiseProduct(radii_)).normalized();
}

}  // namespace sinew::wrapping
