// Unit tests of SubpixelTracker: a smooth texture shifted by a known subpixel amount is
// found to a few hundredths of a pixel, from the true integer pixel or a pixel away; flat
// and edge-only patches (no 2D structure), the image border, a shift beyond max_shift_px,
// patches that disagree and an oversized window all give nothing.
#include "vtr/odometry/subpixel_tracker.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace vtr::odometry {
namespace {

/// A smooth 2D texture (no straight edges), moved by (dx, dy): I(x, y) = f(x - dx, y - dy).
cv::Mat texture(double dx, double dy, int size = 80) {
  cv::Mat img(size, size, CV_8U);
  for (int v = 0; v < size; ++v)
    for (int u = 0; u < size; ++u) {
      const double x = u - dx, y = v - dy;
      const double f = 128 + 50 * std::sin(0.21 * x + 0.11 * y) +
                       45 * std::cos(0.17 * y - 0.08 * x) +
                       20 * std::sin(0.29 * x) * std::cos(0.26 * y);
      img.at<std::uint8_t>(v, u) = cv::saturate_cast<std::uint8_t>(f);
    }
  return img;
}

TEST(SubpixelTracker, RecoversAKnownSubpixelShift) {
  const SubpixelTracker tracker;
  const cv::Mat ref = texture(0, 0);
  for (const auto& [dx, dy] :
       {std::pair{0.37, -0.61}, std::pair{-0.8, 0.25}, std::pair{0.0, 0.0}}) {
    const cv::Mat cur = texture(dx, dy);
    const auto p = tracker.track(ref, 40, 40, cur, {40.0, 40.0});
    ASSERT_TRUE(p.has_value()) << dx << " " << dy;
    EXPECT_NEAR(p->x, 40.0 + dx, 0.03);
    EXPECT_NEAR(p->y, 40.0 + dy, 0.03);
  }
}

TEST(SubpixelTracker, EveryShiftWithinAPixelIsFoundToAFewHundredths) {
  const SubpixelTracker tracker;
  const cv::Mat ref = texture(0, 0);
  double worst = 0.0;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j) {
      const double dx = 0.15 * i, dy = 0.15 * j;
      const auto p = tracker.track(ref, 40, 40, texture(dx, dy), {40.0, 40.0});
      ASSERT_TRUE(p.has_value()) << dx << " " << dy;
      worst = std::max(worst, std::hypot(p->x - 40.0 - dx, p->y - 40.0 - dy));
    }
  EXPECT_LT(worst, 0.08);  // measured 0.065 (bilinear interpolation of 8-bit pixels)
}

TEST(SubpixelTracker, ConvergesFromAnInitialGuessAPixelAway) {
  const SubpixelTracker tracker;
  const auto p = tracker.track(texture(0, 0), 35, 42, texture(0.4, 0.3), {36.2, 41.4});
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(p->x, 35.4, 0.03);
  EXPECT_NEAR(p->y, 42.3, 0.03);
}

TEST(SubpixelTracker, FlatOrEdgeOnlyPatchGivesNothing) {
  const SubpixelTracker tracker;
  const cv::Mat flat(60, 60, CV_8U, cv::Scalar(90));
  EXPECT_FALSE(tracker.track(flat, 30, 30, flat, {30.0, 30.0}).has_value());
  cv::Mat edge(60, 60, CV_8U);  // intensity varies along u only: the aperture problem
  for (int v = 0; v < 60; ++v)
    for (int u = 0; u < 60; ++u) edge.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(4 * u);
  EXPECT_FALSE(tracker.track(edge, 30, 30, edge, {30.0, 30.0}).has_value());
}

TEST(SubpixelTracker, PatchesAtTheBorderGiveNothing) {
  const SubpixelTracker tracker;  // 9x9 patch plus one pixel for the gradients
  const cv::Mat img = texture(0, 0);
  EXPECT_FALSE(tracker.track(img, 4, 40, img, {40.0, 40.0}).has_value());
  EXPECT_FALSE(tracker.track(img, 40, 75, img, {40.0, 40.0}).has_value());
  EXPECT_TRUE(tracker.track(img, 5, 40, img, {5.0, 40.0}).has_value());
  EXPECT_FALSE(tracker.track(img, 40, 40, img, {2.0, 40.0}).has_value());  // leaves cur
}

TEST(SubpixelTracker, ShiftBeyondTheLimitGivesNothing) {
  SubpixelConfig config;
  config.max_shift_px = 0.5;
  const auto p =
      SubpixelTracker(config).track(texture(0, 0), 40, 40, texture(0.9, 0.0), {40.0, 40.0});
  EXPECT_FALSE(p.has_value());
  EXPECT_TRUE(SubpixelTracker().track(texture(0, 0), 40, 40, texture(0.9, 0.0), {40.0, 40.0}));
}

TEST(SubpixelTracker, PatchesThatDisagreeGiveNothing) {
  const cv::Mat ref = texture(0, 0);
  cv::Mat noisy = ref.clone();
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> noise(-20, 20);
  for (int v = 0; v < noisy.rows; ++v)
    for (int u = 0; u < noisy.cols; ++u)
      noisy.at<std::uint8_t>(v, u) =
          cv::saturate_cast<std::uint8_t>(noisy.at<std::uint8_t>(v, u) + noise(rng));
  EXPECT_TRUE(SubpixelTracker().track(ref, 40, 40, noisy, {40.0, 40.0}).has_value());
  SubpixelConfig strict;
  strict.max_mean_error = 5.0;  // mean |error| of uniform +-20 noise is ~10
  EXPECT_FALSE(SubpixelTracker(strict).track(ref, 40, 40, noisy, {40.0, 40.0}).has_value());
}

TEST(SubpixelTracker, WindowLargerThan15PixelsIsRefused) {
  SubpixelConfig config;
  config.half_window = 8;  // 17x17, above the fixed 15x15 buffers
  const cv::Mat img = texture(0, 0);
  EXPECT_FALSE(SubpixelTracker(config).track(img, 40, 40, img, {40.0, 40.0}).has_value());
  config.half_window = 7;
  EXPECT_TRUE(SubpixelTracker(config).track(img, 40, 40, img, {40.0, 40.0}).has_value());
}

}  // namespace
}  // namespace vtr::odometry
