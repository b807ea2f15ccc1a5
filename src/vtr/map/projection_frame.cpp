#include "vtr/map/projection_frame.hpp"

#include <algorithm>
#include <cmath>

#include "vtr/geometry/rotations.hpp"

namespace vtr::map {

using geometry::Mat3;
using geometry::Transform;
using geometry::Vec3;

ProjectionAngles projectionAngles(const Vec3& n_m, const Mat3& C_m_v0) {
  const Vec3 n = n_m.normalized();
  ProjectionAngles a;
  a.beta = std::asin(std::clamp(-n.x(), -1.0, 1.0));
  a.gamma = std::atan2(std::cos(a.beta) * n.y(), std::cos(a.beta) * n.z());
  // x axis of v_0 in the frame rotated by gamma and beta only: w = (C1 C2)^T x_v0.
  // C3(alpha)^T w has y component sin(alpha) w1 + cos(alpha) w2; it is 0 with
  // x component > 0 for alpha = atan2(-w2, w1).
  const Vec3 w = (geometry::rotX(a.gamma) * geometry::rotY(a.beta)).transpose() * C_m_v0.col(0);
  a.alpha = std::hypot(w.x(), w.y()) > 1e-12 ? std::atan2(-w.y(), w.x()) : 0.0;
  return a;
}

Mat3 projectionRotation(const ProjectionAngles& a) {
  return geometry::rotX(a.gamma) * geometry::rotY(a.beta) * geometry::rotZ(a.alpha);
}

Transform projectionFrame(const Vec3& n_m, const Transform& T_m_v0) {
  const Mat3 C_m_p = projectionRotation(projectionAngles(n_m, T_m_v0.linear()));
  return geometry::makeTransform(C_m_p, T_m_v0.translation());
}

Transform toProjectionFrame(const Transform& T_m_p, const Transform& T_m_v) {
  const Mat3 C_p_m = T_m_p.linear().transpose();
  return geometry::makeTransform(C_p_m * T_m_v.linear(),
                                 C_p_m * (T_m_v.translation() - T_m_p.translation()));
}

geometry::Pose2D toPose2(const Transform& T_p_v) {
  return {T_p_v.translation().x(), T_p_v.translation().y(),
          geometry::toYawPitchRoll(T_p_v.linear()).yaw};
}

geometry::Pose2D projectTo2d(const Transform& T_m_p, const Transform& T_m_v) {
  return toPose2(toProjectionFrame(T_m_p, T_m_v));
}

}  // namespace vtr::map
