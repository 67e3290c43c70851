// Numerically shot wrapping surfaces (Scholz2015 Secs. 2-3 and 6; see surface.hpp for
// the full reference). Two bases implement Surface::shoot with SUNDIALS CVODE:
//
//  * ParametricSurface: x(u, v) in one or more charts. Integrates the geodesic
//    equations in surface coordinates (Scholz2015 Eqs. 2-3 with the Christoffel
//    symbols of Eqs. 4-9) together with the scalar Jacobi equations
//    a'' + K a = 0 and r'' + K r = 0 (Eqs. 33, 46; K from Eq. 27). Near a
//    parameterization singularity (ellipsoid pole) the integration stops on a CVODE
//    root, maps position and velocity to another chart and continues.
//  * ImplicitSurface: f(x) = 0 with value, gradient and Hessian. Integrates the
//    geodesic in 3D, x'' = -((x'.H x' + 2 alpha grad.x' + alpha^2 f) / |grad|^2) grad
//    (the constrained free particle, with critically damped Baumgarte stabilisation of
//    the constraint f = 0), plus the same Jacobi equations with
//    K = grad^T adj(H) grad / |grad|^4. No charts, hence no singularities.
//
// Conventions (as surface.hpp): outward unit normal N, B = t x N, kn = II(t, t),
// tau = II(t, B), kn_perp = II(B, B) where II is the second fundamental form with
// respect to N; so dt/ds = kn N and dN/ds = -kn t - tau B along a geodesic.
//
// Thread safety: shapes are immutable after construction; each thread gets its own
// cached CVODE memory, so one surface object may be shot from many threads.
#pragma once

#include <sinew/wrapping/surface.hpp>

#include <sinew/wrapping/errors.hpp>

#include <Eigen/Core>

#include <stdexcept>
#include <string>
#include <vector>

namespace sinew::wrapping {

/// Integrator for numeric shooting (chosen by measurement, `sinew bench wrapping-complex`):
///  RungeKutta78: adaptive Fehlberg 7(8) using ARKODE's Butcher table, stepped by our own
///    fixed-size loop (default; no per-step SUNDIALS bookkeeping, no order ramp-up);
///  ArkodeErk: ARKODE ERKStep with the same table; CvodeAdams: CVODE Adams-Moulton with
///    the fixed-point solver (the paper used LSODAR, a multistep method).
enum class ShootIntegrator { RungeKutta78, ArkodeErk, CvodeAdams };

/// Integration settings for numeric shooting.
struct NumericShootOptions {
  ShootIntegrator integrator = ShootIntegrator::RungeKutta78;
  double rel_tol = 1e-10;    ///< CVODE relative tolerance (Scholz2015 Sec. 6 used 1e-9)
  double abs_tol = 1e-12;    ///< CVODE absolute tolerance [m or 1]
  long max_steps = 20000;    ///< CVODE step cap per shoot
  int sample_count = 33;     ///< points returned in Surface::shoot's samples (>= 2)
  bool isValid(std::string* why = nullptr) const;
};

/// x(u, v) and its partial derivatives up to second order, in S.
struct SurfacePointDerivs {
  Eigen::Vector3d x, xu, xv, xuu, xuv, xvv;
};

/// First (E, F, G) and second (L, M, N) fundamental forms and the outward unit normal
/// (Scholz2015 Eq. 1 and text after Eq. 21).
struct FundamentalForms {
  double E = 0, F = 0, G = 0, L = 0, M = 0, N = 0;
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
};

/// Christoffel symbols of the second kind (Scholz2015 Eqs. 4-9).
struct ChristoffelSymbols {
  double g111 = 0, g112 = 0, g122 = 0;  ///< Gamma^1_11, Gamma^1_12, Gamma^1_22
  double g211 = 0, g212 = 0, g222 = 0;  ///< Gamma^2_11, Gamma^2_12, Gamma^2_22
};

/// Elementary differential geometry of a parametric point (Scholz2015 Sec. 6, item 1).
FundamentalForms calcFundamentalForms(const SurfacePointDerivs& d);
ChristoffelSymbols calcChristoffelSymbols(const SurfacePointDerivs& d);
double calcGaussianCurvature(const FundamentalForms& f);  ///< Eq. (27)
/// Normal curvature in direction (du, dv), Eq. (21).
double calcNormalCurvature(const FundamentalForms& f, double du, double dv);
/// Geodesic torsion in direction (du, dv), Eq. (20). With N from Eq. (1) and
/// B = t x N this equals II(t, B) (checked in tests/wrapping_surfaces).
double calcGeodesicTorsion(const FundamentalForms& f, double du, double dv);

/// Base for surfaces given by one or more charts x(u, v).
class ParametricSurface : public Surface {
 public:
  explicit ParametricSurface(NumericShootOptions options = {});

