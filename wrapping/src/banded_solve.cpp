// Banded linear solve for the NGV Newton step (Scholz2015 Sec. 6: LAPACK DGBSV).
#include <sinew/wrapping/ngv.hpp>

#include <algorithm>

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

bool BandMatrix::solveInPlace(double* rhs) {
  if (n_ == 0) return true;
  const int nrhs = 1;
  int info = 0;
  dgbsv_(&n_, &kl_, &ku_, &nrhs, ab_.data(), &ldab_, ipiv_.data(), rhs, &n_, &info);
  return info == 0;
}

}  // namespace sinew::wrapping::ngv
