// NGV building blocks (Scholz2015 Secs. 3-4), exposed for tests and benchmarks.
// Users call solvePath (path.hpp); these are the pieces it is made of.
#pragma once

#include <sinew/wrapping/path.hpp>
#include <sinew/wrapping/surface.hpp>

#include <Eigen/Core>

#include <vector>

namespace sinew::wrapping::ngv {

/// Derivatives of a boundary point's x, N, B with respect to the natural geodesic
/// variations d xi = [ds_P, dbeta_P, dtheta, dl] (Scholz2015 Eq. 17): column j is
/// the derivative with respect to xi_j.
struct BoundaryDerivatives {
  Eigen::Matrix<double, 3, 4> x, N, B;
};

/// Scholz2015 Eqs. (23), (24), (40), (41), (51), (52): trihedron derivatives at P
/// and Q from the curvatures and Jacobi scalars of one shot geodesic. Same frame as e.
void calcBoundaryDerivatives(const GeodesicEnds& e, BoundaryDerivatives& dP, BoundaryDerivatives& dQ);

/// One active geodesic, everything expressed in G.
struct GeodesicState {
  GeodesicEnds ends;          ///< as shot, in S
  Trihedron P, Q;             ///< in G
  BoundaryDerivatives dP, dQ; ///< in G
};

/// Shoot g on obstacle o and express trihedra and derivatives in G.
void evalGeodesic(const Obstacle& o, const GeodesicParams& g, GeodesicState& out);

/// Band matrix in LAPACK dgbsv layout: n x n with kl lower and ku upper diagonals,
/// ldab = 2 kl + ku + 1 rows (the extra kl rows hold LU fill-in).
class BandMatrix {
 public:
  void resize(int n, int kl, int ku);  ///< allocates only when the capacity grows
  void setZero();
  int size() const { return n_; }
  int lower() const { return kl_; }
  int upper() const { return ku_; }
  /// Entry (i, j); requires -kl <= j - i ... i.e. i - kl <= j <= i + ku.
  double& at(int i, int j) { return ab_[std::size_t(kl_ + ku_ + i - j) + std::size_t(j) * ldab_]; }
  double at(int i, int j) const { return ab_[std::size_t(kl_ + ku_ + i - j) + std::size_t(j) * ldab_]; }
  bool inBand(int i, int j) const { return j >= i - kl_ && j <= i + ku_; }
  Eigen::MatrixXd toDense() const;
  /// Solve A x = rhs in place by banded LU with partial pivoting (the algorithm of
  /// LAPACK dgbtf2/dgbtrs, inlined). The matrix is overwritten by its factors.
  /// Returns false if A is singular.
  bool solveInPlace(double* rhs);
  /// The same through LAPACK dgbsv (reference; used by the tests).
  bool solveInPlaceLapack(double* rhs);

 private:
  int n_ = 0, kl_ = 0, ku_ = 0, ldab_ = 1;
  std::vector<double> ab_;
  std::vector<int> ipiv_;
};

/// Lower / upper bandwidth of the path-error Jacobian (Scholz2015 Sec. 4.1).
constexpr int kLowerBand = 5;
constexpr int kUpperBand = 3;

/// Path error (Scholz2015 Eqs. 14-16) of the chain O -> geos[0] -> ... -> I and, if
/// J != nullptr, its Jacobian with respect to the natural variations (Eqs. 53-62),
/// written into J (which must be sized 4m with kLowerBand/kUpperBand). eps must
/// have at least 4m entries; only the first 4m are written.
void evalPathError(const Eigen::Vector3d& O_G, const Eigen::Vector3d& I_G,
                   const std::vector<GeodesicState>& geos, int m, Eigen::VectorXd& eps,
                   BandMatrix* J);

}  // namespace sinew::wrapping::ngv
