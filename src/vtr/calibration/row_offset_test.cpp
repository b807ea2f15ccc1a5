#include "vtr/calibration/row_offset.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace vtr::calibration {
namespace {

/// Random blocks of grey at several sizes, lightly blurred: corners everywhere.
cv::Mat texture(cv::Size size) {
  cv::Mat image(size, CV_8UC1, cv::Scalar(128));
  cv::RNG rng(7);
  for (int i = 0; i < 900; ++i) {
    const int w = rng.uniform(4, 30), h = rng.uniform(4, 30);
    const cv::Rect r(rng.uniform(0, size.width - w), rng.uniform(0, size.height - h), w, h);
    image(r).setTo(rng.uniform(0, 255));
  }
  cv::GaussianBlur(image, image, {0, 0}, 1.0);
  return image;
}

cv::Mat shifted(const cv::Mat& image, double dx, double dy) {
  const cv::Matx23d M(1, 0, dx, 0, 1, dy);
  cv::Mat out;
  cv::warpAffine(image, out, M, image.size(), cv::INTER_CUBIC, cv::BORDER_REFLECT);
  return out;
}

TEST(RowOffset, RecoversAKnownSubPixelRowOffset) {
  const cv::Mat left = texture({640, 480});
  for (double dy : {0.0, 0.35, -1.6}) {
    const cv::Mat right = shifted(left, -9.3, dy);  // content moves 9.3 px left and dy down
    const auto matches = matchAcrossRows(left, right);
    ASSERT_GT(matches.size(), 200u) << dy;
    std::vector<double> signed_dy, disparity;
    for (const RowMatch& m : matches) {
      signed_dy.push_back(m.dy());
      disparity.push_back(m.disparity());
    }
    std::nth_element(signed_dy.begin(), signed_dy.begin() + signed_dy.size() / 2, signed_dy.end());
    std::nth_element(disparity.begin(), disparity.begin() + disparity.size() / 2, disparity.end());
    EXPECT_NEAR(signed_dy[signed_dy.size() / 2], dy, 0.05) << dy;
    EXPECT_NEAR(disparity[disparity.size() / 2], 9.3, 0.05) << dy;
    EXPECT_NEAR(medianAbsRowOffset(matches), std::abs(dy), 0.06) << dy;
  }
}

TEST(RowOffset, RefusesMismatchedImagesAndHandlesBlankOnes) {
  const cv::Mat left = texture({64, 48});
  EXPECT_THROW(matchAcrossRows(left, cv::Mat(32, 32, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(matchAcrossRows(cv::Mat(), cv::Mat()), std::invalid_argument);
  const cv::Mat blank(48, 64, CV_8UC1, cv::Scalar(0));
  EXPECT_TRUE(matchAcrossRows(blank, blank).empty());
  EXPECT_EQ(medianAbsRowOffset({}), 0.0);
}

}  // namespace
}  // namespace vtr::calibration
