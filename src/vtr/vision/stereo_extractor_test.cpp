#include "vtr/vision/stereo_extractor.hpp"

#include <gtest/gtest.h>

#include "vtr/vision/testing/two_contrast_image.hpp"

namespace vtr::vision {
namespace {

// A fronto-parallel plane at 12 px of disparity: the right image is the left shifted.
struct Pair {
  cv::Mat left, right;
};
Pair planePair() {
  Pair p;
  p.left = testing::twoContrastImage();
  p.right = cv::Mat(p.left.size(), CV_8U, cv::Scalar(128));
  p.left.colRange(12, p.left.cols).copyTo(p.right.colRange(0, p.left.cols - 12));
  return p;
}

const camera::StereoRig kRig{500.0, 500.0, 320.0, 240.0, 0.24, 640, 480};

TEST(StereoExtractor, FillsTheLowContrastHalfAndMarksItsFeatures) {
  const Pair p = planePair();
  StereoExtractorConfig config;
  config.orb.max_features = 400;  // the strongest candidates all lie in the left half
  const StereoFrame frame = StereoExtractor(kRig, config).extract(p.left, p.right, 0.0);
  int fill = 0, fill_left = 0, fill_right = 0, strong_right = 0;
  for (const StereoFeature& f : frame.features) {
    EXPECT_NEAR(f.obs.d, 12.0, 0.5);
    fill += f.fill;
    fill_left += f.fill && f.obs.u < 320;
    fill_right += f.fill && f.obs.u >= 320;
    strong_right += !f.fill && f.obs.u > 340;
  }
  EXPECT_GT(fill_right, 120);                         // 32 inner right cells x up to 5
  EXPECT_LT(fill_left, fill_right / 2) << fill_left;  // a few sparse cells on the left
  EXPECT_LT(strong_right, 20);
  ASSERT_EQ(frame.descriptors.rows, static_cast<int>(frame.size()));

  config.grid.fill_per_cell = 0;
  const StereoFrame plain = StereoExtractor(kRig, config).extract(p.left, p.right, 0.0);
  for (const StereoFeature& f : plain.features) EXPECT_FALSE(f.fill);
  EXPECT_EQ(plain.size() + static_cast<std::size_t>(fill), frame.size());
}

// A source may hand over pixels it does not own (a ROS message wrapped without a copy): the
// frame, which VO keeps as its keyframe, must not point into them after they are gone.
TEST(StereoExtractor, KeepsItsOwnCopyOfABorrowedLeftImage) {
  const Pair p = planePair();
  StereoExtractor extractor(kRig, StereoExtractorConfig{});
  std::vector<std::uint8_t> borrowed(p.left.begin<std::uint8_t>(), p.left.end<std::uint8_t>());
  const cv::Mat wrapped(p.left.rows, p.left.cols, CV_8UC1, borrowed.data());
  const StereoFrame frame = extractor.extract(wrapped, p.right, 0.0);
  EXPECT_NE(frame.left_image.data, borrowed.data());
  std::fill(borrowed.begin(), borrowed.end(), 0);  // the owner reuses its buffer
  EXPECT_EQ(cv::norm(frame.left_image, p.left, cv::NORM_INF), 0.0);
  // An image that owns its pixels is shared, not copied.
  const StereoFrame shared = extractor.extract(p.left, p.right, 0.0);
  EXPECT_EQ(shared.left_image.data, p.left.data);
}

}  // namespace
}  // namespace vtr::vision
