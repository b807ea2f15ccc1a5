#pragma once
// One timestamped stereo pair: what every frame source makes (a dataset reader, the
// simulator's renderer, later a ROS image callback) and what the runtime takes, the same
// type all the way, so nothing is copied field by field on the way.
//
// The images are cv::Mat headers: handing a pair on shares its pixel buffers. A source
// whose buffers belong to something else (a ROS message, a driver's ring buffer) wraps them
// without a copy and puts their owner in `owner`, which keeps them alive as long as any
// copy of the pair lives.
#include <memory>
#include <opencv2/core.hpp>

namespace vtr::camera {

struct StereoPair {
  cv::Mat left, right;                ///< rectified, CV_8UC1, the rig's size
  double stamp = 0.0;                 ///< seconds; a source's stamps increase strictly
  std::shared_ptr<const void> owner;  ///< keeps borrowed pixel buffers alive; may be null
};

}  // namespace vtr::camera
