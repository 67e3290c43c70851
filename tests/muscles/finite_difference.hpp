// Shared finite-difference check for analytic derivatives (muscles and
// kinematics tests). Central differences; the check also fails when the
// perturbation did not change the function value, so it cannot pass vacuously.
#pragma once

#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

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

}  // namespace sinew::testing
