#pragma once
// A stereo recording in a ROS 1 bag read as an io::StereoDataset (`vtr odometry|teach|repeat
// --bag FILE.bag --left TOPIC --right TOPIC`, docs/ros.md "rosbag input").
//
//   images   two sensor_msgs/Image topics, paired by header stamp (stamp_pairing.hpp: mutual
//            nearest within sync_tolerance), in stamp order; mono8 as it is, colour and
//            16-bit converted to 8-bit gray (bag_image.hpp)
//   rig      from the camera_info topics (beside the image topics unless named), or from a
//            rig file (then camera_info is not needed; a `raw` rig rectifies the images)
//   T_v_c    the rig file's, else /tf_static base_link -> the camera's frame, else none
//   truth    optional: a nav_msgs/Odometry or geometry_msgs/PoseStamped topic of the vehicle
//            (base_link) in a fixed world frame, interpolated at the image stamps,
//            T_w_c = T_w_v T_v_c
//
// Opening indexes the bag once (stamps, sizes and encodings of every image, read without
// copying the pixels) and checks it; load(i) reads one pair. Every problem is an
// io::DatasetError that names the bag file and the topics, listing the topics the bag has
// when one is missing.
#include <filesystem>
#include <memory>
#include <string>

#include "vtr/io/stereo_dataset.hpp"

namespace vtr::rosbag_io {

struct BagDatasetOptions {
  std::filesystem::path file;
  std::string left, right;            ///< image topics
  std::string left_info, right_info;  ///< camera_info topics; empty: beside the image topics
  std::string truth;                  ///< vehicle pose topic; empty: no ground truth
  double sync_tolerance = 0.005;      ///< s: largest left/right stamp difference of a pair
  std::filesystem::path rig;          ///< rig file instead of camera_info; empty: camera_info
};

/// Ground truth further than this from a truth sample (s) is none (io/pose_interpolation.hpp).
inline constexpr double kMaxTruthGap = 0.25;

/// Opens and indexes the bag; throws io::DatasetError (std::invalid_argument for options
/// that make no sense: empty topics, a tolerance that is not > 0).
std::unique_ptr<io::StereoDataset> openBagDataset(const BagDatasetOptions& options);

}  // namespace vtr::rosbag_io
