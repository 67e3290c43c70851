// Path error and its banded Jacobian (Scholz2015 Secs. 2 and 4).
//
// Chain of m active geodesics. Straight segment k (k = 0..m) runs from A_k to B_k
// with A_0 = O, A_k = Q_{k-1}, B_k = P_k (k < m), B_m = I; e_k = (B_k - A_k) / l_k
// (Eqs. 57-58). Local path error of geodesic k (Eq. 14):
//   eps^k = [e_k . N_P, e_k . B_P, e_{k+1} . N_Q, e_{k+1} . B_Q].
// Segment derivatives (Eqs. 59-62): de/dB = (I - e e^T) dB / l, de/dA = -(I - e e^T) dA / l,
// so for any vector w:  w . de = (w - (w.e) e) . (dB - dA) / l.
#include <sinew/wrapping/ngv.hpp>

#include <algorithm>

namespace sinew::wrapping::ngv {

namespace {
struct Segment {
  Eigen::Vector3d e;
  double inv_l;
};

inline Segment makeSegment(const Eigen::Vector3d& A, const Eigen::Vector3d& B) {
  const Eigen::Vector3d d = B - A;
  const double l = std::max(d.norm(), 1e-12);
  return {d / l, 1.0 / l};
}

// Row vector (w - (w.e) e)^T / l: maps an end-point displacement to w . de.
inline Eigen::RowVector3d projRow(const Eigen::Vector3d& w, const Segment& s) {
  return ((w - w.dot(s.e) * s.e) * s.inv_l).transpose();
}
}  // namespace

void evalPathError(const Eigen::Vector3d& O_G, const Eigen::Vector3d& I_G,
                   const std::vector<GeodesicState>& geos, int m, Eigen::VectorXd& eps,
                   BandMatrix* J) {
  if (m == 0) return;
  if (J) J->setZero();
  Segment seg_in = makeSegment(O_G, geos[0].P.x);
  for (int k = 0; k < m; ++k) {
    const GeodesicState& g = geos[std::size_t(k)];
    const Eigen::Vector3d& B_next = (k + 1 < m) ? geos[std::size_t(k) + 1].P.x : I_G;
    const Segment seg_out = makeSegment(g.Q.x, B_next);
    const int r0 = 4 * k;
    // Eq. (14).
    eps[r0 + 0] = seg_in.e.dot(g.P.N);
    eps[r0 + 1] = seg_in.e.dot(g.P.B);
    eps[r0 + 2] = seg_out.e.dot(g.Q.N);
    eps[r0 + 3] = seg_out.e.dot(g.Q.B);
    if (!J) {
      seg_in = seg_out;
      continue;
    }
    const Eigen::RowVector3d pNP = projRow(g.P.N, seg_in), pBP = projRow(g.P.B, seg_in);
    const Eigen::RowVector3d pNQ = projRow(g.Q.N, seg_out), pBQ = projRow(g.Q.B, seg_out);
    // Eq. (54): local block d eps^k / d xi^k (Eq. 59 for e_k, Eq. 61 for e_{k+1}).
    const Eigen::Matrix<double, 1, 4> b0 = seg_in.e.transpose() * g.dP.N + pNP * g.dP.x;
    const Eigen::Matrix<double, 1, 4> b1 = seg_in.e.transpose() * g.dP.B + pBP * g.dP.x;
    const Eigen::Matrix<double, 1, 4> b2 = seg_out.e.transpose() * g.dQ.N - pNQ * g.dQ.x;
    const Eigen::Matrix<double, 1, 4> b3 = seg_out.e.transpose() * g.dQ.B - pBQ * g.dQ.x;
    for (int j = 0; j < 4; ++j) {
      J->at(r0 + 0, r0 + j) = b0[j];
      J->at(r0 + 1, r0 + j) = b1[j];
      J->at(r0 + 2, r0 + j) = b2[j];
      J->at(r0 + 3, r0 + j) = b3[j];
    }
    // Eq. (55): coupling to the previous geodesic through e_k (Eq. 60).
    if (k > 0) {
      const BoundaryDerivatives& dQp = geos[std::size_t(k) - 1].dQ;
      const Eigen::Matrix<double, 1, 4> c0 = -pNP * dQp.x, c1 = -pBP * dQp.x;
      for (int j = 0; j < 4; ++j) {
        J->at(r0 + 0, r0 - 4 + j) = c0[j];
        J->at(r0 + 1, r0 - 4 + j) = c1[j];
      }
    }
    // Eq. (56): coupling to the next geodesic through e_{k+1} (Eq. 62). Only
    // ds_P and dbeta_P move the next start point (Eq. 41: dx_P/dtheta = 0).
    if (k + 1 < m) {
      const BoundaryDerivatives& dPn = geos[std::size_t(k) + 1].dP;
      for (int j = 0; j < 2; ++j) {
        J->at(r0 + 2, r0 + 4 + j) = pNQ.dot(dPn.x.col(j).transpose());
        J->at(r0 + 3, r0 + 4 + j) = pBQ.dot(dPn.x.col(j).transpose());
      }
    }
    seg_in = seg_out;
  }
}

}  // namespace sinew::wrapping::ngv
