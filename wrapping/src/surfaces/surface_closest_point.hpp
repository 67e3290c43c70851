// Private helper: closest point on an axis-aligned ellipse/ellipsoid (dimension 2 or 3).
#pragma once

#include <Eigen/Core>

namespace sinew::wrapping::detail {

/// Closest point to p on sum_i (y_i / r_i)^2 = 1, for dim 2 or 3 (only the first dim
/// entries are used). Solves sum_i (r_i p_i / (t + r_i^2))^2 = 1 for the largest root t
/// by monotone Newton from the left (Eberly's method); y_i = r_i^2 p_i / (t + r_i^2).
Eigen::Vector3d closestPointOnEllipsoid(const Eigen::Vector3d& radii, const Eigen::Vector3d& p,
                                        int dim);

}  // namespace sinew::wrapping::detail
