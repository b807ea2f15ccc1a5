#include "bag/testing/tiny_dataset.hpp"

#include <opencv2/core.hpp>

namespace vtr::rosbag_io::testing {
namespace {

class TinyDataset final : public io::StereoDataset {
 public:
  explicit TinyDataset(std::size_t frames) : frames_(frames) {
    rig_.fx = rig_.fy = 50.0;
    rig_.cx = 32.0;
    rig_.cy = 24.0;
    rig_.baseline = 0.2;
    rig_.width = 64;
    rig_.height = 48;
    geometry::Mat3 C_v_c;
    C_v_c << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    T_v_c_ = geometry::makeTransform(C_v_c, {0.3, 0.0, 0.8});
  }
  std::string name() const override { return "tiny"; }
  std::string layout() const override { return "memory"; }
  const camera::StereoRig& rig() const override { return rig_; }
  std::optional<geometry::Transform> T_v_c() const override { return T_v_c_; }
  std::size_t size() const override { return frames_; }
  double timestamp(std::size_t i) const override { return 0.1 * double(i); }
  camera::StereoPair load(std::size_t i) const override {
    cv::Mat left(rig_.height, rig_.width, CV_8UC1);
    cv::RNG rng(std::uint64_t(i) + 1);  // the same pixels at every load
    rng.fill(left, cv::RNG::UNIFORM, 0, 256);
    cv::Mat right = cv::Mat::zeros(left.size(), CV_8UC1);
    left.colRange(4, left.cols).copyTo(right.colRange(0, left.cols - 4));
    return {left, right, timestamp(i), nullptr};
  }
  std::optional<io::GroundTruth> groundTruth() const override {
    io::GroundTruth gt;
    for (std::size_t i = 0; i < frames_; ++i) {
      geometry::Transform T_w_v = geometry::Transform::Identity();
      T_w_v.translation().x() = 0.1 * double(i);
      gt.T_w_c.emplace_back(T_w_v * T_v_c_);
    }
    return gt;
  }

 private:
  std::size_t frames_;
  camera::StereoRig rig_;
  geometry::Transform T_v_c_;
};

}  // namespace

std::unique_ptr<io::StereoDataset> tinyDataset(std::size_t frames) {
  return std::make_unique<TinyDataset>(frames);
}

}  // namespace vtr::rosbag_io::testing
