// ParametricSurface: differential geometry of x(u, v) and numeric geodesic shooting
// in surface coordinates (Scholz2015 Eqs. 1-10, 20-21, 27, 33, 46).
#include <sinew/wrapping/errors.hpp>
#include <sinew/wrapping/surfaces_numeric.hpp>

#include "geodesic_shooting_cvode.hpp"

#include <array>
#include <cmath>

namespace sinew::wrapping {

using Eigen::Vector2d;
using Eigen::Vector3d;

bool NumericShootOptions::isValid(std::string* why) const {
  auto fail = [&](const char* m) {
    if (why != nullptr) *why = m;
    return false;
  };
  if (!(rel_tol > 0 && rel_tol < 1e-2)) return fail("rel_tol must be in (0, 1e-2)");
  if (!(abs_tol > 0)) return fail("abs_tol must be > 0");
  if (max_steps < 10) return fail("max_steps must be >= 10");
  if (sample_count < 2) return fail("sample_count must be >= 2");
  return true;
}

FundamentalForms calcFundamentalForms(const SurfacePointDerivs& d) {
  FundamentalForms f;
  f.E = d.xu.dot(d.xu);
  f.F = d.xu.dot(d.xv);
  f.G = d.xv.dot(d.xv);
  f.normal = d.xu.cross(d.xv).normalized();  // Eq. (1)
  f.L = f.normal.dot(d.xuu);
  f.M = f.normal.dot(d.xuv);
  f.N = f.normal.dot(d.xvv);
  return f;
}

ChristoffelSymbols calcChristoffelSymbols(const SurfacePointDerivs& d) {
  const double A = d.xuu.dot(d.xv), B = d.xu.dot(d.xvv), C = d.xu.dot(d.xuv),
               D = d.xuv.dot(d.xv), E = d.xu.dot(d.xu), F = d.xu.dot(d.xv),
               G = d.xv.dot(d.xv), Eu = 2 * d.xuu.dot(d.xu), Gv = 2 * d.xvv.dot(d.xv);
  const double det = E * G - F * F;
  ChristoffelSymbols c;
  c.g111 = (0.5 * Eu * G - A * F) / det;   // Eq. (4)
  c.g112 = (C * G - D * F) / det;          // Eq. (5)
  c.g122 = (B * G - 0.5 * F * Gv) / det;   // Eq. (6)
  c.g211 = (0.5 * Eu * F - A * E) / -det;  // Eq. (7)
  c.g212 = (C * F - D * E) / -det;         // Eq. (8)
  c.g222 = (B * F - 0.5 * E * Gv) / -det;  // Eq. (9)
  return c;
}

double calcGaussianCurvature(const FundamentalForms& f) {
  return (f.L * f.N - f.M * f.M) / (f.E * f.G - f.F * f.F);  // Eq. (27)
}

double calcNormalCurvature(const FundamentalForms& f, double du, double dv) {
  // Eq. (21)
  return (f.L * du * du + 2 * f.M * du * dv + f.N * dv * dv) /
         (f.E * du * du + 2 * f.F * du * dv + f.G * dv * dv);
}

double calcGeodesicTorsion(const FundamentalForms& f, double du, double dv) {
  // Eq. (20)
  const double num = (f.F * f.L - f.E * f.M) * du * du + (f.G * f.L - f.E * f.N) * du * dv +
                     (f.G * f.M - f.F * f.N) * dv * dv;
  return num / (std::sqrt(f.E * f.G - f.F * f.F) *
                (f.E * du * du + 2 * f.F * du * dv + f.G * dv * dv));
}

namespace {

// Surface coordinates (du, dv) of a tangent vector w = x_u du + x_v dv.
Vector2d tangentComponents(const SurfacePointDerivs& d, const FundamentalForms& f,
                           const Vector3d& w) {
  const double bu = d.xu.dot(w), bv = d.xv.dot(w), det = f.E * f.G - f.F * f.F;
  return {(f.G * bu - f.F * bv) / det, (f.E * bv - f.F * bu) / det};
}

double secondForm(const FundamentalForms& f, const Vector2d& a, const Vector2d& b) {
  return f.L * a[0] * b[0] + f.M * (a[0] * b[1] + a[1] * b[0]) + f.N * a[1] * b[1];
}

// Boundary trihedron and curvatures at (u, v) for the tangent with components up, vp.
void fillEnd(const SurfacePointDerivs& d, const FundamentalForms& f, const Vector2d& uvp,
             Trihedron& tri, double& kn, double& tau, double& kn_perp) {
  tri.x = d.x;
  tri.N = f.normal;
  tri.t = (d.xu * uvp[0] + d.xv * uvp[1]).normalized();
  tri.B = tri.t.cross(tri.N);
  const Vector2d ct = tangentComponents(d, f, tri.t), cb = tangentComponents(d, f, tri.B);
  kn = secondForm(f, ct, ct);       // Eq. (21), unit t
  tau = secondForm(f, ct, cb);      // equals Eq. (20) for B = t x N
  kn_perp = secondForm(f, cb, cb);  // Eq. (21) in direction B
}

// y = [u, v, u', v', a, a', r, r'].
class ParametricGeodesicOde final : public detail::OdeSystem {
 public:
  ParametricGeodesicOde(const ParametricSurface& s, int chart) : surf_(s), chart_(chart) {}
  int size() const override { return 8; }
  int rootCount() const override { return surf_.chartCount() > 1 ? 1 : 0; }
  bool rhs(double, const double* y, double* dy) override {
    SurfacePointDerivs d;
    surf_.evaluate(chart_, y[0], y[1], d);
    // Fused Eqs. (4)-(9) and (27): with c = x_u x x_v, |c|^2 = EG - F^2 and
    // LN - M^2 = ((c.x_uu)(c.x_vv) - (c.x_uv)^2) / |c|^2, so no square root is needed.
    const double E = d.xu.dot(d.xu), F = d.xu.dot(d.xv), G = d.xv.dot(d.xv);
    const double A = d.xuu.dot(d.xv), B = d.xu.dot(d.xvv), C = d.xu.dot(d.xuv), D = d.xuv.dot(d.xv);
    const double Eu2 = d.xuu.dot(d.xu), Gv2 = d.xvv.dot(d.xv);  // E_u / 2, G_v / 2
    const double det = E * G - F * F;
    const Vector3d c = d.xu.cross(d.xv);
    const double l = c.dot(d.xuu), m = c.dot(d.xuv), n = c.dot(d.xvv);
    const double up = y[2], vp = y[3];
    const double uu = up * up, uv = 2 * up * vp, vv = vp * vp;
    // Eqs. (4)-(6) and (7)-(9): Gamma^1 = (G a1 - F a2) / det, Gamma^2 = (E a2 - F a1) / det
    // with a1 = x_u . (x_ij), a2 = x_v . (x_ij) contracted with the velocity.
    const double a1 = Eu2 * uu + C * uv + B * vv;  // x_u . (x_uu u'^2 + 2 x_uv u'v' + x_vv v'^2)
    const double a2 = A * uu + D * uv + Gv2 * vv;  // x_v . (...)
    dy[0] = up;
    dy[1] = vp;
    dy[2] = -(G * a1 - F * a2) / det;  // Eq. (2)
    dy[3] = -(E * a2 - F * a1) / det;  // Eq. (3)
    const double K = (l * n - m * m) / (det * det);  // Eq. (27)
    dy[4] = y[5];
    dy[5] = -K * y[4];  // Eq. (33)
    dy[6] = y[7];
    dy[7] = -K * y[6];  // Eq. (46)
    for (int i = 0; i < 8; ++i)
      if (!std::isfinite(dy[i])) return false;
    return true;
  }
  void roots(double, const double* y, double* g) override {
    g[0] = surf_.chartQuality(chart_, y[0], y[1]) - ParametricSurface::kChartSwitchQuality;
  }
  bool acceptStep(const double* y) override {
    return surf_.chartCount() == 1 ||
           surf_.chartQuality(chart_, y[0], y[1]) > ParametricSurface::kChartRejectQuality;
  }
  void afterStep(double, double* y) override {
    if (surf_.chartCount() > 1 &&
        surf_.chartQuality(chart_, y[0], y[1]) < ParametricSurface::kChartSwitchQuality)
      switchChart(y);
  }
  /// Express position and velocity in the best chart; false if that is the current one.
  bool switchChart(double* y) {
    SurfacePointDerivs dc;
    surf_.evaluate(chart_, y[0], y[1], dc);
    const Vector3d x = dc.x, v = dc.xu * y[2] + dc.xv * y[3];
    Vector2d w;
    const int next = surf_.selectChart(x, w);
    if (next == chart_) return false;
    SurfacePointDerivs dn;
    surf_.evaluate(next, w[0], w[1], dn);
    const Vector2d wp = tangentComponents(dn, calcFundamentalForms(dn), v);
    y[0] = w[0];
    y[1] = w[1];
    y[2] = wp[0];
    y[3] = wp[1];
    chart_ = next;
    return true;
  }
  int chart() const { return chart_; }

