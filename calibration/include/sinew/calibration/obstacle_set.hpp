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
// fixed point (cylinder 1 from P~ towards Q~2, cylinder 2 from T~1 to S~); Jet
// derivatives of the fixed point by implicit differentiation (solveTwoCylinders). The sweep is a contraction when the
// cylinders are apart (arm26: shoulder and elbow); where it is not (overlapping
// cylinders at far-off trial points) the value is that of the capped sweep.
#pragma once

#include <sinew/calibration/chain.hpp>
#include <sinew/calibration/path_structure.hpp>
#include <sinew/calibration/soft.hpp>

#include <Eigen/LU>

#include <algorithm>
#include <cmath>
#include <vector>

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
  if (sm.inside_anchor_unwraps) {
    // Ours: OpenSim's rule (no wrap with an anchor inside). The wrap is switched
    // by f(s) f(d_P) f(d_S) (Eqs. 7-9) and the segment ends at the anchors as
    // given; Q, T still come from the pushed anchors, which equal the given ones
    // wherever f(d) is not ~0. Non-smooth (Heaviside steps): an anchor with
    // d <= 0 gives weight 0, i.e. Q~ = S, T~ = P, no arc (Eq. 12) exactly.
    W.weight = W.weight * stepOf<T>(P_c.template head<2>().squaredNorm() - R2, sm) *
               stepOf<T>(S_c.template head<2>().squaredNorm() - R2, sm);
    W.P = P_c;
    W.S = S_c;
  }
  const V3<T> Q(q[0], q[1], zq), Tt(t[0], t[1], zt);
  W.Q = W.S + (Q - W.S) * W.weight;                                     // Eq. (12)
  W.Tp = W.P + (Tt - W.P) * W.weight;
  const Eigen::Matrix<T, 2, 1> arc2(arc_xy, zt - zq);
  W.arc = W.weight * normOf<T, 2>(arc2, sm);
  return W;
}

/// Anchor a in G at parameters p (optimizer units: mm).
template <class T>
V3<T> anchorInG(const ChainPose& pose, const AnchorDef& a, const T* p) {
  const V3<T> u(p[a.param] * T(1e-3), p[a.param + 1] * T(1e-3), p[a.param + 2] * T(1e-3));
  return pose.R_GB[a.body].template cast<T>() * u + pose.p_GB[a.body].template cast<T>();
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


/// The two cylinders of a double-cylinder segment (frames in G) and its anchors.
template <class T>
struct TwoCylinders {
  M3<T> R1, R2;
  V3<T> o1, o2;
  T rad1, rad2;
  V3<T> P, S;  ///< segment anchors in G
};

/// One sweep of the double-cylinder fixed point: cylinder 1 from P towards Y
/// (the current Q~2), cylinder 2 from T~1 to S. Returns the new Q~2 in G.
template <class T>
V3<T> twoCylinderSweep(const TwoCylinders<T>& g, const V3<T>& Y, const Smoothing& sm, CylinderWrap<T>& W1,
                       CylinderWrap<T>& W2) {
  W1 = wrapCylinder<T>(g.R1.transpose() * (g.P - g.o1), g.R1.transpose() * (Y - g.o1), g.rad1, sm);
  const V3<T> X2 = g.R1 * W1.Tp + g.o1;
  W2 = wrapCylinder<T>(g.R2.transpose() * (X2 - g.o2), g.R2.transpose() * (g.S - g.o2), g.rad2, sm);
  return g.R2 * W2.Q + g.o2;
}

template <class T>
struct JetInfo {
  static constexpr bool is_jet = false;
};
template <int N>
struct JetInfo<ceres::Jet<double, N>> {
  static constexpr bool is_jet = true;
  static constexpr int size = N;
};

/// Value parts (derivatives dropped) cast to U.
template <class U, class T>
TwoCylinders<U> valueCast(const TwoCylinders<T>& g) {
  TwoCylinders<U> o;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      o.R1(i, j) = U(scalarOf(g.R1(i, j)));
      o.R2(i, j) = U(scalarOf(g.R2(i, j)));
    }
    o.o1[i] = U(scalarOf(g.o1[i]));
    o.o2[i] = U(scalarOf(g.o2[i]));
    o.P[i] = U(scalarOf(g.P[i]));
    o.S[i] = U(scalarOf(g.S[i]));
  }
  o.rad1 = U(scalarOf(g.rad1));
  o.rad2 = U(scalarOf(g.rad2));
  return o;
}

constexpr int kMaxSweeps = 60;       ///< cap of the fixed-point sweep
constexpr double kSweepTol = 1e-14;  ///< [m] change of Q~2 that ends it

