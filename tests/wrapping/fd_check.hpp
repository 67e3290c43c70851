// The one shared finite-difference helper of the wrapping tests.
//
// expectMatchesFiniteDifference(analytic, f, h, tol): column j of `analytic` must
// equal the central difference (f(j, +h) - f(j, -h)) / (2h), where f(j, d) is the
// residual after perturbing input j by d. For every column whose analytic
// derivative is nonzero the perturbation must actually change the residual (so
// the check cannot pass vacuously); entries are compared with tolerance
// tol * (1 + |column|_inf).
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <functional>
#include <string>

namespace sinew::wrapping::testing {

using Residual = std::function<Eigen::VectorXd(int column, double delta)>;

inline Eigen::MatrixXd finiteDifference(const Residual& f, int cols, double h) {
  Eigen::MatrixXd fd;
  for (int j = 0; j < cols; ++j) {
    const Eigen::VectorXd fp = f(j, h), fm = f(j, -h);
    if (j == 0) fd.setZero(fp.size(), cols);
    fd.col(j) = (fp - fm) / (2 * h);
  }
  return fd;
}

inline void expectMatchesFiniteDifference(const Eigen::MatrixXd& analytic, const Residual& f, double h,
                                          double tol, const std::string& what) {
  const int cols = int(analytic.cols());
  int changed = 0, nonzero = 0;
  for (int j = 0; j < cols; ++j) {
    const Eigen::VectorXd fp = f(j, h), fm = f(j, -h);
    ASSERT_EQ(fp.size(), analytic.rows()) << what;
    const Eigen::VectorXd fd = (fp - fm) / (2 * h);
    const double scale = 1.0 + analytic.col(j).lpNorm<Eigen::Infinity>();
    if (analytic.col(j).lpNorm<Eigen::Infinity>() > 1e-8) {
      ++nonzero;
      EXPECT_GT((fp - fm).lpNorm<Eigen::Infinity>(), 0.0)
          << what << ": perturbing column " << j << " did not change the residual";
      if ((fp - fm).lpNorm<Eigen::Infinity>() > 0) ++changed;
    }
    for (int i = 0; i < analytic.rows(); ++i)
      EXPECT_NEAR(analytic(i, j), fd[i], tol * scale) << what << ": entry (" << i << ", " << j << ")";
  }
  EXPECT_GT(nonzero, 0) << what << ": analytic derivative is identically zero";
  EXPECT_EQ(changed, nonzero) << what;
}

}  // namespace sinew::wrapping::testing
