// Boundary-trihedron derivatives with respect to the natural geodesic variations
// (Scholz2015 Sec. 3), and shooting one obstacle's geodesic into ground.
//
// Columns j = (ds_P, dbeta_P, dtheta, dl) of Eq. (17). With kn, tau the normal
// curvature and geodesic torsion along t, kn_perp the normal curvature along B:
//   at P   Eq. (23): d/ds      x = t,  N = -kn t - tau B,  B = tau N
//          Eq. (24): d/dbeta   x = B,  N = -tau t - kn_perp B,  B = kn_perp N
//                    (tau_perp = -tau, Eq. 25)
//          Eq. (41): d/dtheta  x = 0,  N = 0,  B = -t
//          d/dl = 0 (the length moves only Q)
//   at Q   Eq. (23) for d/ds (dQ/ds_P = 1, Eq. 22) and for d/dl (Eq. 52);
//          Eq. (40): d/dbeta   x = a B,  N = -a tau t - a kn_perp B,  B = -a' t + a kn_perp N
//          Eq. (51): d/dtheta  x = r B,  N = -r tau t - r kn_perp B,  B = -r' t + r kn_perp N
// Signs were confirmed by finite differences (tests/wrapping/ngv_jacobian_test.cpp).
#include <sinew/wrapping/ngv.hpp>

namespace sinew::wrapping::ngv {

void calcBoundaryDerivatives(const GeodesicEnds& e, BoundaryDerivatives& dP, BoundaryDerivatives& dQ) {
  {
    const Trihedron& K = e.P;
    const double kn = e.kn_P, tau = e.tau_P, knp = e.kn_perp_P;
    dP.x.col(0) = K.t;
    dP.x.col(1) = K.B;
    dP.x.col(2).setZero();
    dP.x.col(3).setZero();
    dP.N.col(0) = -kn * K.t - tau * K.B;
    dP.N.col(1) = -tau * K.t - knp * K.B;
    dP.N.col(2).setZero();
    dP.N.col(3).setZero();
    dP.B.col(0) = tau * K.N;
    dP.B.col(1) = knp * K.N;
    dP.B.col(2) = -K.t;
    dP.B.col(3).setZero();
  }
  {
    const Trihedron& K = e.Q;
    const double kn = e.kn_Q, tau = e.tau_Q, knp = e.kn_perp_Q;
    const Eigen::Vector3d dN_ds = -kn * K.t - tau * K.B;
    const Eigen::Vector3d dB_ds = tau * K.N;
    const Eigen::Vector3d dN_perp = -tau * K.t - knp * K.B;  // per unit binormal shift of Q
    dQ.x.col(0) = K.t;
    dQ.x.col(1) = e.a * K.B;
    dQ.x.col(2) = e.r * K.B;
    dQ.x.col(3) = K.t;
    dQ.N.col(0) = dN_ds;
    dQ.N.col(1) = e.a * dN_perp;
    dQ.N.col(2) = e.r * dN_perp;
    dQ.N.col(3) = dN_ds;
    dQ.B.col(0) = dB_ds;
    dQ.B.col(1) = -e.da * K.t + (e.a * knp) * K.N;
    dQ.B.col(2) = -e.dr * K.t + (e.r * knp) * K.N;
    dQ.B.col(3) = dB_ds;
  }
}

namespace {
void toGround(const Eigen::Matrix3d& R, const Eigen::Vector3d& p, Trihedron& K) {
  K.x = R * K.x + p;
  K.t = R * K.t;
  K.N = R * K.N;
  K.B = R * K.B;
}
}  // namespace

void evalGeodesic(const Obstacle& o, const GeodesicParams& g, GeodesicState& out) {
  o.surface->shoot(g, out.ends, nullptr);
  // The derivative formulas are linear in the trihedron vectors, so express the
  // trihedra in G first and evaluate the derivatives there directly.
  const Eigen::Matrix3d& R = o.X_GS.linear();
  const Eigen::Vector3d& p = o.X_GS.translation();
  out.P = out.ends.P;
  out.Q = out.ends.Q;
  toGround(R, p, out.P);
  toGround(R, p, out.Q);
  GeodesicEnds& e = out.ends;
  std::swap(e.P, out.P);  // e temporarily holds the G trihedra
  std::swap(e.Q, out.Q);
  calcBoundaryDerivatives(e, out.dP, out.dQ);
  std::swap(e.P, out.P);
  std::swap(e.Q, out.Q);
}

}  // namespace sinew::wrapping::ngv
