#pragma once
// Sparse stereo matching of keypoints along the epipolar row of a rectified
// pair: disparity limits, Hamming distance with a ratio test, left-right
// consistency, and subpixel disparity from a parabola through the SAD costs of
// a small patch at integer disparities around the descriptor match.
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

namespace vtr::vision {

struct StereoMatchConfig {
  double min_disparity = 0.5;     ///< px; smaller is too far to triangulate well
  double max_disparity = 160.0;   ///< px
  double row_tolerance_px = 1.0;  ///< at octave 0, scaled by the octave's scale
  int max_distance = 60;          ///< Hamming
  double ratio = 0.85;            ///< best / second best
  bool left_right_check = true;
  int sad_half_window = 3;   ///< 7x7 patch
  int refine_search_px = 2;  ///< integer disparities tried around the match
};

struct StereoMatch {
  int left = -1;
  int right = -1;
  float u = 0.0f;          ///< left column the disparity refers to (px, integer)
  float v = 0.0f;          ///< row (px, integer)
  double disparity = 0.0;  ///< subpixel, uL - uR
};

class StereoMatcher {
 public:
  explicit StereoMatcher(const StereoMatchConfig& config = {}) : config_(config) {}

  std::vector<StereoMatch> match(const std::vector<cv::KeyPoint>& left_keypoints,
                                 const cv::Mat& left_descriptors,
                                 const std::vector<cv::KeyPoint>& right_keypoints,
                                 const cv::Mat& right_descriptors, const cv::Mat& left_image,
                                 const cv::Mat& right_image, double scale_factor) const;

  /// Refines an integer disparity at (u, v) to subpixel with SAD costs over
  /// [d - search, d + search] (search in 1..7); nothing when the minimum lies on
  /// the search border or the patch leaves the image.
  std::optional<double> refineDisparity(const cv::Mat& left_image, const cv::Mat& right_image,
                                        int u, int v, int disparity, int search) const;

 private:
  StereoMatchConfig config_;
};

}  // namespace vtr::vision