/// Plain fixed-point sweeps from Y = S until Q~2 changes by < kSweepTol.
/// Returns true if converged; W1, W2 and Y are those of the last sweep.
template <class T>
bool sweepToFixedPoint(const TwoCylinders<T>& g, const Smoothing& sm, V3<T>& Y, CylinderWrap<T>& W1,
                       CylinderWrap<T>& W2, int extra_sweeps) {
  Y = g.S;
  int extra = -1;
  bool converged = false;
  for (int it = 0; it < kMaxSweeps; ++it) {
    const V3<T> Ynew = twoCylinderSweep<T>(g, Y, sm, W1, W2);
    double change = 0;
    for (int i = 0; i < 3; ++i) change = std::max(change, std::abs(scalarOf(Ynew[i]) - scalarOf(Y[i])));
    Y = Ynew;
    if (extra < 0 && change < kSweepTol) {
      converged = true;
      extra = extra_sweeps;
    }
    if (extra >= 0 && extra-- == 0) break;
  }
  return converged;
}

/// Newton's method on Y - G(Y) = 0 (doubles; dG/dY from a Jet<3> sweep) after
/// three plain sweeps from Y = S. Returns true if it converged (step and the
/// last plain sweep's change < kSweepTol); W1, W2, Y are those of a final plain
/// sweep at the converged point. The plain sweep converges linearly and can
/// need its 60-sweep cap; Newton takes a few steps.
inline bool newtonFixedPoint(const TwoCylinders<double>& g, const Smoothing& sm, V3<double>& Y,
                             CylinderWrap<double>& W1, CylinderWrap<double>& W2) {
  Y = g.S;
  for (int it = 0; it < 3; ++it) {
    const V3<double> Yn = twoCylinderSweep<double>(g, Y, sm, W1, W2);
    const double change = (Yn - Y).lpNorm<Eigen::Infinity>();
    Y = Yn;
    if (change < kSweepTol) return true;
  }
  using J3 = ceres::Jet<double, 3>;
  const TwoCylinders<J3> g3 = valueCast<J3>(g);
  constexpr int kMaxNewton = 12;
  for (int it = 0; it < kMaxNewton; ++it) {
    V3<J3> Y3;
    for (int i = 0; i < 3; ++i) Y3[i] = J3(Y[i], i);
    CylinderWrap<J3> a, b;
    const V3<J3> G3 = twoCylinderSweep<J3>(g3, Y3, sm, a, b);
    Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
    V3<double> F;
    for (int i = 0; i < 3; ++i) {
      A.row(i) -= G3[i].v.transpose();
      F[i] = G3[i].a - Y[i];
    }
    const V3<double> step = A.partialPivLu().solve(F);
    if (!step.allFinite()) return false;
    Y += step;
    if (step.lpNorm<Eigen::Infinity>() < kSweepTol) {
      const V3<double> Yn = twoCylinderSweep<double>(g, Y, sm, W1, W2);
      const bool ok = (Yn - Y).lpNorm<Eigen::Infinity>() < 10 * kSweepTol;
      Y = Yn;
      return ok;
    }
  }
  return false;
}

/// Q~2 at the double-cylinder fixed point Y = G(Y, p) and the two wraps there.
///
/// doubles: Newton (newtonFixedPoint), else sweeps until converged. Jets,
/// Smoothing::implicit_fixed_point (default): the value in doubles the same way, then the derivative by implicit differentiation of
/// the fixed point, dY/dp = (I - dG/dY)^-1 dG/dp (dG/dY from one Jet<3> sweep,
/// dG/dp from one Jet sweep with dY = 0), and one last Jet sweep seeded with
/// dY/dp for the wraps' derivatives: 2 Jet sweeps instead of (sweeps + 12).
/// Otherwise (or if the sweep did not converge) every sweep runs on Jets, with
/// 12 extra sweeps so that the derivatives settle (the earlier scheme, kept as
/// the reference of the tests and benchmarks).
template <class T>
V3<T> solveTwoCylinders(const TwoCylinders<T>& g, const Smoothing& sm, CylinderWrap<T>& W1, CylinderWrap<T>& W2) {
  V3<T> Y;
  if constexpr (!JetInfo<T>::is_jet) {
    if (!sm.implicit_fixed_point) {
      sweepToFixedPoint<T>(g, sm, Y, W1, W2, 12);
      return Y;
    }
    if (!newtonFixedPoint(g, sm, Y, W1, W2)) sweepToFixedPoint<T>(g, sm, Y, W1, W2, 0);
    return Y;
  } else {
    constexpr int N = JetInfo<T>::size;
    if (sm.implicit_fixed_point) {
      const TwoCylinders<double> gd = valueCast<double>(g);
      V3<double> Yd;
      CylinderWrap<double> w1, w2;
      if (newtonFixedPoint(gd, sm, Yd, w1, w2) || sweepToFixedPoint<double>(gd, sm, Yd, w1, w2, 0)) {
        using J3 = ceres::Jet<double, 3>;
        const TwoCylinders<J3> g3 = valueCast<J3>(g);
        V3<J3> Y3;
        for (int i = 0; i < 3; ++i) Y3[i] = J3(Yd[i], i);
        CylinderWrap<J3> a, b;
        const V3<J3> G3 = twoCylinderSweep<J3>(g3, Y3, sm, a, b);
        Eigen::Matrix3d A = Eigen::Matrix3d::Identity();
        for (int i = 0; i < 3; ++i) A.row(i) -= G3[i].v.transpose();  // I - dG/dY
        for (int i = 0; i < 3; ++i) Y[i] = T(Yd[i]);                   // dY = 0: G's own p-derivative
        const V3<T> Gp = twoCylinderSweep<T>(g, Y, sm, W1, W2);
        Eigen::Matrix<double, 3, N> dG;
        for (int i = 0; i < 3; ++i) dG.row(i) = Gp[i].v.transpose();
        const Eigen::Matrix<double, 3, N> dY = A.partialPivLu().solve(dG);
        for (int i = 0; i < 3; ++i) Y[i].v = dY.row(i).transpose();
        return twoCylinderSweep<T>(g, Y, sm, W1, W2);
      }
    }
    sweepToFixedPoint<T>(g, sm, Y, W1, W2, 12);
    return Y;
  }
}

}  // namespace detail

