// Concrete numerically shot wrapping surfaces (see surfaces_numeric.hpp).
// All shapes live in their own frame S; constructors validate their dimensions and
// throw WrappingError naming the shape and the bad value.
#pragma once

#include <sinew/wrapping/errors.hpp>
#include <sinew/wrapping/surfaces_numeric.hpp>

#include <Eigen/Core>

namespace sinew::wrapping {

/// Ellipsoid (x/A)^2 + (y/B)^2 + (z/C)^2 = 1, radii = (A, B, C) [m].
/// Two charts of polar angle u and longitude v: chart 0 has its poles on +-z, chart 1
/// (the axes cyclically permuted, z -> x) on +-x; a geodesic switches chart when
/// sin(u) < kChartSwitchQuality, so paths may slide over any pole.
class EllipsoidSurface final : public ParametricSurface {
 public:
  explicit EllipsoidSurface(const Eigen::Vector3d& radii, NumericShootOptions options = {});
  const Eigen::Vector3d& radii() const { return radii_; }
  std::string typeName() const override { return "ellipsoid"; }
  bool isConvex() const override { return true; }  // the solid ellipsoid

  int chartCount() const override { return 2; }
  void evaluate(int chart, double u, double v, SurfacePointDerivs& d) const override;
  Eigen::Vector2d chartCoordinates(int chart, const Eigen::Vector3d& x_S) const override;
  double chartQuality(int chart, double u, double v) const override;

  /// Exact Euclidean signed distance (closest point by a safeguarded 1D Newton).
  double signedDistance(const Eigen::Vector3d& p_S) const override;
  Eigen::Vector3d projectToSurface(const Eigen::Vector3d& p_S) const override;
  Eigen::Vector3d normal(const Eigen::Vector3d& x_S) const override;  // closed form

 private:
  Eigen::Vector3d radii_;
};

/// Torus about the local z axis: x = ((R + r cos v) cos u, (R + r cos v) sin u, r sin v),
/// with major radius R > minor radius r > 0. One periodic chart (the seam is periodicity).
class TorusSurface final : public ParametricSurface {
 public:
  TorusSurface(double major_radius, double minor_radius, NumericShootOptions options = {});
  double majorRadius() const { return R_; }
  double minorRadius() const { return r_; }
  std::string typeName() const override { return "torus"; }

  void evaluate(int chart, double u, double v, SurfacePointDerivs& d) const override;
  Eigen::Vector2d chartCoordinates(int chart, const Eigen::Vector3d& x_S) const override;
  double signedDistance(const Eigen::Vector3d& p_S) const override;  // exact
  Eigen::Vector3d projectToSurface(const Eigen::Vector3d& p_S) const override;

 private:
  double R_, r_;
};

/// Torus with an elliptic tube: x = ((R + a cos v) cos u, (R + a cos v) sin u, b sin v);
/// tube radii a (radial, a < R) and b (along z).
class EllipticTorusSurface final : public ParametricSurface {
 public:
  EllipticTorusSurface(double major_radius, const Eigen::Vector2d& tube_radii,
                       NumericShootOptions options = {});
  double majorRadius() const { return R_; }
  const Eigen::Vector2d& tubeRadii() const { return ab_; }
  std::string typeName() const override { return "elliptic_torus"; }

  void evaluate(int chart, double u, double v, SurfacePointDerivs& d) const override;
  Eigen::Vector2d chartCoordinates(int chart, const Eigen::Vector3d& x_S) const override;
  double signedDistance(const Eigen::Vector3d& p_S) const override;  // exact (2D ellipse)
  Eigen::Vector3d projectToSurface(const Eigen::Vector3d& p_S) const override;

