#include "vtr/sim/projection.hpp"

#include <algorithm>
#include <cmath>

namespace vtr::sim {

Eigen::Matrix4d clipFromCamera(const camera::StereoRig& rig, double near, double far) {
  const double w = rig.width;
  const double h = rig.height;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * rig.fx / w;
  P(0, 2) = (2.0 * rig.cx + 1.0) / w - 1.0;
  P(1, 1) = 2.0 * rig.fy / h;
  P(1, 2) = (2.0 * rig.cy + 1.0) / h - 1.0;
  P(2, 2) = (far + near) / (far - near);
  P(2, 3) = -2.0 * far * near / (far - near);
  P(3, 2) = 1.0;
  return P;
}

Eigen::Matrix4d clipFromWorld(const camera::StereoRig& rig, const geometry::Transform& T_w_c,
                              double near, double far) {
  return clipFromCamera(rig, near, far) * T_w_c.inverse().matrix();
}

bool sphereOutsideView(const camera::StereoRig& rig, const geometry::Transform& T_c_w,
                       const geometry::Vec3& c_w, double r, double far) {
  const geometry::Vec3 c = T_c_w * c_w;
  if (c.z() < -r || c.z() - r > far) return true;
  const double half_x = std::atan(std::max(rig.cx + 1, rig.width - rig.cx) / rig.fx);
  const double half_y = std::atan(std::max(rig.cy + 1, rig.height - rig.cy) / rig.fy);
  const double off_x = std::abs(c.x()) * std::cos(half_x) - c.z() * std::sin(half_x);
  const double off_y = std::abs(c.y()) * std::cos(half_y) - c.z() * std::sin(half_y);
  return off_x > r || off_y > r;
}

geometry::Transform rightCameraPose(const camera::StereoRig& rig,
                                    const geometry::Transform& T_w_c) {
  geometry::Transform T_l_r = geometry::Transform::Identity();
  T_l_r.translation() = geometry::Vec3(rig.baseline, 0.0, 0.0);
  return T_w_c * T_l_r;
}

}  // namespace vtr::sim
