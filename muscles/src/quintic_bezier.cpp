// Piecewise quintic Bézier curves (see quintic_bezier.hpp for the references).
#include "sinew/muscles/quintic_bezier.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace sinew::muscles {
namespace {

constexpr double kSqrtEps = 1.4901161193847656e-08;  // sqrt(DBL_EPSILON), OpenSim's parallel-slope test
constexpr double kUTolerance = 1e-14;                // |x(u) - x| relative to 1 + |x|
constexpr int kMaxIterations = 60;                   // bisection alone halves [0,1] to 1e-18 in 60 steps

}  // namespace

// Bernstein basis of degree 5: B_i(u) = C(5,i) u^i (1-u)^(5-i).  [Millard2013] Appendix.
double quinticBezierValue(const std::array<double, 6>& p, double u) {
  const double v = 1 - u;
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u, u5 = u4 * u;
  const double v2 = v * v, v3 = v2 * v, v4 = v3 * v, v5 = v4 * v;
  return p[0] * v5 + 5 * p[1] * u * v4 + 10 * p[2] * u2 * v3 + 10 * p[3] * u3 * v2 + 5 * p[4] * u4 * v + p[5] * u5;
}

// d/du of a degree-5 Bézier = 5 Σ (p_{i+1} − p_i) B_i^4(u).
double quinticBezierDerivativeU(const std::array<double, 6>& p, double u) {
  const double v = 1 - u;
  const double u2 = u * u, u3 = u2 * u, u4 = u3 * u;
  const double v2 = v * v, v3 = v2 * v, v4 = v3 * v;
  return 5 * ((p[1] - p[0]) * v4 + 4 * (p[2] - p[1]) * u * v3 + 6 * (p[3] - p[2]) * u2 * v2 +
              4 * (p[4] - p[3]) * u3 * v + (p[5] - p[4]) * u4);
}

QuinticBezierSegment quinticBezierCorner(double x0, double y0, double dydx0, double x1, double y1,
                                         double dydx1, double curviness, const std::string& what) {
  // Intersection C of y = y0 + dydx0 (x − x0) and y = y1 + dydx1 (x − x1).
  const double xc = std::abs(dydx0 - dydx1) > kSqrtEps ? (y1 - y0 - x1 * dydx1 + x0 * dydx0) / (dydx0 - dydx1)
                                                       : 0.5 * (x0 + x1);
  const double yc = (xc - x1) * dydx1 + y1;
  const double a = (xc - x0) * (xc - x0) + (yc - y0) * (yc - y0);
  const double b = (xc - x1) * (xc - x1) + (yc - y1) * (yc - y1);
  const double c = (x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0);
  if (!(c > a && c > b))
    throw std::invalid_argument(what + ": the points (" + std::to_string(x0) + ", " + std::to_string(y0) + ") and (" +
                                std::to_string(x1) + ", " + std::to_string(y1) + ") with slopes " +
                                std::to_string(dydx0) + " and " + std::to_string(dydx1) +
                                " do not form a C-shaped corner (the tangent lines must meet between them)");
  const double x0m = x0 + curviness * (xc - x0), y0m = y0 + curviness * (yc - y0);
  const double x1m = x1 + curviness * (xc - x1), y1m = y1 + curviness * (yc - y1);
  return {{x0, x0m, x0m, x1m, x1m, x1}, {y0, y0m, y0m, y1m, y1m, y1}};
}

QuinticBezierCurve::QuinticBezierCurve(std::vector<QuinticBezierSegment> segments, double slope_begin,
                                       double slope_end)
    : segments_(std::move(segments)), slope_begin_(slope_begin), slope_end_(slope_end) {
  if (segments_.empty()) throw std::invalid_argument("QuinticBezierCurve: no segments");
  x_begin_ = segments_.front().x[0];
  y_begin_ = segments_.front().y[0];
  x_end_ = segments_.back().x[5];
  y_end_ = segments_.back().y[5];
}

double QuinticBezierCurve::solveU(const QuinticBezierSegment& s, double x) {
  const auto& px = s.x;
  const double span = px[5] - px[0];
  double u = span != 0 ? std::clamp((x - px[0]) / span, 0.0, 1.0) : 0.5;
  // Bracket [lo, hi] with g(lo) <= 0 <= g(hi) (g = x(u) − x, increasing for a corner).
  double lo = 0, hi = 1;
  const bool increasing = px[5] >= px[0];
  const double tol = kUTolerance * (1 + std::abs(x));
  for (int it = 0; it < kMaxIterations; ++it) {
    const double g = quinticBezierValue(px, u) - x;
    if (std::abs(g) <= tol) return u;
    if ((g < 0) == increasing) lo = u; else hi = u;
    const double dg = quinticBezierDerivativeU(px, u);
    double next = dg != 0 ? u - g / dg : -1;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    if (next == u) return u;
    u = next;
  }
  return u;
}

void QuinticBezierCurve::valueAndDerivative(double x, double& y, double& dydx) const {
  if (x < x_begin_) {
    y = y_begin_ + slope_begin_ * (x - x_begin_);
    dydx = slope_begin_;
    return;
  }
  if (x > x_end_) {
    y = y_end_ + slope_end_ * (x - x_end_);
    dydx = slope_end_;
    return;
  }
  if (!std::isfinite(x)) {
    y = dydx = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  // The segment with x in [x_0, x_5) (the last one also takes x_end).
  size_t k = 0;
  while (k + 1 < segments_.size() && x >= segments_[k].x[5]) ++k;
  const QuinticBezierSegment& s = segments_[k];
  const double u = solveU(s, x);
  y = quinticBezierValue(s.y, u);
  const double dxdu = quinticBezierDerivativeU(s.x, u);
  const double dydu = quinticBezierDerivativeU(s.y, u);
  // At u = 0 or 1 of a corner both du-derivatives vanish (double control points
  // are not there: x'(0) = 5 (x1 − x0) ≠ 0 unless curviness is 0).
  dydx = dxdu != 0 ? dydu / dxdu : (k == 0 && u == 0 ? slope_begin_ : slope_end_);
}

double QuinticBezierCurve::value(double x) const {
  double y = 0, d = 0;
  valueAndDerivative(x, y, d);
  return y;
}

double QuinticBezierCurve::derivative(double x) const {
  double y = 0, d = 0;
  valueAndDerivative(x, y, d);
  return d;
}

}  // namespace sinew::muscles
