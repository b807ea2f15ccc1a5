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

}  // namespace
}  // namespace vtr::vision
