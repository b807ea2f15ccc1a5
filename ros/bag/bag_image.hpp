#pragma once
// sensor_msgs/Image in a bag to the 8-bit gray image vtr takes. Encodings: mono8 / 8UC1 as
// they are (copied into a cv::Mat of its own), bgr8 / rgb8 / bgra8 / rgba8 to
// gray (cv::cvtColor), mono16 / 16UC1 scaled to 8 bit (the high byte, value / 256, either byte
// order); any other encoding is refused, naming the topic and the encoding.
//
// ImageHead reads an Image message up to its pixels and skips them, so a bag can be
// indexed (stamps, sizes, encodings of every frame) without copying each image.
#include <ros/serialization.h>

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>

#include "bag/ros_messages.hpp"

namespace vtr::rosbag_io {

/// Everything of a sensor_msgs/Image but its pixels.
struct ImageHead {
  msg::Header header;
  std::uint32_t height = 0, width = 0;
  std::string encoding;
  std::uint8_t is_bigendian = 0;
  std::uint32_t step = 0;
  std::uint32_t data_size = 0;  ///< bytes of pixels in the message
};

/// The encodings toGray() takes, as a list for messages ("mono8, mono16, ...").
const char* supportedEncodings();
bool isSupportedEncoding(const std::string& encoding);

/// Empty when the head describes a complete image of a supported encoding, else what is
/// wrong ("encoding '32FC1' is not supported (...)", "step 10 < 3 x 640", ...).
std::string imageProblem(const ImageHead& head);

/// The image as CV_8UC1, owning its pixels. Throws
/// io::DatasetError "<where>: <problem>" when imageProblem() finds one.
cv::Mat toGray(const msg::Image& msg, const std::string& where);

}  // namespace vtr::rosbag_io

namespace ros {
namespace message_traits {
template <>
struct MD5Sum<vtr::rosbag_io::ImageHead> {
  static const char* value() { return MD5Sum<vtr::rosbag_io::msg::Image>::value(); }
  static const char* value(const vtr::rosbag_io::ImageHead&) { return value(); }
};
template <>
struct DataType<vtr::rosbag_io::ImageHead> {
  static const char* value() { return DataType<vtr::rosbag_io::msg::Image>::value(); }
  static const char* value(const vtr::rosbag_io::ImageHead&) { return value(); }
};
}  // namespace message_traits

namespace serialization {
template <>
struct Serializer<vtr::rosbag_io::ImageHead> {
  template <typename Stream>
  static void read(Stream& stream, vtr::rosbag_io::ImageHead& m) {
    stream.next(m.header);
    stream.next(m.height);
    stream.next(m.width);
    stream.next(m.encoding);
    stream.next(m.is_bigendian);
    stream.next(m.step);
    stream.next(m.data_size);
    stream.advance(m.data_size);  // throws StreamOverrunException on a truncated message
  }
};
}  // namespace serialization
}  // namespace ros
