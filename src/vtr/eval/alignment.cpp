#include "vtr/eval/alignment.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace vtr::eval {

geometry::Transform alignRigid(const std::vector<geometry::Vec3>& points_a,
                               const std::vector<geometry::Vec3>& points_b) {
  if (points_a.size() != points_b.size()) {
    throw std::invalid_argument("alignRigid: point sets differ in size");
  }
  if (points_a.size() < 2) throw std::invalid_argument("alignRigid: need at least 2 points");
  const auto n = static_cast<Eigen::Index>(points_a.size());
  Eigen::Matrix3Xd a(3, n), b(3, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    a.col(i) = points_a[static_cast<std::size_t>(i)];
    b.col(i) = points_b[static_cast<std::size_t>(i)];
  }
  geometry::Transform T_a_b;
  T_a_b.matrix() = Eigen::umeyama(b, a, false);
  return T_a_b;
}

double alignedRmse(const std::vector<geometry::Vec3>& points_a,
                   const std::vector<geometry::Vec3>& points_b, const geometry::Transform& T_a_b) {
  if (points_a.empty() || points_a.size() != points_b.size()) return 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < points_a.size(); ++i) {
    sum += (points_a[i] - T_a_b * points_b[i]).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(points_a.size()));
}

}  // namespace vtr::eval
