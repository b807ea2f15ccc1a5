#include "bag/bag_dataset.hpp"

#include <rosbag/bag.h>

#include <algorithm>
#include <cstdio>
#include <mutex>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "bag/bag_image.hpp"
#include "bag/bag_reading.hpp"
#include "bag/stamp_pairing.hpp"
#include "vtr/io/pose_interpolation.hpp"
#include "vtr/io/rig_file.hpp"

namespace vtr::rosbag_io {
namespace {

namespace fs = std::filesystem;

/// A duration for messages: "0.005", "0.03" (six significant digits).
std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", s);
  return text;
}

/// A stamp for messages, to the millisecond.
std::string stampText(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f", t);
  return text;
}

std::string sizeText(cv::Size s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}

/// The images of one topic, sorted by header stamp.
struct ImageIndex {
  std::vector<rosbag::MessageInstance> messages;
  std::vector<double> stamps;
  std::string frame_id;  ///< of the first image
};

/// Reads every image's head (not its pixels) and checks its encoding and size.
ImageIndex indexImages(const rosbag::Bag& bag, const std::string& topic, cv::Size size,
                       const std::string& size_from, const fs::path& file) {
  const std::vector<rosbag::MessageInstance> messages = messagesOf(bag, topic);
  std::vector<std::pair<double, std::size_t>> order;
  ImageIndex index;
  for (std::size_t i = 0; i < messages.size(); ++i) {
    const auto head = messages[i].instantiate<ImageHead>();
    if (!head) continue;
    const std::string where = file.string() + ": topic " + topic;
    if (const std::string problem = imageProblem(*head); !problem.empty())
      throw io::DatasetError(where + ": " + problem);
    const cv::Size got(int(head->width), int(head->height));
    if (got != size)
      throw io::DatasetError(where + ": image " + sizeText(got) + " at stamp " +
                             stampText(head->header.stamp.toSec()) + " does not match " +
                             size_from + " (" + sizeText(size) + ")");
    if (index.frame_id.empty()) index.frame_id = frameName(str(head->header.frame_id));
    order.emplace_back(head->header.stamp.toSec(), i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [stamp, i] : order) {
    index.stamps.push_back(stamp);
    index.messages.push_back(messages[i]);
  }
  return index;
}

/// The rig, and where the image size to expect comes from.
struct Calibration {
  io::RigFile rig_file;
  std::optional<camera::StereoRemap> rectify;  ///< raw rig file: raw -> rectified
  std::optional<msg::CameraInfo> left_info;
  std::string left_size_from, right_size_from;
};

Calibration calibrate(const rosbag::Bag& bag, const TopicList& topics, const BagDatasetOptions& o) {
  Calibration c;
  if (!o.rig.empty()) {
    c.rig_file = io::readRigFile(o.rig);
    if (c.rig_file.frames == io::FrameLayout::kSideBySide)
      throw io::DatasetError(o.rig.string() +
                             ": key 'frames': side-by-side frames cannot come "
                             "from a bag's two image topics");
    if (c.rig_file.raw) c.rectify = camera::rectifyMaps(*c.rig_file.raw, c.rig_file.rig);
    c.left_size_from = c.right_size_from = "the rig file " + o.rig.string();
    return c;
  }
  const std::string hint =
      " beside the image topic; name it with --left-info/--right-info, or "
      "give the rig with --rig FILE";
  const std::string left = o.left_info.empty() ? infoTopicBeside(o.left) : o.left_info;
  const std::string right = o.right_info.empty() ? infoTopicBeside(o.right) : o.right_info;
  requireTopic(topics, left, {kCameraInfoType}, "left camera_info", o.file, hint);
  requireTopic(topics, right, {kCameraInfoType}, "right camera_info", o.file, hint);
  c.left_info = firstCameraInfo(bag, left, o.file);
  const msg::CameraInfo right_info = firstCameraInfo(bag, right, o.file);
  c.rig_file.rig = rigFromCameraInfo(*c.left_info, right_info,
                                     o.file.string() + ": camera_info " + left + " + " + right);
  c.left_size_from = "camera_info " + left;
  c.right_size_from = "camera_info " + right;
  return c;
}

/// The rig file's mount, else /tf_static's base_link -> camera chain, else none.
std::optional<geometry::Transform> mount(const rosbag::Bag& bag, const Calibration& c,
                                         const std::string& camera_frame, std::string* from) {
  if (c.rig_file.T_v_c) {
    *from = "the rig file's T_v_c";
    return c.rig_file.T_v_c;
  }
  const std::optional<geometry::Transform> T_v_cam =
      camera_frame.empty() ? std::nullopt
                           : chainTransform(readTfStatic(bag), "base_link", camera_frame);
  *from = "no /tf_static chain base_link -> '" + camera_frame + "' in the bag";
  if (!T_v_cam) return std::nullopt;
  *from = "/tf_static base_link -> " + camera_frame;
  return c.left_info ? *T_v_cam * T_cam_rect(*c.left_info) : *T_v_cam;
}

std::string stampRange(const std::vector<double>& stamps) {
  if (stamps.empty()) return "no images";
  return std::to_string(stamps.size()) + " images, stamps " + stampText(stamps.front()) + " to " +
         stampText(stamps.back()) + " s";
}

class BagDataset final : public io::StereoDataset {
 public:
  explicit BagDataset(const BagDatasetOptions& o) : o_(o), bag_(std::make_unique<rosbag::Bag>()) {
    try {
      bag_->open(o.file.string(), rosbag::bagmode::Read);
    } catch (const rosbag::BagException& e) {
      throw io::DatasetError(o.file.string() + ": not a readable rosbag: " + e.what());
    }
    const TopicList topics = listTopics(*bag_);
    requireTopic(topics, o.left, {kImageType}, "left images", o.file);
    requireTopic(topics, o.right, {kImageType}, "right images", o.file);
    cal_ = calibrate(*bag_, topics, o);
    const cv::Size size = cal_.rig_file.storedImageSize();
    left_ = indexImages(*bag_, o.left, size, cal_.left_size_from, o.file);
    right_ = indexImages(*bag_, o.right, size, cal_.right_size_from, o.file);
    pairs_ = pairByStamp(left_.stamps, right_.stamps, o.sync_tolerance);
    if (pairs_.empty())
      throw io::DatasetError(
          o.file.string() + ": no left/right image pairs within " + seconds(o.sync_tolerance) +
          " s (--sync-tolerance): " + o.left + " has " + stampRange(left_.stamps) + ", " + o.right +
          " has " + stampRange(right_.stamps) +
          (left_.stamps.empty() || right_.stamps.empty()
               ? std::string()
               : "; the closest left and right are " +
                     seconds(closestGap(left_.stamps, right_.stamps)) + " s apart"));
    const std::string frame = cal_.left_info ? frameName(str(cal_.left_info->header.frame_id)) : "";
    T_v_c_ = mount(*bag_, cal_, frame.empty() ? left_.frame_id : frame, &mount_from_);
    if (!o.truth.empty()) truth_ = readTruth(topics);
  }

  std::string name() const override { return o_.file.filename().string(); }
  std::string layout() const override { return "rosbag"; }
  const camera::StereoRig& rig() const override { return cal_.rig_file.rig; }
  std::optional<geometry::Transform> T_v_c() const override { return T_v_c_; }
  std::size_t size() const override { return pairs_.size(); }
  double timestamp(std::size_t i) const override { return pairs_.at(i).stamp; }
  std::optional<io::GroundTruth> groundTruth() const override { return truth_; }

  camera::StereoPair load(std::size_t i) const override {
    const StampPair& pair = pairs_.at(i);
    const std::lock_guard lock(mutex_);  // a bag reads through one buffer
    try {
      const auto left = left_.messages[pair.left].instantiate<msg::Image>();
      const auto right = right_.messages[pair.right].instantiate<msg::Image>();
      if (!left || !right)
        throw io::DatasetError(o_.file.string() + ": frame " + std::to_string(i) +
                               ": image message could not be read");
      camera::StereoPair out;
      out.stamp = pair.stamp;
      out.left = toGray(*left, o_.file.string() + ": topic " + o_.left);
      out.right = toGray(*right, o_.file.string() + ": topic " + o_.right);
      if (cal_.rectify) {
        cv::Mat l, r;
        cal_.rectify->apply(out.left, out.right, &l, &r);
        out = camera::StereoPair{l, r, pair.stamp, nullptr};
      }
      return out;
    } catch (const ros::Exception& e) {
      throw io::DatasetError(o_.file.string() + ": frame " + std::to_string(i) +
                             ": damaged bag: " + e.what());
    }
  }

 private:
  std::optional<io::GroundTruth> readTruth(const TopicList& topics) const {
    const std::string type = requireTopic(topics, o_.truth, {kOdometryType, kPoseStampedType},
                                          "ground truth (--truth)", o_.file);
    if (!T_v_c_)
      throw io::DatasetError(o_.file.string() + ": --truth " + o_.truth +
                             " gives the vehicle's pose, and the camera mount is not known (" +
                             mount_from_ + "): give a rig file with T_v_c (--rig FILE)");
    const std::vector<io::StampedPose> poses = readPoses(*bag_, o_.truth, type, o_.file);
    std::vector<double> times;
    for (const StampPair& p : pairs_) times.push_back(p.stamp);
    io::GroundTruth gt;
    gt.source = "bag topic " + o_.truth + " (" + type + ") via T_v_c from " + mount_from_;
    gt.frame = io::TruthFrame::kShared;
    for (const auto& T_w_v : io::interpolatePoses(poses, times, kMaxTruthGap))
      gt.T_w_c.push_back(T_w_v ? std::optional(*T_w_v * *T_v_c_) : std::nullopt);
    if (std::none_of(gt.T_w_c.begin(), gt.T_w_c.end(), [](const auto& T) { return bool(T); }))
      throw io::DatasetError(o_.file.string() + ": --truth " + o_.truth + " has " +
                             std::to_string(poses.size()) + " poses, none within " +
                             seconds(kMaxTruthGap) + " s of an image stamp (" + stampRange(times) +
                             ")");
    return gt;
  }

  BagDatasetOptions o_;
  std::unique_ptr<rosbag::Bag> bag_;  // on the heap: the message instances point into it
  Calibration cal_;
  ImageIndex left_, right_;
  std::vector<StampPair> pairs_;
  std::optional<geometry::Transform> T_v_c_;
  std::string mount_from_;
  std::optional<io::GroundTruth> truth_;
  mutable std::mutex mutex_;
};

void checkOptions(const BagDatasetOptions& o) {
  if (o.left.empty() || o.right.empty())
    throw std::invalid_argument("a bag needs its left and right image topics (--left, --right)");
  if (!(o.sync_tolerance > 0.0))
    throw std::invalid_argument("--sync-tolerance must be > 0 s, got " +
                                std::to_string(o.sync_tolerance));
}

}  // namespace

std::unique_ptr<io::StereoDataset> openBagDataset(const BagDatasetOptions& o) {
  checkOptions(o);
  std::error_code ec;
  if (!fs::exists(o.file, ec)) throw io::DatasetError(o.file.string() + ": bag file not found");
  if (!fs::is_regular_file(o.file, ec))
    throw io::DatasetError(o.file.string() + ": not a bag file (not a regular file)");
  try {
    return std::make_unique<BagDataset>(o);
  } catch (const ros::Exception& e) {
    throw io::DatasetError(o.file.string() + ": damaged bag: " + e.what());
  } catch (const std::bad_alloc&) {
    throw io::DatasetError(o.file.string() + ": damaged bag: a record's length is impossible");
  }
}

}  // namespace vtr::rosbag_io