  /// Number of charts; chart c covers the surface except near its singular set.
  virtual int chartCount() const { return 1; }
  /// x(u, v) and derivatives in chart c; (x_u x x_v) must point outward (Eq. 1).
  virtual void evaluate(int chart, double u, double v, SurfacePointDerivs& d) const = 0;
  /// Coordinates in chart c of the surface point nearest (or radially related) to x_S.
  virtual Eigen::Vector2d chartCoordinates(int chart, const Eigen::Vector3d& x_S) const = 0;
  /// In [0, 1]: distance from chart c's singular set (1 = regular everywhere).
  virtual double chartQuality(int /*chart*/, double /*u*/, double /*v*/) const { return 1.0; }

  /// Chart with the best quality at x_S, and the coordinates there.
  int selectChart(const Eigen::Vector3d& x_S, Eigen::Vector2d& uv) const;
  /// Gaussian curvature at surface point x_S (Eq. 27).
  double gaussianCurvature(const Eigen::Vector3d& x_S) const;
  const NumericShootOptions& options() const { return options_; }

  // Surface
  void shoot(const GeodesicParams& g, GeodesicEnds& out,
             std::vector<Eigen::Vector3d>* samples = nullptr) const override;
  Eigen::Vector3d normal(const Eigen::Vector3d& x_S) const override;
  void curvatures(const Eigen::Vector3d& x_S, const Eigen::Vector3d& d_S, double& kn,
                  double& tau) const override;

  /// Charts switch when the current chart's quality falls below this (at a CVODE/ARKODE
  /// root, or at the end of a Runge-Kutta step); a Runge-Kutta step ending below
  /// kChartRejectQuality is retried with half the step.
  static constexpr double kChartSwitchQuality = 0.35;
  static constexpr double kChartRejectQuality = 0.1;

 private:
  NumericShootOptions options_;
};

/// Base for implicit surfaces f(x) = 0, f < 0 inside, grad f != 0 on the surface.
class ImplicitSurface : public Surface {
 public:
  explicit ImplicitSurface(NumericShootOptions options = {});

  virtual double value(const Eigen::Vector3d& x_S) const = 0;
  virtual Eigen::Vector3d gradient(const Eigen::Vector3d& x_S) const = 0;
  virtual Eigen::Matrix3d hessian(const Eigen::Vector3d& x_S) const = 0;
  /// Length scale [m] for the Baumgarte rate (alpha = 1 / lengthScale).
  virtual double lengthScale() const = 0;

  double gaussianCurvature(const Eigen::Vector3d& x_S) const;  ///< Goldman's formula
  const NumericShootOptions& options() const { return options_; }

  // Surface
  void shoot(const GeodesicParams& g, GeodesicEnds& out,
             std::vector<Eigen::Vector3d>* samples = nullptr) const override;
  /// First-order distance f / |grad f| (exact to first order at the surface).
  double signedDistance(const Eigen::Vector3d& p_S) const override;
  /// Newton steps along the gradient (a nearby surface point, not the closest one).
  Eigen::Vector3d projectToSurface(const Eigen::Vector3d& p_S) const override;
  Eigen::Vector3d normal(const Eigen::Vector3d& x_S) const override;
  void curvatures(const Eigen::Vector3d& x_S, const Eigen::Vector3d& d_S, double& kn,
                  double& tau) const override;

 private:
  NumericShootOptions options_;
};

}  // namespace sinew::wrapping