/// Moment arms r (size mp.coordinates.size(), [m]) and length [m] of one muscle
/// path at one configuration, for parameters p (optimizer units, MusclePath).
/// `wraps` (optional, size mp.cylinders.size()): each cylinder's wrap, in its frame.
template <class T>
void evalPath(const MusclePath& mp, const Chain& chain, const ChainPose& pose, const T* p, const Smoothing& sm, T* r,
              T* length, std::vector<detail::CylinderWrap<T>>* wraps = nullptr) {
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
  auto anchorG = [&](const AnchorDef& a) -> V3<T> { return detail::anchorInG<T>(pose, a, p); };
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
      if (wraps) (*wraps)[static_cast<size_t>(sd.cylinders[0])] = W;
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
    detail::CylinderWrap<T> W1, W2;
    const detail::TwoCylinders<T> g{R1, R2, o1, o2, rad1, rad2, P, S};
    const V3<T> Y1 = detail::solveTwoCylinders<T>(g, sm, W1, W2);
    if (wraps) {
      (*wraps)[static_cast<size_t>(sd.cylinders[0])] = W1;
      (*wraps)[static_cast<size_t>(sd.cylinders[1])] = W2;
    }
    piece(A.body, R1 * W1.P + o1, c1.body, R1 * W1.Q + o1);
    piece(c1.body, R1 * W1.Tp + o1, c2.body, Y1);
    piece(c2.body, R2 * W2.Tp + o2, B.body, R2 * W2.S + o2);
    L += W1.arc + W2.arc;
  }
  if (length) *length = L;
}

/// Number of anchor-clearance residuals per configuration: two anchors for
/// each cylinder of each wrapping segment (clearanceResiduals).
inline int clearanceCount(const MusclePath& mp) {
  int n = 0;
  for (const auto& sd : mp.segments) n += 2 * static_cast<int>(sd.cylinders.size());
  return n;
}

/// Ours, not Chen2025 (`sinew calibrate --inside-anchors keep-out`): residuals
/// out[i] = w max(0, R + c - rho) [mm] for each anchor of each cylinder of each
/// segment (clearanceCount of them), rho the anchor's distance from the
/// cylinder's axis [mm], c the clearance [mm]. They are zero on every model
/// whose anchors stay c outside its cylinders; added to Eq. (1) they keep the
/// fit off the pushed-anchor branch of Eqs. (5)-(7), which OpenSim's
/// WrapCylinder and the engine do not have (they skip such a wrap). One anchor
/// and one cylinder:
template <class T>
T clearanceResidual(const ChainPose& pose, const AnchorDef& a, const CylinderDef& cd, const T* p, double clearance_mm,
                    double weight) {
  using std::sqrt;
  M3<T> R_GC;
  V3<T> o_GC;
  detail::cylinderFrame<T>(pose, cd, p, R_GC, o_GC);
  const V3<T> x = R_GC.transpose() * (detail::anchorInG<T>(pose, a, p) - o_GC);
  const T rho = T(1e3) * sqrt(x.template head<2>().squaredNorm() + T(1e-30));  // [mm]
  const T gap = p[cd.param] + T(clearance_mm) - rho;
  return gap > T(0) ? T(weight) * gap : T(0);
}

/// The order of the clearance residuals: f(i, anchor, cylinder) for i = 0 ..
/// clearanceCount(mp) - 1, segment by segment, cylinder by cylinder, anchor_a
/// then anchor_b.
template <class F>
void forEachClearance(const MusclePath& mp, F&& f) {
  int i = 0;
  for (const auto& sd : mp.segments)
    for (int ci : sd.cylinders)
      for (int a : {sd.anchor_a, sd.anchor_b})
        f(i++, mp.anchors[static_cast<size_t>(a)], mp.cylinders[static_cast<size_t>(ci)]);
}

/// All clearanceCount(mp) residuals of one configuration (forEachClearance order).
template <class T>
void clearanceResiduals(const MusclePath& mp, const ChainPose& pose, const T* p, double clearance_mm, double weight,
                        T* out) {
  forEachClearance(mp, [&](int i, const AnchorDef& a, const CylinderDef& cd) {
    out[i] = clearanceResidual<T>(pose, a, cd, p, clearance_mm, weight);
  });
}

}  // namespace sinew::calibration
