#pragma once
// Reading the parts of a rosbag a stereo dataset needs: which topics it has (for errors that
// list them), the messages of one topic in bag order, the first camera_info of a topic, the
// /tf_static tree, and vehicle poses (nav_msgs/Odometry or geometry_msgs/PoseStamped).
// Functions that look for a topic throw io::DatasetError naming the bag file, the topic and
// the topics the bag does have.
#include <rosbag/bag.h>
#include <rosbag/message_instance.h>

#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "bag/bag_calibration.hpp"
#include "vtr/io/trajectory_io.hpp"

namespace vtr::rosbag_io {

inline constexpr const char* kImageType = "sensor_msgs/Image";
inline constexpr const char* kCameraInfoType = "sensor_msgs/CameraInfo";
inline constexpr const char* kOdometryType = "nav_msgs/Odometry";
inline constexpr const char* kPoseStampedType = "geometry_msgs/PoseStamped";
inline constexpr const char* kTfStaticTopic = "/tf_static";

struct TopicInfo {
  std::string type;
  std::size_t messages = 0;
};
using TopicList = std::map<std::string, TopicInfo>;

/// The bag's topics with their message types and counts.
TopicList listTopics(const rosbag::Bag& bag);

/// "/a (sensor_msgs/Image, 150 messages), /b (...)", or "no topics at all".
std::string describeTopics(const TopicList& topics);

/// Throws io::DatasetError "<file>: no topic <topic> (<what>)<hint>; the bag has: ..." when
/// the bag lacks the topic, "<file>: topic <topic> is <type>, not <types>" when its type is
/// none of `types`. Returns the topic's type.
std::string requireTopic(const TopicList& topics, const std::string& topic,
                         const std::vector<std::string>& types, const std::string& what,
                         const std::filesystem::path& file, const std::string& hint = {});

/// Messages of one topic in bag order (references into the open bag, nothing read yet).
std::vector<rosbag::MessageInstance> messagesOf(const rosbag::Bag& bag, const std::string& topic);

/// The first message of a camera_info topic the bag has (requireTopic first).
msg::CameraInfo firstCameraInfo(const rosbag::Bag& bag, const std::string& topic,
                                const std::filesystem::path& file);

/// Every transform of /tf_static (empty when the bag has none).
FrameTree readTfStatic(const rosbag::Bag& bag);

/// Poses of a nav_msgs/Odometry or geometry_msgs/PoseStamped topic by header stamp, sorted,
/// repeated stamps dropped; throws io::DatasetError naming the file and topic for a
/// non-finite or zero quaternion.
std::vector<io::StampedPose> readPoses(const rosbag::Bag& bag, const std::string& topic,
                                       const std::string& type, const std::filesystem::path& file);

/// The camera_info topic beside an image topic: /cam/left/image_rect -> /cam/left/camera_info.
std::string infoTopicBeside(const std::string& image_topic);

}  // namespace vtr::rosbag_io
