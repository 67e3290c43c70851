// The smoothed obstacle-set method (Chen2025 §II-B, Fig. 1 right) and its
// non-smooth form (Fig. 1 middle, Smoothing::smooth = false), templated on the
// scalar so that ceres::Jet gives exact parameter derivatives (Eqs. 2-4 by
// forward-mode chain rule).
//
// Single cylinder in its frame c (axis z, radius R), anchors P, S:
//   Step 1.5, Eqs. (5)-(8): P~_xy = P'_xy + (P_xy - P'_xy) f(d_P),
//                           P'_xy = R P_xy / |P_xy|,  d_P = x_P^2 + y_P^2 - R^2.
//   Step 2, tangent points for a counter-clockwise wrap about +z (our derivation;
//   S11/S13 of the supplement are not in our transcription), tau = sqrt(rho^2 - R^2):
//       Q_xy = R/rho_P^2 (R P~_xy + tau_P J P~_xy),  T_xy = R/rho_S^2 (R S~_xy - tau_S J S~_xy),
//       J (x, y) = (-y, x); theta = atan2(Q x T, Q . T) (Eq. 15 when smooth);
//       z by the unrolled straight line: z_Q = z_P + dz tau_P / (tau_P + R theta + tau_S), etc.
//   Step 3, Eq. (9): s = x_Q y_T - x_T y_Q; Eq. (12): Q~ = S~ + (Q - S~) f(s),
//       T~ = P~ + (T - P~) f(s).
// Generalized moment arm, Eq. (13) (virtual work, r = -dL/dq):
//   r = (w_P~ - w_Q~)^T e(P~ -> Q~) + (w_T~ - w_S~)^T e(T~ -> S~),
// with w the partial velocity of each point fixed on its body (Q~, T~ on the
// cylinder's body). A path's moment arm is the sum over its segments (Eq. 3).
// Double cylinder: the two single-cylinder wraps are iterated to their common
// fixed point (cylinder 1 from P~ towards Q~2, cylinder 2 from T~1 to S~); the
// Jet derivatives converge with the values. The sweep is a contraction when the
// cylinders are apart (arm26: shoulder and elbow); where it is not (overlapping
// cylinders at far-off trial points) the value is that of the capped sweep.
#pragma once

#include <sinew/calibration/chain.hpp>
#include <sinew/calibration/path_structure.hpp>
#include <sinew/calibration/soft.hpp>

#include <cmath>

