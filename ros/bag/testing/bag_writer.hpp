#pragma once
// Test helper: writes a stereo dataset (a simulator recording read with io::openDataset) into
// a ROS 1 bag as a stereo camera driver and a ground-truth publisher would, with the rosbag
// API: two sensor_msgs/Image topics, their camera_info, the camera mount on /tf_static
// (base_link -> cam_mount -> left_optical, two links to exercise the chain) and the
// vehicle's pose as nav_msgs/Odometry. Options break it in the ways the reader must refuse.
#include <cstddef>
#include <filesystem>
#include <string>

#include "vtr/io/stereo_dataset.hpp"

namespace vtr::rosbag_io::testing {

struct BagWriteOptions {
  std::string left = "/cam/left/image_rect", right = "/cam/right/image_rect";
  std::string encoding = "mono8";  ///< mono8, bgr8, rgb8, mono16, 32FC1
  bool camera_info = true;
  bool tf_static = true;
  std::string truth = "/ground_truth";  ///< nav_msgs/Odometry; empty: none
  double stamp_origin = 1.7e9;          ///< s added to the dataset's timestamps
  double right_delay = 0.0;             ///< s added to the right images' stamps
  int info_width = 0;                   ///< camera_info width (0: the rig's)
  std::size_t max_frames = 0;           ///< 0: all
};

/// Writes `data` to `bag`; returns the number of frames written.
std::size_t writeBag(const io::StereoDataset& data, const std::filesystem::path& bag,
                     const BagWriteOptions& o = {});

}  // namespace vtr::rosbag_io::testing
