#pragma once
// Least-squares rigid alignment of two point sets (Umeyama 1991 / Horn 1987,
// without scale): the T_a_b minimising sum |p_a_i - T_a_b * p_b_i|^2, and the
// absolute trajectory error (ATE) RMSE that remains after it.
#include <vector>

#include "vtr/geometry/se3.hpp"

namespace vtr::eval {

/// The rigid transform T_a_b mapping points_b onto points_a (same count, >= 3
/// non-collinear points for a unique answer; collinear points give one of the
/// equally good rotations). Throws std::invalid_argument on size mismatch or < 2 points.
geometry::Transform alignRigid(const std::vector<geometry::Vec3>& points_a,
                               const std::vector<geometry::Vec3>& points_b);

/// RMS of |p_a_i - T_a_b * p_b_i|.
double alignedRmse(const std::vector<geometry::Vec3>& points_a,
                   const std::vector<geometry::Vec3>& points_b, const geometry::Transform& T_a_b);

}  // namespace vtr::eval
