// Size variations of numerically shot surfaces (ellipsoid semi-axes, torus radii):
// the eps_theta block of a shape parameter (docs/wrapping_sensitivity.md Sec. 2.3).
//
// Fixed geodesic coordinates across sizes: the chart coordinates (u, v) of the start
// point, the chart components (du, dv) of the start tangent (re-normalised to unit
// speed, Scholz2015 Eq. 72 with the square root) and the length l. For the
// ellipsoid this is the affine map x -> diag(a'/a) x; for the torus, fixed (u, v)
// angles. The end trihedron then follows the geodesic flow on the changed surface,
// which has no closed form: it is differentiated by a central difference of two
// shoots (step kRelStep * size), so this block is as accurate as the shooting
// tolerance allows (~1e-8 relative at rel_tol 1e-13); the implicit solve is exact.
#include <sinew/wrapping/errors.hpp>
#include "sensitivity_internal.hpp"

#include <sinew/wrapping/surfaces_shapes.hpp>

#include <memory>
#include <stdexcept>
#include <string>

namespace sinew::wrapping::detail {

namespace {

constexpr double kRelStep = 1e-5;  // FD step / size: truncation ~1e-10, shooting noise ~tol / 1e-5

// The surface with size `index` changed by delta (nullptr: unsupported), and the size.
std::unique_ptr<ParametricSurface> resized(const Surface& s, int index, double delta, double* size) {
  if (const auto* e = dynamic_cast<const EllipsoidSurface*>(&s)) {
    if (index < 0 || index > 2) return nullptr;
    Eigen::Vector3d r = e->radii();
    if (size) *size = r[index];
    r[index] += delta;
    return std::make_unique<EllipsoidSurface>(r, e->options());
  }
  if (const auto* t = dynamic_cast<const TorusSurface*>(&s)) {
    if (index < 0 || index > 1) return nullptr;
    double R = t->majorRadius(), r = t->minorRadius();
    if (size) *size = index == 0 ? R : r;
    (index == 0 ? R : r) += delta;
    return std::make_unique<TorusSurface>(R, r, t->options());
  }
  return nullptr;
}

bool isSphereOrCylinder(const Surface& s) {
  return dynamic_cast<const SphereSurface*>(&s) != nullptr || dynamic_cast<const CylinderSurface*>(&s) != nullptr;
}

}  // namespace

void checkDimensionSupported(const Surface& s, int index, const std::string& who) {
  if (isSphereOrCylinder(s) && index == 0) return;
  if (resized(s, index, 0.0, nullptr)) return;
  throw WrappingError("calcPathSensitivity: " + who + ": Dimension index " + std::to_string(index) +
                              " is not supported on a '" + s.typeName() +
                              "' (sphere/cylinder: 0; ellipsoid: 0-2; torus: 0-1)");
}

void dimensionVariation(const Obstacle& o, const GeodesicParams& g_S, const ngv::GeodesicState& g, int index,
                        const std::string& who, TrihedronVariation& out) {
  checkDimensionSupported(*o.surface, index, who);
  if (isSphereOrCylinder(*o.surface)) {
    radiusVariation(o, g, who, out);
    return;
  }
  const auto& ps = dynamic_cast<const ParametricSurface&>(*o.surface);
  // Fixed coordinates: chart point and tangent components at P.
  Eigen::Vector2d uv;
  const int chart = ps.selectChart(g_S.p_S, uv);
  SurfacePointDerivs d0;
  ps.evaluate(chart, uv.x(), uv.y(), d0);
  Eigen::Matrix<double, 3, 2> X;
  X << d0.xu, d0.xv;
  const Eigen::Vector2d duv = (X.transpose() * X).ldlt().solve(X.transpose() * g_S.t_S);
  double size = 1;
  resized(*o.surface, index, 0.0, &size);
  const double h = kRelStep * size;
  GeodesicEnds e[2];
  for (int k = 0; k < 2; ++k) {
    const std::unique_ptr<ParametricSurface> s = resized(*o.surface, index, k == 0 ? h : -h, nullptr);
    SurfacePointDerivs d;
    s->evaluate(chart, uv.x(), uv.y(), d);
    GeodesicParams g1;
    g1.p_S = d.x;
    g1.t_S = (d.xu * duv.x() + d.xv * duv.y()).normalized();
    g1.length = g_S.length;
    s->shoot(g1, e[k]);
  }
  const Eigen::Matrix3d& R = o.X_GS.linear();
  const double s2h = 1.0 / (2 * h);
  out.xP = R * (e[0].P.x - e[1].P.x) * s2h;
  out.NP = R * (e[0].P.N - e[1].P.N) * s2h;
  out.BP = R * (e[0].P.B - e[1].P.B) * s2h;
  out.xQ = R * (e[0].Q.x - e[1].Q.x) * s2h;
  out.NQ = R * (e[0].Q.N - e[1].Q.N) * s2h;
  out.BQ = R * (e[0].Q.B - e[1].Q.B) * s2h;
  out.dlength = 0;
}

}  // namespace sinew::wrapping::detail
