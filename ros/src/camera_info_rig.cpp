#include "camera_info_rig.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vtr::ros_edge {
namespace {

bool near(double a, double b) { return std::abs(a - b) <= 1e-3 * std::max(1.0, std::abs(a)); }

[[noreturn]] void refuse(const std::string& topics, const std::string& what) {
  throw std::invalid_argument("camera_info " + topics + ": " + what);
}

}  // namespace

camera::StereoRig rigFromCameraInfo(const sensor_msgs::CameraInfo& left,
                                    const sensor_msgs::CameraInfo& right,
                                    const std::string& topics) {
  if (left.P[0] == 0.0 || right.P[0] == 0.0)
    refuse(topics, "P is zero (the camera is not calibrated, or these are not rectified images)");
  if (left.width != right.width || left.height != right.height)
    refuse(topics, "left is " + std::to_string(left.width) + " x " + std::to_string(left.height) +
                       ", right " + std::to_string(right.width) + " x " +
                       std::to_string(right.height));
  if (!near(left.P[0], right.P[0]) || !near(left.P[5], right.P[5]) ||
      !near(left.P[2], right.P[2]) || !near(left.P[6], right.P[6])) {
    std::ostringstream s;
    s << "left and right rectified intrinsics differ (fx " << left.P[0] << " / " << right.P[0]
      << ", cx " << left.P[2] << " / " << right.P[2] << "): not a rectified pair";
    refuse(topics, s.str());
  }
  camera::StereoRig rig;
  rig.fx = left.P[0];
  rig.fy = left.P[5];
  rig.cx = left.P[2];
  rig.cy = left.P[6];
  rig.baseline = -right.P[3] / right.P[0];
  rig.width = static_cast<int>(left.width);
  rig.height = static_cast<int>(left.height);
  if (!(rig.baseline > 0.0))
    refuse(topics, "the right camera's P[3] = " + std::to_string(right.P[3]) +
                       " gives no positive baseline (P[3] must be -fx * baseline)");
  camera::validateOrThrow(rig, "camera_info " + topics);
  return rig;
}

}  // namespace vtr::ros_edge
