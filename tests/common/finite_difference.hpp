// The one finite-difference helper of the tests: every analytic derivative in
// Sinew is checked against central differences through these two functions.
//
// checkDerivative(f, x, analytic, h): scalar f(x); passes when
//   |analytic - (f(x+h) - f(x-h)) / 2h| <= abs_tol + rel_tol |fd|.
// expectMatchesFiniteDifference(analytic, f, h, tol): column j of `analytic`
//   must equal (f(j, +h) - f(j, -h)) / (2h), where f(j, d) is the residual after
//   perturbing input j by d; entries compared with tol (1 + |column|_inf).
// Both fail when the perturbation did not change the value, so they cannot
// pass vacuously.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Core>

#include <cmath>
#include <functional>
#include <sstream>
#include <string>

namespace sinew::testing {

/// Compares `analytic` with (f(x+h) − f(x−h)) / 2h. Passes when
/// |analytic − fd| <= abs_tol + rel_tol·|fd|. Fails if f(x+h) == f(x−h) to within
/// 1e3 ulp of |f(x)| (the perturbation changed nothing).
template <class F>
::testing::AssertionResult checkDerivative(F&& f, double x, double analytic, double h,
                                           double rel_tol = 1e-6, double abs_tol = 1e-9) {
  const double fp = f(x + h), fm = f(x - h), f0 = f(x);
  const double change = std::abs(fp - fm);
  const double noise = 1e3 * 2.220446049250313e-16 * std::max(1.0, std::abs(f0));
  std::ostringstream where;
  where << "at x = " << x << " (h = " << h << "): ";
  if (!(change > noise))
    return ::testing::AssertionFailure()
           << where.str() << "perturbation did not change the value (f = " << f0 << ")";
  const double fd = (fp - fm) / (2 * h);
  const double err = std::abs(analytic - fd);
  if (!(err <= abs_tol + rel_tol * std::abs(fd)))
    return ::testing::AssertionFailure() << where.str() << "analytic " << analytic
                                         << " vs finite difference " << fd << " (error " << err
                                         << ")";
  return ::testing::AssertionSuccess();
}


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

}  // namespace sinew::testing

// The wrapping tests' own namespace sees the same helpers.
namespace sinew::wrapping::testing {
using sinew::testing::expectMatchesFiniteDifference;
using sinew::testing::finiteDifference;
using sinew::testing::Residual;
}  // namespace sinew::wrapping::testing
