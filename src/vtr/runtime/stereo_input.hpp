#pragma once
// One timestamped stereo pair as a frame source hands it to the runtime (runtime.hpp).
//
// The images are cv::Mat headers: pushing shares the pixel buffers, it does not copy them, so
// a source must hand over buffers it will not write into again (a new cv::Mat per frame, or
// a clone). Ground truth, when the source knows it (the simulator, a recording with ground
// truth), rides along for observers that measure errors; navigation never reads it.
#include <cstddef>
#include <opencv2/core.hpp>
#include <optional>

#include "vtr/camera/stereo_pair.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::runtime {

struct GroundTruth {
  geometry::Transform T_w_v = geometry::Transform::Identity();  ///< true vehicle pose
  geometry::Transform T_w_c = geometry::Transform::Identity();  ///< true left camera pose
  /// Simulator only: the rover's contacts with objects so far (sim::Simulator::collisions) ...
  std::size_t collisions = 0;
  /// ... and the closest its body came to an object put on the route for this pass since
  /// the last frame (m; none: no such object stands).
  std::optional<double> obstacle_clearance_m;
  /// ... and how far it is past the far edge of the one it passed last (m along the route;
  /// none before it).
  std::optional<double> past_obstacle_m;
};

struct StereoInput {
  camera::StereoPair pair;  ///< rectified, 8-bit grayscale, the rig's size; stamps increasing
  std::optional<GroundTruth> truth;
  double source_ms = 0.0;  ///< time the source took to produce the frame (for cost figures)
};

}  // namespace vtr::runtime