 private:
  double R_;
  Eigen::Vector2d ab_;
};

/// Rectangle [x_min, x_max] x [y_min, y_max] in S over which a patch is defined.
struct PatchDomain {
  double x_min = -1, x_max = 1, y_min = -1, y_max = 1;
};

/// Height field z = f(x, y), f a polynomial of total degree n in the normalised
/// coordinates xi = (x - xc) / hx, eta = (y - yc) / hy (centre and half-widths of the
/// domain). Coefficients are ordered by total degree d = 0..n, then by decreasing power
/// of xi: 1 | xi, eta | xi^2, xi eta, eta^2 | ... ((n+1)(n+2)/2 of them).
/// Chart x(u, v) = (u, v, f(u, v)); the outward normal points to +z (the side the path
/// runs on). Outside the domain the polynomial is extrapolated.
class PolynomialPatchSurface final : public ParametricSurface {
 public:
  PolynomialPatchSurface(const PatchDomain& domain, int degree, const Eigen::VectorXd& coefficients,
                         NumericShootOptions options = {});
  /// Least-squares fit (QR) of a degree-n polynomial to points (rows x, y, z) inside
  /// the domain. Throws WrappingError if there are too few points or the
  /// problem is rank deficient. rms_residual (optional) receives the RMS z error [m].
  static PolynomialPatchSurface fit(const PatchDomain& domain, int degree,
                                    const Eigen::MatrixX3d& points, double* rms_residual = nullptr,
                                    NumericShootOptions options = {});
  static int coefficientCount(int degree) { return (degree + 1) * (degree + 2) / 2; }

  const PatchDomain& domain() const { return domain_; }
  int degree() const { return degree_; }
  const Eigen::VectorXd& coefficients() const { return coeffs_; }
  /// f, f_x, f_y, f_xx, f_xy, f_yy at (x, y).
  void height(double x, double y, double out[6]) const;
  std::string typeName() const override { return "patch"; }

  void evaluate(int chart, double u, double v, SurfacePointDerivs& d) const override;
  Eigen::Vector2d chartCoordinates(int chart, const Eigen::Vector3d& x_S) const override;
  /// Closest point by Gauss-Newton over (u, v) started below p_S.
  Eigen::Vector3d projectToSurface(const Eigen::Vector3d& p_S) const override;
  double signedDistance(const Eigen::Vector3d& p_S) const override;

 private:
  PatchDomain domain_;
  int degree_;
  Eigen::VectorXd coeffs_;
  double xc_, yc_, hx_, hy_;
};

/// Circular cylinder (axis local z) as a parametric surface x = (R cos u, R sin u, v):
/// a numeric twin of CylinderSurface for cross-checks and the numeric/analytic benchmark.
class ParametricCylinderSurface final : public ParametricSurface {
 public:
  explicit ParametricCylinderSurface(double radius, NumericShootOptions options = {});
  double radius() const { return R_; }
  std::string typeName() const override { return "parametric_cylinder"; }
  bool isConvex() const override { return true; }  // as CylinderSurface
  void evaluate(int chart, double u, double v, SurfacePointDerivs& d) const override;
  Eigen::Vector2d chartCoordinates(int chart, const Eigen::Vector3d& x_S) const override;
  double signedDistance(const Eigen::Vector3d& p_S) const override;
  Eigen::Vector3d projectToSurface(const Eigen::Vector3d& p_S) const override;

 private:
  double R_;
};

/// Superellipsoid |x/A|^p + |y/B|^p + |z/C|^p = 1 as an implicit surface, p >= 2
/// (p = 2: the implicit ellipsoid). f = sum |x_i / r_i|^p - 1.
class SuperellipsoidSurface final : public ImplicitSurface {
 public:
  SuperellipsoidSurface(const Eigen::Vector3d& radii, double exponent,
                        NumericShootOptions options = {});
  const Eigen::Vector3d& radii() const { return radii_; }
  double exponent() const { return p_; }
  std::string typeName() const override { return p_ == 2.0 ? "implicit_ellipsoid" : "superellipsoid"; }
  /// The solid sum |x_i / r_i|^p <= 1 is convex for every p >= 1 (here p >= 2).
  bool isConvex() const override { return true; }
  double value(const Eigen::Vector3d& x_S) const override;
  Eigen::Vector3d gradient(const Eigen::Vector3d& x_S) const override;
  Eigen::Matrix3d hessian(const Eigen::Vector3d& x_S) const override;
  double lengthScale() const override { return radii_.minCoeff(); }

 private:
  Eigen::Vector3d radii_;
  double p_;
};

/// The implicit ellipsoid (x/A)^2 + (y/B)^2 + (z/C)^2 - 1 = 0.
inline SuperellipsoidSurface makeImplicitEllipsoid(const Eigen::Vector3d& radii,
                                                   NumericShootOptions options = {}) {
  return SuperellipsoidSurface(radii, 2.0, options);
}

}  // namespace sinew::wrapping
