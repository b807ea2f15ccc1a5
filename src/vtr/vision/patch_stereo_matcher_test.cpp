#include "vtr/vision/patch_stereo_matcher.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <opencv2/imgproc.hpp>

namespace vtr::vision {
namespace {

// Smooth random texture, and the same texture shifted left by `disparity` px.
std::pair<cv::Mat, cv::Mat> shiftedPair(double disparity, unsigned seed) {
  cv::Mat noise(240, 320, CV_32F);
  cv::theRNG().state = seed;
  cv::randu(noise, 0.0, 255.0);
  cv::GaussianBlur(noise, noise, cv::Size(0, 0), 1.5);
  cv::normalize(noise, noise, 0, 255, cv::NORM_MINMAX);
  cv::Mat left, right;
  noise.convertTo(left, CV_8U);
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, -disparity, 0, 1, 0);
  cv::warpAffine(noise, right, shift, noise.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  right.convertTo(right, CV_8U);
  return {left, right};
}

TEST(PatchStereoMatcher, RecoversKnownSubpixelDisparity) {
  const PatchStereoMatcher matcher;
  for (double truth : {7.0, 12.25, 20.5, 33.75}) {
    const auto [left, right] = shiftedPair(truth, 7);
    double sum = 0.0, sum_abs = 0.0;
    int n = 0;
    for (int v = 20; v < 220; v += 17)
      for (int u = 60; u < 300; u += 23) {
        const auto m = matcher.match(left, right, u, v);
        if (!m) continue;
        sum += m->disparity - truth;
        sum_abs += std::abs(m->disparity - truth);
        ++n;
      }
    ASSERT_GT(n, 100) << "disparity " << truth;
    std::printf("truth %.2f bias %.3f mae %.3f n %d\n", truth, sum / n, sum_abs / n, n);
    EXPECT_LT(std::abs(sum / n), 0.05) << "bias at disparity " << truth;
    EXPECT_LT(sum_abs / n, 0.15) << "mean error at disparity " << truth;
  }
}

TEST(PatchStereoMatcher, RejectsTexturelessAndOutOfRange) {
  const PatchStereoMatcher matcher;
  const cv::Mat flat(100, 200, CV_8U, cv::Scalar(128));
  EXPECT_FALSE(matcher.match(flat, flat, 100, 50).has_value());
  const auto [left, right] = shiftedPair(10.0, 3);
  EXPECT_FALSE(matcher.match(left, right, 2, 50).has_value());  // patch leaves the image
  EXPECT_FALSE(matcher.match(left, right, 100, 1).has_value());
}

}  // namespace
}  // namespace vtr::vision
