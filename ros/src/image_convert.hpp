#pragma once
// ROS images to the runtime's 8-bit gray pixels (camera::StereoPair): mono8 is wrapped
// without a copy (cv_bridge::toCvShare, the message kept alive as the pair's owner),
// bgr8/rgb8/bgra8/rgba8 are converted to gray, mono16/16UC1 scaled to 8 bit; any other
// encoding is refused with the reason, never a crash.
#include <sensor_msgs/Image.h>

#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <variant>

namespace vtr::ros_edge {

struct GrayImage {
  cv::Mat gray;                       ///< CV_8UC1
  std::shared_ptr<const void> owner;  ///< keeps borrowed pixels alive (null: own copy)
  bool copied = false;                ///< converted (not wrapped)
};

/// The image as 8-bit gray, or why it cannot be ("encoding 32FC1 is not supported ...").
std::variant<GrayImage, std::string> toGray(const sensor_msgs::ImageConstPtr& image);

/// "mono8, mono16, 16UC1, 8UC1, bgr8, rgb8, bgra8, rgba8".
const char* supportedEncodings();

}  // namespace vtr::ros_edge
