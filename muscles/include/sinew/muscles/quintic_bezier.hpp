// Piecewise quintic Bézier curves y(x) with C¹ joins and linear extrapolation,
// the curve family of Millard's muscle model.
//
// References
//   [Millard2013] M. Millard, T. Uchida, A. Seth, S.L. Delp, "Flexing
//     computational muscle: modeling and simulation of musculotendon
//     dynamics", J. Biomech. Eng. 135(2):021005, 2013. doi:10.1115/1.4023390
//     (Appendix: the curves are quintic Bézier splines in x(u), y(u)).
//   [OpenSim] opensim-core OpenSim/Common/SegmentedQuinticBezierToolkit.cpp
//     (calcQuinticBezierCornerControlPoints: a "corner" between two points
//     and their tangent lines) and SmoothSegmentedFunction.cpp (evaluation:
//     find the segment, solve x(u) = x for u, y and dy/dx = y'(u)/x'(u);
//     linear extrapolation outside the Bézier domain).
//
// Written for Sinew from the descriptions above (std only, no Simbody).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace sinew::muscles {

/// One quintic Bézier segment: six control points (x_i, y_i), i = 0..5.
struct QuinticBezierSegment {
  std::array<double, 6> x{};
  std::array<double, 6> y{};
};

/// Bernstein form of a quintic and its first u-derivative at u in [0, 1].
double quinticBezierValue(const std::array<double, 6>& p, double u);
double quinticBezierDerivativeU(const std::array<double, 6>& p, double u);

/// The corner segment from (x0, y0) with slope dydx0 to (x1, y1) with slope
/// dydx1: the two tangent lines meet at C (at the midpoint in x when the slopes
/// are equal to within sqrt(eps)); control points P0, P0 + c(C − P0) twice,
/// P1 + c(C − P1) twice, P1 ([OpenSim] calcQuinticBezierCornerControlPoints).
/// `curviness` c in [0, 1] is the already-scaled value. Throws
/// std::invalid_argument (message starting with `what`) when the points and
/// slopes do not form a C-shaped corner (|P0P1| must exceed |P0C| and |P1C|).
QuinticBezierSegment quinticBezierCorner(double x0, double y0, double dydx0, double x1, double y1,
                                         double dydx1, double curviness, const std::string& what);

/// y(x) through consecutive segments (segment k ends where k+1 starts), linear
/// with the end slopes outside [x_begin, x_end] ([OpenSim] SmoothSegmentedFunction).
class QuinticBezierCurve {
 public:
  QuinticBezierCurve() = default;
  /// Segments in increasing x; the extrapolation uses the first/last control
  /// points and `slope_begin` / `slope_end`.
  QuinticBezierCurve(std::vector<QuinticBezierSegment> segments, double slope_begin, double slope_end);

  double value(double x) const;
  double derivative(double x) const;
  /// Value and dy/dx from one u solve.
  void valueAndDerivative(double x, double& y, double& dydx) const;

  const std::vector<QuinticBezierSegment>& segments() const { return segments_; }
  double xBegin() const { return x_begin_; }
  double xEnd() const { return x_end_; }

  /// u in [0, 1] with x(u) = x on `segment` (x inside its x range): Newton from
  /// the linear-interpolation guess, safeguarded by bisection on the bracket
  /// that x(u) − x changes sign over; |x(u) − x| <= 1e-14 (1 + |x|).
  static double solveU(const QuinticBezierSegment& segment, double x);

 private:
  std::vector<QuinticBezierSegment> segments_;
  double x_begin_ = 0, x_end_ = 0, y_begin_ = 0, y_end_ = 0;
  double slope_begin_ = 0, slope_end_ = 0;
};

}  // namespace sinew::muscles
