// Banded linear solve for the NGV Newton step (Scholz2015 Sec. 6 used LAPACK DGBSV;
// we use an equivalent inlined banded LU and keep dgbsv for cross-checks).
#include <sinew/wrapping/ngv.hpp>

#include <algorithm>
#include <cmath>
#include <utility>

extern "C" void dgbsv_(const int* n, const int* kl, const int* ku, const int* nrhs, double* ab,
                       const int* ldab, int* ipiv, double* b, const int* ldb, int* info);

namespace sinew::wrapping::ngv {

void BandMatrix::resize(int n, int kl, int ku) {
  n_ = n;
  kl_ = kl;
  ku_ = ku;
  ldab_ = 2 * kl + ku + 1;
  const std::size_t need = std::size_t(ldab_) * std::size_t(std::max(n, 1));
  if (ab_.size() < need) ab_.resize(need);
  if (ipiv_.size() < std::size_t(std::max(n, 1))) ipiv_.resize(std::size_t(std::max(n, 1)));
}

void BandMatrix::setZero() {
  std::fill(ab_.begin(), ab_.begin() + std::ptrdiff_t(ldab_) * n_, 0.0);
}

Eigen::MatrixXd BandMatrix::toDense() const {
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n_, n_);
  for (int j = 0; j < n_; ++j)
    for (int i = std::max(0, j - ku_); i <= std::min(n_ - 1, j + kl_); ++i) A(i, j) = at(i, j);
  return A;
}

bool BandMatrix::solveInPlaceLapack(double* rhs) {
  if (n_ == 0) return true;
  const int nrhs = 1;
  int info = 0;
  dgbsv_(&n_, &kl_, &ku_, &nrhs, ab_.data(), &ldab_, ipiv_.data(), rhs, &n_, &info);
  return info == 0;
}

// Banded LU with partial pivoting in the dgbsv layout (the algorithm of LAPACK's
// unblocked dgbtf2 + dgbtrs), written out so the tiny inner loops are inlined:
// for bandwidths 5/3 this is several times faster than the BLAS-2 calls.
bool BandMatrix::solveInPlace(double* b) {
  const int n = n_, kl = kl_, kv = kl_ + ku_;
  const std::size_t ld = std::size_t(ldab_);
  double* ab = ab_.data();
  auto A = [&](int i, int j) -> double& { return ab[std::size_t(kv + i - j) + std::size_t(j) * ld]; };
  int ju = 0;
  for (int j = 0; j < n; ++j) {
    const int km = std::min(kl, n - 1 - j);
    int jp = 0;
    double amax = std::abs(A(j, j));
    for (int r = 1; r <= km; ++r) {
      const double v = std::abs(A(j + r, j));
      if (v > amax) {
        amax = v;
        jp = r;
      }
    }
    ipiv_[std::size_t(j)] = j + jp;
    if (!(amax > 0)) return false;  // singular (or NaN)
    ju = std::max(ju, std::min(j + ku_ + jp, n - 1));
    if (jp != 0)
      for (int c = j; c <= ju; ++c) std::swap(A(j, c), A(j + jp, c));
    const double inv = 1.0 / A(j, j);
    for (int r = 1; r <= km; ++r) A(j + r, j) *= inv;
    for (int c = j + 1; c <= ju; ++c) {
      const double f = A(j, c);
      if (f != 0)
        for (int r = 1; r <= km; ++r) A(j + r, c) -= A(j + r, j) * f;
    }
  }
  // Forward substitution with the row interchanges (L has unit diagonal).
  for (int j = 0; j < n; ++j) {
    const int km = std::min(kl, n - 1 - j);
    const int l = ipiv_[std::size_t(j)];
    if (l != j) std::swap(b[l], b[j]);
    const double bj = b[j];
    if (bj != 0)
      for (int r = 1; r <= km; ++r) b[j + r] -= A(j + r, j) * bj;
  }
  // Back substitution with U (upper bandwidth kl + ku).
  for (int j = n - 1; j >= 0; --j) {
    b[j] /= A(j, j);
    const double bj = b[j];
    for (int i = std::max(0, j - kv); i < j; ++i) b[i] -= A(i, j) * bj;
  }
  return true;
}

}  // namespace sinew::wrapping::ngv
