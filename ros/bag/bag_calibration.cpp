#include "bag/bag_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "vtr/io/stereo_dataset.hpp"

namespace vtr::rosbag_io {
namespace {

bool close(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max(1.0, std::abs(a)); }

}  // namespace

camera::StereoRig rigFromCameraInfo(const msg::CameraInfo& left, const msg::CameraInfo& right,
                                    const std::string& where) {
  const auto& Pl = left.P;
  const auto& Pr = right.P;
  if (left.width != right.width || left.height != right.height)
    throw io::DatasetError(
        where + ": the cameras' images differ in size: " + std::to_string(left.width) + "x" +
        std::to_string(left.height) + " left, " + std::to_string(right.width) + "x" +
        std::to_string(right.height) + " right");
  if (!close(Pl[0], Pr[0]) || !close(Pl[5], Pr[5]) || !close(Pl[2], Pr[2]) || !close(Pl[6], Pr[6]))
    throw io::DatasetError(where +
                           ": not a rectified pair: the projection matrices P differ "
                           "in fx, fy, cx or cy (the images must be rectified)");
  if (Pl[3] != 0.0)
    throw io::DatasetError(where + ": the left camera's P[3] is " + std::to_string(Pl[3]) +
                           ", expected 0 (the left camera is the reference)");
  camera::StereoRig rig;
  rig.fx = Pl[0];
  rig.fy = Pl[5];
  rig.cx = Pl[2];
  rig.cy = Pl[6];
  rig.baseline = Pr[0] != 0.0 ? -Pr[3] / Pr[0] : 0.0;
  rig.width = int(left.width);
  rig.height = int(left.height);
  try {
    camera::validateOrThrow(rig, where);
  } catch (const std::invalid_argument& e) {
    throw io::DatasetError(e.what());
  }
  return rig;
}

std::string frameName(const std::string& frame_id) {
  return !frame_id.empty() && frame_id[0] == '/' ? frame_id.substr(1) : frame_id;
}

std::optional<geometry::Transform> chainTransform(const FrameTree& tree, const std::string& base,
                                                  const std::string& frame) {
  geometry::Transform T_parent_frame = geometry::Transform::Identity();
  std::set<std::string> seen;
  for (std::string at = frame; at != base;) {
    if (!seen.insert(at).second) return std::nullopt;  // a loop
    const auto link = tree.find(at);
    if (link == tree.end()) return std::nullopt;
    T_parent_frame = link->second.T_parent_child * T_parent_frame;
    at = link->second.parent;
  }
  return T_parent_frame;
}

geometry::Transform T_cam_rect(const msg::CameraInfo& info) {
  geometry::Mat3 R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = info.R[std::size_t(3 * r + c)];
  if (R.isZero()) return geometry::Transform::Identity();
  return geometry::makeTransform(R.transpose(), geometry::Vec3::Zero());
}

}  // namespace vtr::rosbag_io