namespace sinew::calibration {

namespace detail {

template <class T>
struct CylinderWrap {
  V3<T> P, S;   ///< pushed anchors P~, S~ (Eq. 7), frame c
  V3<T> Q, Tp;  ///< switched wrapping points Q~, T~ (Eq. 12), frame c
  T arc;        ///< geodesic length times the switch [m]
  T weight;     ///< f(s)
};

// Step 1.5 (Eqs. 5-8) for one anchor. Returns P~ and h = |P~_xy|^2 - R^2 formed as
// (rho - R) f (rho~ + R) with rho~ = R + (rho - R) f = |P~_xy|: no cancellation
// when P~ sits on the surface, so the tangent length sqrt(h) keeps full accuracy.
template <class T>
V3<T> pushOut(const V3<T>& X, const T& R, const Smoothing& sm, T& h) {
  using std::sqrt;
  const Eigen::Matrix<T, 2, 1> xy = X.template head<2>();
  const T rho = sqrt(xy.squaredNorm() + T(1e-30));                    // |P_xy| (guarded at the axis)
  const T f = stepOf<T>(xy.squaredNorm() - R * R, sm);                  // Eqs. (7), (8): d_P
  const T rho_t = R + (rho - R) * f;                                    // |P~_xy| of Eq. (7) with Eq. (5)
  h = (rho - R) * f * (rho_t + R);
  V3<T> out;
  out.template head<2>() = (rho_t / rho) * xy;                          // = P'_xy + (P_xy - P'_xy) f
  out[2] = X[2];
  return out;
}

template <class T>
CylinderWrap<T> wrapCylinder(const V3<T>& P_c, const V3<T>& S_c, const T& R, const Smoothing& sm) {
  using std::sqrt;
  CylinderWrap<T> W;
  T hp, hs;
  W.P = pushOut<T>(P_c, R, sm, hp);
  W.S = pushOut<T>(S_c, R, sm, hs);
  const Eigen::Matrix<T, 2, 1> p = W.P.template head<2>(), s2 = W.S.template head<2>();
  const Eigen::Matrix<T, 2, 1> Jp(-p[1], p[0]), Js(-s2[1], s2[0]);
  const T rp2 = hp + R * R, rs2 = hs + R * R;
  const T tp = tangentSqrt<T>(hp, sm), ts = tangentSqrt<T>(hs, sm);
  const Eigen::Matrix<T, 2, 1> q = (R / rp2) * (R * p + tp * Jp);
  const Eigen::Matrix<T, 2, 1> t = (R / rs2) * (R * s2 - ts * Js);
  const T s = q[0] * t[1] - t[0] * q[1];                                // Eq. (9)
  const T R2 = R * R;
  const T theta = atan2Of<T>(s / R2, q.dot(t) / R2, sm);                 // Eq. (15)
  // Unrolled arc in the xy projection. Smooth: |theta| as sqrt(theta^2 + eps^2),
  // which equals theta on valid wraps (s > 0, 0 < theta < pi) to eps^2 / (2 theta),
  // keeps z_Q, z_T continuous where atan2 jumps (theta = +-pi, s = 0, f(s) = 1/2)
  // and keeps the unrolled length positive on the switched-off branch (s < 0).
  constexpr double kArcEps = 1e-6;  // [rad]
  const T theta_a = sm.smooth ? T(sqrt(theta * theta + T(kArcEps * kArcEps))) : theta;
  const T arc_xy = R * theta_a;
  T total = tp + arc_xy + ts;
  if (!sm.smooth && !(total > T(1e-12))) total = T(1e-12);
  const T dz = W.S[2] - W.P[2];
  const T zq = W.P[2] + dz * tp / total;
  const T zt = W.P[2] + dz * (tp + arc_xy) / total;
  W.weight = stepOf<T>(s, sm);                                         // Eq. (12) switch
  const V3<T> Q(q[0], q[1], zq), Tt(t[0], t[1], zt);
  W.Q = W.S + (Q - W.S) * W.weight;                                     // Eq. (12)
  W.Tp = W.P + (Tt - W.P) * W.weight;
  const Eigen::Matrix<T, 2, 1> arc2(arc_xy, zt - zq);
  W.arc = W.weight * normOf<T, 2>(arc2, sm);
  return W;
}

/// Cylinder frame c in G: R_GC = R_GB Rx(alpha) Ry(beta), origin R_GB c + p_GB.
template <class T>
void cylinderFrame(const ChainPose& pose, const CylinderDef& cd, const T* p, M3<T>& R_GC, V3<T>& o_GC) {
  using std::cos;
  using std::sin;
  const T a = p[cd.param + 4], b = p[cd.param + 5];
  M3<T> Rx, Ry;
  Rx << T(1), T(0), T(0), T(0), cos(a), -sin(a), T(0), sin(a), cos(a);
  Ry << cos(b), T(0), sin(b), T(0), T(1), T(0), -sin(b), T(0), cos(b);
  const M3<T> R_GB = pose.R_GB[cd.body].template cast<T>();
  R_GC = R_GB * Rx * Ry;
  const V3<T> c(p[cd.param + 1] * T(1e-3), p[cd.param + 2] * T(1e-3), p[cd.param + 3] * T(1e-3));
  o_GC = R_GB * c + pose.p_GB[cd.body].template cast<T>();
}

}  // namespace detail

/// Moment arms r (size mp.coordinates.size(), [m]) and length [m] of one muscle
/// path at one configuration, for parameters p (optimizer units, MusclePath).
template <class T>
void evalPath(const MusclePath& mp, const Chain& chain, const ChainPose& pose, const T* p, const Smoothing& sm, T* r,
              T* length) {
  const size_t nc = mp.coordinates.size();
  for (size_t k = 0; k < nc; ++k) r[k] = T(0);
  T L(0);
  // One straight piece A -> B of Eq. (13): r += (w_A - w_B)^T e_AB.
  auto piece = [&](int bA, const V3<T>& A, int bB, const V3<T>& B) {
    const V3<T> d = B - A;
    const T len = normOf<T, 3>(d, sm);
    L += len;
    const V3<T> e = d / (len + T(1e-15));
    for (size_t k = 0; k < nc; ++k) {
      const int c = mp.coordinates[k];
      r[k] += (chain.partialVelocity<T>(pose, bA, A, c) - chain.partialVelocity<T>(pose, bB, B, c)).dot(e);
    }
  };
  auto anchorG = [&](const AnchorDef& a) -> V3<T> {
    const V3<T> u(p[a.param] * T(1e-3), p[a.param + 1] * T(1e-3), p[a.param + 2] * T(1e-3));
    return pose.R_GB[a.body].template cast<T>() * u + pose.p_GB[a.body].template cast<T>();
  };
  for (const auto& sd : mp.segments) {
    const AnchorDef& A = mp.anchors[sd.anchor_a];
    const AnchorDef& B = mp.anchors[sd.anchor_b];
    const V3<T> P = anchorG(A), S = anchorG(B);
    if (sd.cylinders.empty()) {
      piece(A.body, P, B.body, S);  // Eq. (10)
      continue;
    }
    const CylinderDef& c1 = mp.cylinders[sd.cylinders[0]];
    M3<T> R1;
    V3<T> o1;
    detail::cylinderFrame<T>(pose, c1, p, R1, o1);
    const T rad1 = p[c1.param] * T(1e-3);
    if (sd.cylinders.size() == 1) {
      const auto W = detail::wrapCylinder<T>(R1.transpose() * (P - o1), R1.transpose() * (S - o1), rad1, sm);
      piece(A.body, R1 * W.P + o1, c1.body, R1 * W.Q + o1);   // Eq. (13), first term
      piece(c1.body, R1 * W.Tp + o1, B.body, R1 * W.S + o1);  // Eq. (13), second term
      L += W.arc;
      continue;
    }
    const CylinderDef& c2 = mp.cylinders[sd.cylinders[1]];
    M3<T> R2;
    V3<T> o2;
    detail::cylinderFrame<T>(pose, c2, p, R2, o2);
    const T rad2 = p[c2.param] * T(1e-3);
    // Fixed point of the two single-cylinder wraps (cylinder 1 aims at Q~2).
    V3<T> Y1 = S;
    detail::CylinderWrap<T> W1, W2;
    // Sweeps until Q~2 stops changing, then a fixed number more so that Jet
    // derivatives (which converge at the same linear rate) settle too; doubles and
    // Jets take the same sweeps (their values are computed identically).
    constexpr int kMaxSweeps = 60, kExtraSweeps = 12;
    constexpr double kSweepTol = 1e-14;  // [m]
    int extra = -1;
    for (int it = 0; it < kMaxSweeps; ++it) {
      W1 = detail::wrapCylinder<T>(R1.transpose() * (P - o1), R1.transpose() * (Y1 - o1), rad1, sm);
      const V3<T> X2 = R1 * W1.Tp + o1;
      W2 = detail::wrapCylinder<T>(R2.transpose() * (X2 - o2), R2.transpose() * (S - o2), rad2, sm);
      const V3<T> Ynew = R2 * W2.Q + o2;
      double change = 0;
      for (int i = 0; i < 3; ++i) change = std::max(change, std::abs(scalarOf(Ynew[i]) - scalarOf(Y1[i])));
      Y1 = Ynew;
      if (extra < 0 && change < kSweepTol) extra = kExtraSweeps;  // a few more sweeps settle the derivatives
      if (extra >= 0 && extra-- == 0) break;
    }
    piece(A.body, R1 * W1.P + o1, c1.body, R1 * W1.Q + o1);
    piece(c1.body, R1 * W1.Tp + o1, c2.body, Y1);
    piece(c2.body, R2 * W2.Tp + o2, B.body, R2 * W2.S + o2);
    L += W1.arc + W2.arc;
  }
  if (length) *length = L;
}

}  // namespace sinew::calibration
