#include "stereo_topics_source.hpp"

#include <boost/bind/bind.hpp>
#include <chrono>

#include "image_convert.hpp"

namespace vtr::ros_edge {
using namespace boost::placeholders;

StereoTopicsSource::StereoTopicsSource(ros::NodeHandle& nh, const StereoTopics& topics,
                                       camera::StereoRig rig,
                                       std::optional<geometry::Transform> T_v_c)
    : topics_(topics), rig_(rig), T_v_c_(std::move(T_v_c)), it_(nh) {
  const image_transport::TransportHints hints(topics.transport);
  left_.subscribe(it_, topics.left, 2, hints);
  right_.subscribe(it_, topics.right, 2, hints);
  sync_ =
      std::make_unique<message_filters::Synchronizer<Policy>>(Policy(topics.queue), left_, right_);
  sync_->registerCallback(boost::bind(&StereoTopicsSource::onPair, this, _1, _2));
}

StereoTopicsSource::~StereoTopicsSource() {
  interrupt();
  left_.unsubscribe();
  right_.unsubscribe();
}

std::string StereoTopicsSource::describe() const {
  return "ROS topics " + left_.getTopic() + " + " + right_.getTopic();
}

std::optional<std::string> StereoTopicsSource::problemWith(const sensor_msgs::Image& l,
                                                           const sensor_msgs::Image& r) const {
  for (const sensor_msgs::Image* im : {&l, &r}) {
    if (static_cast<int>(im->width) != rig_.width || static_cast<int>(im->height) != rig_.height)
      return "image " + std::to_string(im->width) + " x " + std::to_string(im->height) +
             " is not the rig's " + std::to_string(rig_.width) + " x " +
             std::to_string(rig_.height);
  }
  return std::nullopt;
}

void StereoTopicsSource::onPair(const sensor_msgs::ImageConstPtr& l,
                                const sensor_msgs::ImageConstPtr& r) {
  std::optional<std::string> problem = problemWith(*l, *r);
  GrayImage gl, gr;
  if (!problem) {
    auto a = toGray(l);
    auto b = toGray(r);
    if (auto* e = std::get_if<std::string>(&a))
      problem = "left: " + *e;
    else if (auto* e2 = std::get_if<std::string>(&b))
      problem = "right: " + *e2;
    else {
      gl = std::get<GrayImage>(std::move(a));
      gr = std::get<GrayImage>(std::move(b));
    }
  }
  const double stamp = l->header.stamp.toSec();
  std::lock_guard lock(mutex_);
  ++counts_.pairs;
  if (!problem && !(stamp > last_stamp_))
    problem = "stamp " + std::to_string(stamp) + " s is not after the last pair's " +
              std::to_string(last_stamp_) + " s";
  if (problem) {
    ++counts_.refused;
    ROS_WARN_THROTTLE(5.0, "vtr: stereo pair refused (%llu so far): %s",
                      static_cast<unsigned long long>(counts_.refused), problem->c_str());
    return;
  }
  last_stamp_ = stamp;
  counts_.copied += gl.copied || gr.copied;
  runtime::StereoInput in;
  in.pair.left = gl.gray;
  in.pair.right = gr.gray;
  in.pair.stamp = stamp;
  in.pair.owner =
      std::make_shared<std::pair<std::shared_ptr<const void>, std::shared_ptr<const void>>>(
          gl.owner, gr.owner);
  if (waiting_) ++counts_.replaced;
  waiting_ = std::move(in);
  last_arrival_ = ros::WallTime::now().toSec();
  ready_.notify_one();
}

std::optional<runtime::StereoInput> StereoTopicsSource::next() {
  std::unique_lock lock(mutex_);
  // Wakes now and then so a stopping session is never kept waiting on a silent camera.
  while (!waiting_ && !interrupted_) ready_.wait_for(lock, std::chrono::milliseconds(200));
  if (interrupted_) return std::nullopt;
  std::optional<runtime::StereoInput> out = std::move(waiting_);
  waiting_.reset();
  return out;
}

void StereoTopicsSource::interrupt() {
  std::lock_guard lock(mutex_);
  interrupted_ = true;
  ready_.notify_all();
}

SourceCounts StereoTopicsSource::counts() const {
  std::lock_guard lock(mutex_);
  return counts_;
}

double StereoTopicsSource::lastArrival() const {
  std::lock_guard lock(mutex_);
  return last_arrival_;
}

}  // namespace vtr::ros_edge
