#include "bag/testing/bag_writer.hpp"

#include <rosbag/bag.h>

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "bag/ros_messages.hpp"

namespace vtr::rosbag_io::testing {
namespace {

msg::Image toImage(const cv::Mat& gray, const std::string& encoding, const msg::Header& header) {
  cv::Mat out;
  if (encoding == "mono8") {
    out = gray;
  } else if (encoding == "bgr8" || encoding == "rgb8") {
    cv::cvtColor(gray, out, cv::COLOR_GRAY2BGR);
  } else if (encoding == "mono16") {
    gray.convertTo(out, CV_16U, 257.0);
  } else if (encoding == "32FC1") {
    gray.convertTo(out, CV_32F, 1.0 / 255.0);
  } else {
    throw std::invalid_argument("writeBag: encoding " + encoding);
  }
  msg::Image image;
  image.header = header;
  image.height = std::uint32_t(out.rows);
  image.width = std::uint32_t(out.cols);
  image.encoding = encoding.c_str();
  image.step = std::uint32_t(out.cols * out.elemSize());
  image.data.resize(std::size_t(image.step) * image.height);
  for (int r = 0; r < out.rows; ++r)
    std::copy_n(out.ptr<std::uint8_t>(r), image.step, image.data.data() + r * image.step);
  return image;
}

msg::CameraInfo cameraInfo(const camera::StereoRig& rig, bool right, const msg::Header& header,
                           int width) {
  msg::CameraInfo info;
  info.header = header;
  info.width = std::uint32_t(width > 0 ? width : rig.width);
  info.height = std::uint32_t(rig.height);
  info.distortion_model = "plumb_bob";
  info.D.assign(5, 0.0);
  info.K = {rig.fx, 0, rig.cx, 0, rig.fy, rig.cy, 0, 0, 1};
  info.R = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  info.P = {rig.fx, 0, rig.cx, right ? -rig.fx * rig.baseline : 0.0, 0, rig.fy, rig.cy, 0, 0,
            0,      1, 0};
  return info;
}

msg::TransformStamped link(const std::string& parent, const std::string& child,
                           const geometry::Transform& T, const ros::Time& stamp) {
  msg::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = parent.c_str();
  t.child_frame_id = child.c_str();
  t.transform.translation.x = T.translation().x();
  t.transform.translation.y = T.translation().y();
  t.transform.translation.z = T.translation().z();
  const Eigen::Quaterniond q(T.linear());
  t.transform.rotation.x = q.x();
  t.transform.rotation.y = q.y();
  t.transform.rotation.z = q.z();
  t.transform.rotation.w = q.w();
  return t;
}

void writeMount(rosbag::Bag& bag, const geometry::Transform& T_v_c, const ros::Time& stamp) {
  geometry::Transform T_v_mount = geometry::Transform::Identity();
  T_v_mount.translation() = T_v_c.translation();
  msg::TFMessage tf;
  tf.transforms.push_back(link("base_link", "cam_mount", T_v_mount, stamp));
  tf.transforms.push_back(link("/cam_mount", "left_optical", T_v_mount.inverse() * T_v_c, stamp));
  bag.write("/tf_static", stamp, tf);
}

void writeTruth(rosbag::Bag& bag, const std::string& topic, const geometry::Transform& T_w_v,
                const msg::Header& header) {
  msg::Odometry odometry;
  odometry.header = header;
  odometry.header.frame_id = "world";
  odometry.child_frame_id = "base_link";
  const Eigen::Quaterniond q(T_w_v.linear());
  odometry.pose.pose.position.x = T_w_v.translation().x();
  odometry.pose.pose.position.y = T_w_v.translation().y();
  odometry.pose.pose.position.z = T_w_v.translation().z();
  odometry.pose.pose.orientation.x = q.x();
  odometry.pose.pose.orientation.y = q.y();
  odometry.pose.pose.orientation.z = q.z();
  odometry.pose.pose.orientation.w = q.w();
  bag.write(topic, header.stamp, odometry);
}

}  // namespace

std::size_t writeBag(const io::StereoDataset& data, const std::filesystem::path& file,
                     const BagWriteOptions& o) {
  const std::size_t n = o.max_frames > 0 ? std::min(o.max_frames, data.size()) : data.size();
  const std::optional<io::GroundTruth> truth = data.groundTruth();
  const std::optional<geometry::Transform> T_v_c = data.T_v_c();
  rosbag::Bag bag(file.string(), rosbag::bagmode::Write);
  const ros::Time start(o.stamp_origin + data.timestamp(0));
  if (o.tf_static && T_v_c) writeMount(bag, *T_v_c, start);
  const auto info = [](const std::string& topic) {
    return topic.substr(0, topic.rfind('/') + 1) + "camera_info";
  };
  for (std::size_t i = 0; i < n; ++i) {
    const camera::StereoPair pair = data.load(i);
    msg::Header left, right;
    left.seq = right.seq = std::uint32_t(i);
    left.stamp = ros::Time(o.stamp_origin + data.timestamp(i));
    right.stamp = ros::Time(o.stamp_origin + data.timestamp(i) + o.right_delay);
    left.frame_id = "left_optical";
    right.frame_id = "right_optical";
    bag.write(o.left, left.stamp, toImage(pair.left, o.encoding, left));
    bag.write(o.right, right.stamp, toImage(pair.right, o.encoding, right));
    if (o.camera_info) {
      bag.write(info(o.left), left.stamp, cameraInfo(data.rig(), false, left, o.info_width));
      bag.write(info(o.right), right.stamp, cameraInfo(data.rig(), true, right, o.info_width));
    }
    if (!o.truth.empty() && truth && T_v_c && truth->T_w_c[i])
      writeTruth(bag, o.truth, *truth->T_w_c[i] * T_v_c->inverse(), left);
  }
  bag.close();
  return n;
}

}  // namespace vtr::rosbag_io::testing
