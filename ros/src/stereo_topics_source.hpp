#pragma once
// The ROS stereo topics as a session's frame source (session/frame_source.hpp): left and
// right rectified images through image_transport, paired by message_filters'
// ApproximateTime policy, converted (image_convert.hpp) and handed to the session's thread,
// newest first: a frame that waits when a newer pair arrives is dropped and counted (the
// runtime is not lockstep with a live camera). A pair the runtime cannot take (an encoding it
// does not read, a size other than the rig's, stamps that go back) is refused with a log line,
// throttled, and counted; the node never crashes on an image.
#include <image_transport/image_transport.h>
#include <image_transport/subscriber_filter.h>
#include <message_filters/sync_policies/approximate_time.h>
#include <message_filters/synchronizer.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "vtr/session/frame_source.hpp"

namespace vtr::ros_edge {

struct StereoTopics {
  std::string left = "left/image_rect", right = "right/image_rect";
  std::string left_info = "left/camera_info", right_info = "right/camera_info";
  std::string transport = "raw";  ///< image_transport's hint
  int queue = 5;                  ///< ApproximateTime queue per topic
};

struct SourceCounts {
  std::uint64_t pairs = 0;     ///< paired by the synchroniser
  std::uint64_t refused = 0;   ///< encoding, size or stamp the runtime cannot take
  std::uint64_t replaced = 0;  ///< dropped here: a newer pair came before the session took it
  std::uint64_t copied = 0;    ///< pairs converted (not wrapped without a copy)
};

class StereoTopicsSource final : public session::FrameSource {
 public:
  StereoTopicsSource(ros::NodeHandle& nh, const StereoTopics& topics, camera::StereoRig rig,
                     std::optional<geometry::Transform> T_v_c);
  ~StereoTopicsSource() override;

  std::string describe() const override;
  camera::StereoRig rig() const override { return rig_; }
  std::optional<geometry::Transform> mount() const override { return T_v_c_; }
  /// The node commands the robot that carries the camera (a bag played into the node does
  /// not: give it repeat.odometry.use_command: false).
  bool executesCommands() const override { return true; }
  std::optional<runtime::StereoInput> next() override;
  void interrupt() override;

  SourceCounts counts() const;
  /// Wall time (s, ros::WallTime) the newest pair handed to the session arrived.
  double lastArrival() const;

 private:
  using Policy =
      message_filters::sync_policies::ApproximateTime<sensor_msgs::Image, sensor_msgs::Image>;
  void onPair(const sensor_msgs::ImageConstPtr& left, const sensor_msgs::ImageConstPtr& right);
  std::optional<std::string> problemWith(const sensor_msgs::Image& left,
                                         const sensor_msgs::Image& right) const;

  StereoTopics topics_;
  camera::StereoRig rig_;
  std::optional<geometry::Transform> T_v_c_;
  image_transport::ImageTransport it_;
  image_transport::SubscriberFilter left_, right_;
  std::unique_ptr<message_filters::Synchronizer<Policy>> sync_;

  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::optional<runtime::StereoInput> waiting_;
  bool interrupted_ = false;
  double last_stamp_ = -1.0;
  double last_arrival_ = 0.0;
  SourceCounts counts_;
};

}  // namespace vtr::ros_edge
