#include "ros_geometry.hpp"

#include <Eigen/Geometry>

namespace vtr::ros_edge {
namespace {

Eigen::Quaterniond quaternionOf(const geometry::Transform& T) {
  return Eigen::Quaterniond(T.rotation()).normalized();
}

geometry::Transform make(const Eigen::Quaterniond& q, const geometry::Vec3& t) {
  return geometry::makeTransform(q.normalized().toRotationMatrix(), t);
}

}  // namespace

geometry_msgs::Pose poseMsg(const geometry::Transform& T) {
  geometry_msgs::Pose p;
  const Eigen::Quaterniond q = quaternionOf(T);
  p.position.x = T.translation().x();
  p.position.y = T.translation().y();
  p.position.z = T.translation().z();
  p.orientation.w = q.w();
  p.orientation.x = q.x();
  p.orientation.y = q.y();
  p.orientation.z = q.z();
  return p;
}

geometry_msgs::TransformStamped transformMsg(const geometry::Transform& T, double stamp,
                                             const std::string& parent, const std::string& child) {
  geometry_msgs::TransformStamped m;
  m.header.stamp.fromSec(stamp);
  m.header.frame_id = parent;
  m.child_frame_id = child;
  const Eigen::Quaterniond q = quaternionOf(T);
  m.transform.translation.x = T.translation().x();
  m.transform.translation.y = T.translation().y();
  m.transform.translation.z = T.translation().z();
  m.transform.rotation.w = q.w();
  m.transform.rotation.x = q.x();
  m.transform.rotation.y = q.y();
  m.transform.rotation.z = q.z();
  return m;
}

geometry::Transform transformOf(const geometry_msgs::Transform& m) {
  return make({m.rotation.w, m.rotation.x, m.rotation.y, m.rotation.z},
              {m.translation.x, m.translation.y, m.translation.z});
}

geometry::Transform transformOf(const geometry_msgs::Pose& m) {
  return make({m.orientation.w, m.orientation.x, m.orientation.y, m.orientation.z},
              {m.position.x, m.position.y, m.position.z});
}

}  // namespace vtr::ros_edge
