// Independent reference for geodesic lengths (shares no code with the geodesic
// shooter or the NGV solver). A curve on the surface c(x) = 0 between fixed end
// points A and B is discretised as a polyline v_0 = A, v_1..v_{m-1}, v_m = B with every
// vertex on the surface, and its length as
//   F = sqrt(m * sum_k |v_{k+1} - v_k|^2)  (>= the chord sum, equal for equal chords).
// Minimisers have equal chords, so F -> shortest length with a smooth error expansion
// in 1/m^2 (a plain chord sum is ill-posed: vertices bunch up and chords cut through
// the body). F is minimised by Newton's method on the free vertices' tangent-plane
// coordinates (Lagrangian Hessian including the constraint curvature, Levenberg
// damping if needed); the limit is Richardson-extrapolated in m.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <cmath>
#include <functional>
#include <vector>

namespace sinew::wrapping::testing {

struct Constraint {
  // c(x), gradient and Hessian; c = 0 on the surface.
  std::function<double(const Eigen::Vector3d&)> c;
  std::function<Eigen::Vector3d(const Eigen::Vector3d&)> grad;
  std::function<Eigen::Matrix3d(const Eigen::Vector3d&)> hess;
};

inline Eigen::Vector3d projectOnto(const Constraint& k, Eigen::Vector3d x) {
  for (int it = 0; it < 50; ++it) {
    const Eigen::Vector3d g = k.grad(x);
    const double c = k.c(x);
    x -= c / g.squaredNorm() * g;
    if (std::abs(c) < 1e-16) break;
  }
  return x;
}

inline double discreteLength(const std::vector<Eigen::Vector3d>& v) {
  double Q = 0;
  for (std::size_t k = 0; k + 1 < v.size(); ++k) Q += (v[k + 1] - v[k]).squaredNorm();
  return std::sqrt(double(v.size() - 1) * Q);
}

/// Minimise F (above) over v_1..v_{m-1} on the surface, v_0 and v_m fixed (m+1 points).
inline double minimiseDiscreteLength(const Constraint& k, std::vector<Eigen::Vector3d> v,
                                     int iterations = 60) {
  const int n = int(v.size()), m = n - 1;
  for (auto& x : v) x = projectOnto(k, x);
  double F = discreteLength(v);
  for (int it = 0; it < iterations; ++it) {
    // Gradient and Hessian in R^{3n}.
    Eigen::VectorXd G = Eigen::VectorXd::Zero(3 * n), q = Eigen::VectorXd::Zero(3 * n);
    Eigen::MatrixXd H = Eigen::MatrixXd::Zero(3 * n, 3 * n), HQ = Eigen::MatrixXd::Zero(3 * n, 3 * n);
    double Q = 0;
    for (int s = 0; s < m; ++s) {
      const Eigen::Vector3d d = v[s + 1] - v[s];
      Q += d.squaredNorm();
      q.segment<3>(3 * s) -= 2 * d;
      q.segment<3>(3 * s + 3) += 2 * d;
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
          HQ.block<3, 3>(3 * (s + a), 3 * (s + b)) += (a == b ? 2.0 : -2.0) * Eigen::Matrix3d::Identity();
    }
    const double S = std::sqrt(m * Q);
    G += (m / (2 * S)) * q;
    H += (m / (2 * S)) * HQ - (m * m / (4 * S * S * S)) * q * q.transpose();
    // Constraint curvature with multipliers lambda_i = G_i . grad c / |grad c|^2, and
    // reduction to tangent-plane coordinates.
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(3 * n, 2 * n);
    for (int i = 1; i < m; ++i) {  // fixed ends keep zero columns
      const Eigen::Vector3d gc = k.grad(v[i]);
      const double lambda = G.segment<3>(3 * i).dot(gc) / gc.squaredNorm();
      H.block<3, 3>(3 * i, 3 * i) -= lambda * k.hess(v[i]);
      const Eigen::Vector3d nrm = gc.normalized(), a = nrm.unitOrthogonal();
      T.block<3, 1>(3 * i, 2 * i) = a;
      T.block<3, 1>(3 * i, 2 * i + 1) = nrm.cross(a);
    }
    const Eigen::VectorXd g = T.transpose() * G;
    Eigen::MatrixXd Hr = T.transpose() * H * T;
    for (int j : {0, 1, 2 * m, 2 * m + 1}) Hr(j, j) = 1;  // fixed ends: decoupled, zero gradient
    if (g.lpNorm<Eigen::Infinity>() < 1e-15) break;
    double mu = 0;
    const double hscale = Hr.diagonal().cwiseAbs().maxCoeff();
    std::vector<Eigen::Vector3d> trial(static_cast<std::size_t>(n));
    double Ft = F;
    bool improved = false;
    for (int attempt = 0; attempt < 12 && !improved; ++attempt) {
      const Eigen::VectorXd step =
          -(Hr + mu * Eigen::MatrixXd::Identity(2 * n, 2 * n)).ldlt().solve(g);
      double alpha = 1;
      for (int bt = 0; bt < 20 && g.dot(step) < 0; ++bt) {
        for (int i = 0; i < n; ++i)
          trial[i] = projectOnto(k, v[i] + alpha * T.block(3 * i, 0, 3, 2 * n) * step);
        Ft = discreteLength(trial);
        if (Ft <= F) {
          improved = true;
          break;
        }
        alpha *= 0.5;
      }
      mu = mu == 0 ? 1e-6 * hscale : 10 * mu;
    }
    if (!improved) break;
    v = trial;
    const double dF = F - Ft;
    F = Ft;
    if (dF < 1e-16 * F) break;
  }
  return F;
}

}  // namespace sinew::wrapping::testing
