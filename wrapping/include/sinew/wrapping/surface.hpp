// Wrapping surfaces for the NGV method.
//
// Reference: A. Scholz, M. Sherman, I. Stavness, S. Delp, A. Kecskemethy,
// "A fast multi-obstacle muscle wrapping method using natural geodesic variations",
// Multibody System Dynamics 36 (2016) 195-219, doi:10.1007/s11044-015-9451-0
// (cited as Scholz2015 below).
//
// Notation: every vector here is expressed in the surface frame S (suffix _S).
// A geodesic is given by its start point, unit start tangent and length
// (Scholz2015 Eq. 11, chart-free). N is the OUTWARD unit normal, B = t x N.
#pragma once

#include <sinew/wrapping/errors.hpp>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace sinew::wrapping {

/// Boundary-point trihedron of a geodesic (Scholz2015 Eqs. 12-13), in S.
/// x: point [m]; t: unit tangent; N: outward unit normal; B = t x N.
struct Trihedron {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  Eigen::Vector3d t = Eigen::Vector3d::UnitX();
  Eigen::Vector3d N = Eigen::Vector3d::UnitZ();
  Eigen::Vector3d B = -Eigen::Vector3d::UnitY();
};

/// Geodesic parameters (Scholz2015 Eq. 11 in spirit): start point p_S on the
/// surface, unit tangent t_S at p_S (tangent to the surface), length [m] >= 0 in
/// normal use (the solver may pass small negative lengths transiently; a surface
/// must then shoot backwards along -t).
struct GeodesicParams {
  Eigen::Vector3d p_S = Eigen::Vector3d::Zero();
  Eigen::Vector3d t_S = Eigen::Vector3d::UnitX();
  double length = 0;
};

/// What NGV needs from shooting one geodesic (Scholz2015 Sec. 3).
/// Curvature conventions (all along the geodesic, outward normal N, B = t x N):
///   kn  = normal curvature in direction t,  with dt/ds = kn N along the geodesic
///         (Scholz2015 Eq. 23: for a convex surface and outward N, kn < 0);
///   tau = geodesic torsion in direction t,  with dN/ds = -kn t - tau B (Eq. 23);
///   kn_perp = normal curvature in direction B (the geodesic torsion in direction
///         B is -tau, Eq. 25).
/// Jacobi scalars at Q (s = length):
///   a, da: solution of a'' + K a = 0, a(0)=1, a'(0)=0 (Eq. 33): binormal start shift;
///   r, dr: solution of r'' + K r = 0, r(0)=0, r'(0)=1 (Eq. 46): direction rotation.
struct GeodesicEnds {
  Trihedron P, Q;
  double length = 0;
  double kn_P = 0, tau_P = 0, kn_Q = 0, tau_Q = 0;
  double kn_perp_P = 0, kn_perp_Q = 0;
  double a = 1, da = 0;
  double r = 0, dr = 0;
};

/// A smooth wrapping surface, described in its own frame S.
class Surface {
 public:
  virtual ~Surface() = default;
  virtual std::string typeName() const = 0;

  /// Shoot a geodesic from g. If samples != nullptr, append interior points (in S,
  /// including both ends) for output/plots; never used in the Newton hot path.
  virtual void shoot(const GeodesicParams& g, GeodesicEnds& out,
                     std::vector<Eigen::Vector3d>* samples = nullptr) const = 0;

  /// Signed distance [m], > 0 outside. May be approximate away from the surface but
  /// must have the right sign and be exact to first order near it.
  virtual double signedDistance(const Eigen::Vector3d& p_S) const = 0;
  /// Closest (or a nearby, consistent) point on the surface.
  virtual Eigen::Vector3d projectToSurface(const Eigen::Vector3d& p_S) const = 0;
  /// Outward unit normal at surface point x_S.
  virtual Eigen::Vector3d normal(const Eigen::Vector3d& x_S) const = 0;
  /// Normal curvature kn and geodesic torsion tau at surface point x_S in unit
  /// tangent direction d_S (conventions as in GeodesicEnds).
  virtual void curvatures(const Eigen::Vector3d& x_S, const Eigen::Vector3d& d_S,
                          double& kn, double& tau) const = 0;