 private:
  const ParametricSurface& surf_;
  int chart_;
};

}  // namespace

ParametricSurface::ParametricSurface(NumericShootOptions options) : options_(options) {
  std::string why;
  if (!options_.isValid(&why)) throw WrappingError("NumericShootOptions: " + why);
}

int ParametricSurface::selectChart(const Vector3d& x_S, Vector2d& uv) const {
  int best = 0;
  double best_q = -1;
  for (int c = 0; c < chartCount(); ++c) {
    const Vector2d w = chartCoordinates(c, x_S);
    const double q = chartQuality(c, w[0], w[1]);
    if (q > best_q) {
      best_q = q;
      best = c;
      uv = w;
    }
  }
  return best;
}

double ParametricSurface::gaussianCurvature(const Vector3d& x_S) const {
  Vector2d uv;
  const int c = selectChart(x_S, uv);
  SurfacePointDerivs d;
  evaluate(c, uv[0], uv[1], d);
  return calcGaussianCurvature(calcFundamentalForms(d));
}

Vector3d ParametricSurface::normal(const Vector3d& x_S) const {
  Vector2d uv;
  const int c = selectChart(x_S, uv);
  SurfacePointDerivs d;
  evaluate(c, uv[0], uv[1], d);
  return d.xu.cross(d.xv).normalized();
}

void ParametricSurface::curvatures(const Vector3d& x_S, const Vector3d& d_S, double& kn,
                                   double& tau) const {
  Vector2d uv;
  const int c = selectChart(x_S, uv);
  SurfacePointDerivs d;
  evaluate(c, uv[0], uv[1], d);
  const FundamentalForms f = calcFundamentalForms(d);
  const Vector3d t = (d_S - d_S.dot(f.normal) * f.normal).normalized();
  const Vector3d B = t.cross(f.normal);
  const Vector2d ct = tangentComponents(d, f, t), cb = tangentComponents(d, f, B);
  kn = secondForm(f, ct, ct);
  tau = secondForm(f, ct, cb);
}

void ParametricSurface::shoot(const GeodesicParams& g, GeodesicEnds& out,
                              std::vector<Vector3d>* samples) const {
  // Start point and unit-speed direction (Eq. 10) in the best chart.
  Vector2d uv;
  int chart = selectChart(g.p_S, uv);
  SurfacePointDerivs d;
  evaluate(chart, uv[0], uv[1], d);
  FundamentalForms f = calcFundamentalForms(d);
  const Vector3d t = detail::tangentStart(typeName(), g.t_S, f.normal, g.length);
  Vector2d uvp = tangentComponents(d, f, t);
  out.length = g.length;
  fillEnd(d, f, uvp, out.P, out.kn_P, out.tau_P, out.kn_perp_P);

  std::array<double, 8> y{uv[0], uv[1], uvp[0], uvp[1], 1.0, 0.0, 0.0, 1.0};
  if (samples != nullptr) samples->push_back(d.x);
  const double L = g.length;
  if (std::abs(L) > 0) {
    ParametricGeodesicOde ode(*this, chart);
    const detail::OdeTolerances tol = detail::toOdeTolerances(options_);
    detail::CvodeRun run(ode, 0.0, y.data(), L, tol);
    const int n_targets = samples != nullptr ? options_.sample_count - 1 : 1;
    for (int k = 1; k <= n_targets; ++k) {
      const double target = k == n_targets ? L : L * k / n_targets;
      double s = 0;
      for (int guard = 0;; ++guard) {
        const detail::AdvanceStatus st = run.advance(target, y.data(), s);
        if (st == detail::AdvanceStatus::Failed)
          detail::throwShootingFailed(typeName(), L, run.error());
        if (st == detail::AdvanceStatus::Reached) break;
        if (guard > 1000)
          throw GeodesicShootingError(typeName() + ": too many chart switches");
        // Chart switch (SUNDIALS backends): same point and velocity in the best chart.
        if (!ode.switchChart(y.data())) continue;  // nothing better: keep going
        run.restart(s, y.data());
      }
      if (samples != nullptr) {
        SurfacePointDerivs ds;
        evaluate(ode.chart(), y[0], y[1], ds);
        samples->push_back(ds.x);
      }
    }
    chart = ode.chart();
  } else if (samples != nullptr) {
    samples->push_back(d.x);
  }

  // End trihedron and Jacobi scalars at Q.
  evaluate(chart, y[0], y[1], d);
  f = calcFundamentalForms(d);
  fillEnd(d, f, Vector2d(y[2], y[3]), out.Q, out.kn_Q, out.tau_Q, out.kn_perp_Q);
  out.a = y[4];
  out.da = y[5];
  out.r = y[6];
  out.dr = y[7];
}

}  // namespace sinew::wrapping
