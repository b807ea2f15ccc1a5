#include "bag/bag_reading.hpp"

#include <rosbag/view.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "vtr/io/stereo_dataset.hpp"

namespace vtr::rosbag_io {
namespace {

geometry::Transform toTransform(const msg::Point& r, const msg::Quaternion& q, bool* ok) {
  const Eigen::Quaterniond quaternion(q.w, q.x, q.y, q.z);
  const double norm = quaternion.norm();
  *ok = std::isfinite(norm) && norm > 1e-6 && std::isfinite(r.x + r.y + r.z);
  if (!*ok) return geometry::Transform::Identity();
  return geometry::makeTransform(quaternion.normalized().toRotationMatrix(), {r.x, r.y, r.z});
}

geometry::Transform toTransform(const msg::Transform& t, bool* ok) {
  msg::Point r;
  r.x = t.translation.x;
  r.y = t.translation.y;
  r.z = t.translation.z;
  return toTransform(r, t.rotation, ok);
}

}  // namespace

TopicList listTopics(const rosbag::Bag& bag) {
  TopicList topics;
  rosbag::View all(bag);
  for (const rosbag::ConnectionInfo* c : all.getConnections()) topics[c->topic].type = c->datatype;
  for (auto& [name, info] : topics)
    info.messages = rosbag::View(bag, rosbag::TopicQuery(name)).size();
  return topics;
}

std::string describeTopics(const TopicList& topics) {
  if (topics.empty()) return "no topics at all";
  std::string text;
  for (const auto& [name, info] : topics)
    text += (text.empty() ? "" : ", ") + name + " (" + info.type + ", " +
            std::to_string(info.messages) + " messages)";
  return text;
}

std::string requireTopic(const TopicList& topics, const std::string& topic,
                         const std::vector<std::string>& types, const std::string& what,
                         const std::filesystem::path& file, const std::string& hint) {
  const auto it = topics.find(topic);
  if (it == topics.end())
    throw io::DatasetError(file.string() + ": no topic " + topic + " (" + what + ")" + hint +
                           "; the bag has: " + describeTopics(topics));
  if (std::find(types.begin(), types.end(), it->second.type) == types.end()) {
    std::string expected;
    for (const std::string& t : types) expected += (expected.empty() ? "" : " or ") + t;
    throw io::DatasetError(file.string() + ": topic " + topic + " is " + it->second.type +
                           ", not " + expected + " (" + what + ")");
  }
  return it->second.type;
}

std::vector<rosbag::MessageInstance> messagesOf(const rosbag::Bag& bag, const std::string& topic) {
  std::vector<rosbag::MessageInstance> messages;
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  for (const rosbag::MessageInstance& m : view) messages.push_back(m);
  return messages;
}

msg::CameraInfo firstCameraInfo(const rosbag::Bag& bag, const std::string& topic,
                                const std::filesystem::path& file) {
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  for (const rosbag::MessageInstance& m : view)
    if (const auto info = m.instantiate<msg::CameraInfo>()) return *info;
  throw io::DatasetError(file.string() + ": topic " + topic + " has no sensor_msgs/CameraInfo");
}

FrameTree readTfStatic(const rosbag::Bag& bag) {
  FrameTree tree;
  rosbag::View view(bag, rosbag::TopicQuery(kTfStaticTopic));
  for (const rosbag::MessageInstance& m : view) {
    const auto msg = m.instantiate<msg::TFMessage>();
    if (!msg) continue;
    for (const msg::TransformStamped& t : msg->transforms) {
      bool ok = false;
      const geometry::Transform T = toTransform(t.transform, &ok);
      if (ok)
        tree[frameName(str(t.child_frame_id))] = FrameLink{frameName(str(t.header.frame_id)), T};
    }
  }
  return tree;
}

std::vector<io::StampedPose> readPoses(const rosbag::Bag& bag, const std::string& topic,
                                       const std::string& type, const std::filesystem::path& file) {
  std::vector<io::StampedPose> poses;
  rosbag::View view(bag, rosbag::TopicQuery(topic));
  for (const rosbag::MessageInstance& m : view) {
    std::optional<io::StampedPose> pose;
    bool ok = false;
    if (type == kOdometryType) {
      if (const auto odo = m.instantiate<msg::Odometry>())
        pose =
            io::StampedPose{odo->header.stamp.toSec(),
                            toTransform(odo->pose.pose.position, odo->pose.pose.orientation, &ok)};
    } else if (const auto ps = m.instantiate<msg::PoseStamped>()) {
      pose = io::StampedPose{ps->header.stamp.toSec(),
                             toTransform(ps->pose.position, ps->pose.orientation, &ok)};
    }
    if (!pose) continue;
    if (!ok)
      throw io::DatasetError(file.string() + ": topic " + topic + ": pose at stamp " +
                             std::to_string(pose->t) + " is not finite or has a zero quaternion");
    poses.push_back(*pose);
  }
  std::stable_sort(poses.begin(), poses.end(),
                   [](const io::StampedPose& a, const io::StampedPose& b) { return a.t < b.t; });
  poses.erase(
      std::unique(poses.begin(), poses.end(),
                  [](const io::StampedPose& a, const io::StampedPose& b) { return a.t == b.t; }),
      poses.end());
  return poses;
}

std::string infoTopicBeside(const std::string& image_topic) {
  const std::size_t slash = image_topic.rfind('/');
  if (slash == std::string::npos) return "camera_info";
  return image_topic.substr(0, slash + 1) + "camera_info";
}

}  // namespace vtr::rosbag_io