  /// Apply a finite natural correction d = [ds_P, dbeta_P, dtheta, dl]
  /// (Scholz2015 Eqs. 64-73) to g. The default is chart-free: move the start point
  /// by ds t + dbeta B and project it back to the surface (Eq. 67), rotate the
  /// tangent by dtheta about N (Eq. 68), project it onto the new tangent plane
  /// (Eqs. 69-71) and normalise to unit speed (Eq. 72, with the square root), then
  /// add dl to the length (Eq. 73). Surfaces with a chart may override.
  virtual void applyCorrection(GeodesicParams& g, const Eigen::Vector4d& d) const;

  /// Minimum of signedDistance along the segment a_S -> b_S; writes the segment
  /// parameter lambda in [0,1] of the minimum. Default: sampling + golden-section
  /// search; analytic surfaces override with a closed form.
  virtual double minDistanceOnSegment(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S,
                                      double& lambda) const;

  /// True only if the solid bounded by the surface (the side signedDistance() < 0)
  /// is a convex set, so that a straight segment between two outside points that
  /// does not enter it is the shortest path around it (solvePath then releases an
  /// unhinted contact whose neighbouring segment clears the obstacle). The default
  /// false is always safe: it only disables that release rule.
  virtual bool isConvex() const { return false; }
};

/// Sphere of radius R centred at the origin of S. Geodesics are great circles:
/// K = 1/R^2, a = cos(s/R), r = R sin(s/R), kn = -1/R, tau = 0.
class SphereSurface final : public Surface {
 public:
  explicit SphereSurface(double radius);  // throws WrappingError unless radius > 0
  double radius() const { return radius_; }
  std::string typeName() const override { return "sphere"; }
  bool isConvex() const override { return true; }  // the solid ball
  void shoot(const GeodesicParams& g, GeodesicEnds& out,
             std::vector<Eigen::Vector3d>* samples = nullptr) const override;
  double signedDistance(const Eigen::Vector3d& p_S) const override;
  Eigen::Vector3d projectToSurface(const Eigen::Vector3d& p_S) const override;
  Eigen::Vector3d normal(const Eigen::Vector3d& x_S) const override;
  void curvatures(const Eigen::Vector3d& x_S, const Eigen::Vector3d& d_S, double& kn,
                  double& tau) const override;
  double minDistanceOnSegment(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S,
                              double& lambda) const override;
  /// Exact update: the start point moves along the geodesic in direction
  /// ds t + dbeta B and the rotated tangent is parallel transported with it.
  void applyCorrection(GeodesicParams& g, const Eigen::Vector4d& d) const override;

 private:
  double radius_;
};

/// Infinite circular cylinder of radius R, axis = local z through the origin of S.
/// Geodesics are helices: K = 0, so a = 1, a' = 0, r = s, r' = 1.
class CylinderSurface final : public Surface {
 public:
  explicit CylinderSurface(double radius);  // throws WrappingError unless radius > 0
  double radius() const { return radius_; }
  std::string typeName() const override { return "cylinder"; }
  bool isConvex() const override { return true; }  // the infinite solid cylinder
  void shoot(const GeodesicParams& g, GeodesicEnds& out,
             std::vector<Eigen::Vector3d>* samples = nullptr) const override;
  double signedDistance(const Eigen::Vector3d& p_S) const override;
  Eigen::Vector3d projectToSurface(const Eigen::Vector3d& p_S) const override;
  Eigen::Vector3d normal(const Eigen::Vector3d& x_S) const override;
  void curvatures(const Eigen::Vector3d& x_S, const Eigen::Vector3d& d_S, double& kn,
                  double& tau) const override;
  double minDistanceOnSegment(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S,
                              double& lambda) const override;
  /// Exact update: the start point moves along the geodesic in direction
  /// ds t + dbeta B and the rotated tangent is parallel transported with it.
  void applyCorrection(GeodesicParams& g, const Eigen::Vector4d& d) const override;

 private:
  double radius_;
};

}  // namespace sinew::wrapping
