#include "vtr/vision/cell_fill.hpp"

#include <gtest/gtest.h>

#include <opencv2/features2d.hpp>

#include "vtr/vision/testing/two_contrast_image.hpp"

namespace vtr::vision {
namespace {

using testing::twoContrastImage;

int cellOf(const cv::KeyPoint& k, const GridConfig& g, const cv::Mat& image) {
  return static_cast<int>(k.pt.y * g.rows / image.rows) * g.cols +
         static_cast<int>(k.pt.x * g.cols / image.cols);
}

TEST(CellFill, FillsOnlyTheCellsTheDetectorLeftSparse) {
  const cv::Mat image = twoContrastImage();
  std::vector<cv::KeyPoint> strong;
  cv::ORB::create(300, 1.2f, 1, 19, 0, 2, cv::ORB::HARRIS_SCORE, 31, 15)->detect(image, strong);
  GridConfig grid;  // 16 x 6 cells, fill_per_cell 5
  std::vector<int> count(96, 0);
  for (const cv::KeyPoint& k : strong) ++count[static_cast<std::size_t>(cellOf(k, grid, image))];
  const std::vector<cv::KeyPoint> added = fillSparseCells(image, strong, grid, {});
  std::vector<int> filled(96, 0);
  for (const cv::KeyPoint& k : added) {
    ++filled[static_cast<std::size_t>(cellOf(k, grid, image))];
    EXPECT_EQ(k.class_id, kFillClassId);
    EXPECT_EQ(k.octave, 0);
    EXPECT_FLOAT_EQ(k.size, 31.0f);
    EXPECT_GE(k.pt.x, 19.0f);
    EXPECT_LT(k.pt.x, 640.0f - 19.0f);
    EXPECT_GE(k.pt.y, 19.0f);
    EXPECT_LT(k.pt.y, 480.0f - 19.0f);
  }
  int full_right_cells = 0, empty_right_cells = 0;
  for (int c = 0; c < 96; ++c) {
    EXPECT_LE(count[c] + filled[c], std::max(count[c], 5)) << "cell " << c;
    const bool right = c % 16 >= 8, border_row = c / 16 == 0 || c / 16 == 5;
    if (right && count[c] == 0) ++empty_right_cells;
    if (right && !border_row && count[c] + filled[c] == 5) ++full_right_cells;
  }
  EXPECT_GT(empty_right_cells, 40);  // the detector found (almost) nothing on the right
  EXPECT_EQ(full_right_cells, 32);   // every inner right cell is filled to 5
  grid.fill_per_cell = 0;
  EXPECT_TRUE(fillSparseCells(image, strong, grid, {}).empty());
}

TEST(CellFill, DescribedFillKeypointsKeepTheirMarker) {
  const cv::Mat image = twoContrastImage();
  std::vector<cv::KeyPoint> keypoints = fillSparseCells(image, {}, GridConfig{}, {});
  ASSERT_GT(keypoints.size(), 300u);
  const std::size_t n = keypoints.size();
  cv::Mat descriptors;
  cv::ORB::create(300, 1.2f, 3, 19, 0, 2, cv::ORB::HARRIS_SCORE, 31, 15)
      ->compute(image, keypoints, descriptors);
  EXPECT_EQ(keypoints.size(), n);  // inside the descriptor's border: none dropped
  EXPECT_EQ(descriptors.rows, static_cast<int>(n));
  for (const cv::KeyPoint& k : keypoints) EXPECT_EQ(k.class_id, kFillClassId);
}

TEST(CellFill, IntensityCentroidAnglePointsToTheBrightSide) {
  cv::Mat image(64, 64, CV_8U);
  for (int v = 0; v < 64; ++v)
    for (int u = 0; u < 64; ++u) image.at<std::uint8_t>(v, u) = static_cast<std::uint8_t>(2 * u);
  EXPECT_NEAR(intensityCentroidAngle(image, {32, 32}, 15), 0.0, 0.5);
  cv::Mat down = image.t();  // brighter with v: 90 degrees (image y points down)
  EXPECT_NEAR(intensityCentroidAngle(down, {32, 32}, 15), 90.0, 0.5);
  cv::Mat left;
  cv::flip(image, left, 1);
  EXPECT_NEAR(intensityCentroidAngle(left, {32, 32}, 15), 180.0, 0.5);
}

}  // namespace
}  // namespace vtr::vision
