#pragma once
// Stereo matching of left keypoints by patch search along the epipolar row of
// a rectified pair (no right-image keypoints needed): the sum of absolute
// differences (SAD) of a square patch at every disparity in the limits, a
// uniqueness test (best cost against the best cost more than one pixel away),
// a left-right consistency check (the right patch searched back along the left
// row must land on the same disparity), and an equiangular (V) fit through the
// costs around the minimum for subpixel disparity.
//
// The descriptor-based StereoMatcher needs keypoints and descriptors in the
// right image too; on KITTI that doubles the cost of the front end (measured
// in docs/benchmarks.md), so this is the default.
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace vtr::vision {

struct PatchStereoConfig {
  int min_disparity = 1;         ///< px
  int max_disparity = 160;       ///< px, at most 250
  int half_window = 4;           ///< 9x9 patch
  double uniqueness = 0.85;      ///< best cost must be below this share of the runner-up
  int max_mean_sad = 25;         ///< per pixel, on 8-bit images
  int left_right_tolerance = 1;  ///< px
};

struct PatchMatch {
  double disparity = 0.0;  ///< subpixel
  int cost = 0;            ///< SAD at the integer minimum
};

class PatchStereoMatcher {
 public:
  explicit PatchStereoMatcher(const PatchStereoConfig& config = {});

  /// Disparity of the left pixel (u, v), or nothing when the patch leaves the
  /// image or a test fails.
  std::optional<PatchMatch> match(const cv::Mat& left, const cv::Mat& right, int u, int v) const;

 private:
  PatchStereoConfig config_;
};

}  // namespace vtr::vision
