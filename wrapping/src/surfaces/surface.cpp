// Default (chart-free) implementations of the Surface interface.
#include <sinew/wrapping/surface.hpp>

#include <algorithm>
#include <cmath>

namespace sinew::wrapping {

void Surface::applyCorrection(GeodesicParams& g, const Eigen::Vector4d& d) const {
  const Eigen::Vector3d N = normal(g.p_S);
  const Eigen::Vector3d B = g.t_S.cross(N);
  // Scholz2015 Eq. (67), chart-free: displace along t and B, back onto S.
  const Eigen::Vector3d p_new = projectToSurface(g.p_S + d[0] * g.t_S + d[1] * B);
  // Eq. (68): rotate the start direction by dtheta about N (dt/dtheta = B, Eq. 41).
  const Eigen::Vector3d t_rot = std::cos(d[2]) * g.t_S + std::sin(d[2]) * B;
  // Eqs. (69)-(71): keep the spatial direction, drop its normal component at the
  // new point; Eq. (72) with the square root: unit speed.
  const Eigen::Vector3d N_new = normal(p_new);
  Eigen::Vector3d t_new = t_rot - t_rot.dot(N_new) * N_new;
  const double n = t_new.norm();
  if (n > 1e-12) {
    t_new /= n;
  } else {  // direction along the new normal: fall back to the old binormal side
    t_new = N_new.cross(B).normalized();
  }
  g.p_S = p_new;
  g.t_S = t_new;
  g.length += d[3];  // Eq. (73)
}

double Surface::minDistanceOnSegment(const Eigen::Vector3d& a_S, const Eigen::Vector3d& b_S,
                                     double& lambda) const {
  // Coarse sampling, then golden-section refinement around the best sample.
  constexpr int kSamples = 32;
  auto f = [&](double l) { return signedDistance(a_S + l * (b_S - a_S)); };
  int best = 0;
  double fbest = f(0.0);
  for (int k = 1; k <= kSamples; ++k) {
    const double fk = f(double(k) / kSamples);
    if (fk < fbest) {
      fbest = fk;
      best = k;
    }
  }
  double lo = std::max(0.0, double(best - 1) / kSamples);
  double hi = std::min(1.0, double(best + 1) / kSamples);
  const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - gr * (hi - lo), x2 = lo + gr * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 60 && hi - lo > 1e-12; ++it) {
    if (f1 < f2) {
      hi = x2; x2 = x1; f2 = f1; x1 = hi - gr * (hi - lo); f1 = f(x1);
    } else {
      lo = x1; x1 = x2; f1 = f2; x2 = lo + gr * (hi - lo); f2 = f(x2);
    }
  }
  const double lm = 0.5 * (lo + hi);
  const double fm = f(lm);
  if (fm < fbest) {
    lambda = lm;
    return fm;
  }
  lambda = double(best) / kSamples;
  return fbest;
}

}  // namespace sinew::wrapping
