#pragma once
// How far apart in row are the left and right images of a rectified pair?
// vtr's stereo matchers search only along the row, so they cannot see a row
// error; this one matches ORB features across a band of rows instead
// (brute-force Hamming with a cross check), then places each right match to
// sub-pixel in both directions: normalised cross-correlation of the left
// patch over a small window around it, a parabola through the peak in x and
// in y. dy = v_right - v_left is ~0 after a good rectification.
#include <opencv2/core.hpp>
#include <vector>

namespace vtr::calibration {

struct RowMatchConfig {
  int features = 1500;
  int max_hamming = 50;
  double max_row_offset = 16.0;      ///< px, matches further apart in row are dropped
  double max_disparity_share = 0.5;  ///< of the image width
  int patch_half = 5;                ///< 11x11 correlation patch
  int search = 3;                    ///< px around the ORB match, in x and y
  double min_correlation = 0.85;
};

struct RowMatch {
  cv::Point2f left;   ///< integer pixel
  cv::Point2f right;  ///< sub-pixel
  double dy() const { return right.y - left.y; }
  double disparity() const { return left.x - right.x; }
};

/// Matches of a rectified pair of 8-bit gray images (throws
/// std::invalid_argument on empty, non-gray or differently sized images).
std::vector<RowMatch> matchAcrossRows(const cv::Mat& left, const cv::Mat& right,
                                      const RowMatchConfig& config = {});

/// Median of |dy| over the matches (0 when there are none).
double medianAbsRowOffset(const std::vector<RowMatch>& matches);

}  // namespace vtr::calibration
