#pragma once
// Subpixel refinement of a match between two images: translation-only
// inverse-compositional Lucas-Kanade on a small zero-mean patch. The reference
// patch sits at an integer pixel (where the reference stereo point was
// triangulated); the result is where that same patch centre lies in the
// current image, to a tenth of a pixel or so.
#include <opencv2/core.hpp>
#include <optional>

namespace vtr::odometry {

struct SubpixelConfig {
  int half_window = 4;  ///< 9x9 patch
  int iterations = 8;
  double max_shift_px = 2.0;     ///< from the initial guess
  double max_mean_error = 12.0;  ///< per pixel, zero-mean intensities
};

class SubpixelTracker {
 public:
  explicit SubpixelTracker(const SubpixelConfig& config = {}) : config_(config) {}

  /// Position in `cur` of the patch of `ref` centred at integer (u_ref, v_ref),
  /// starting from `initial`; nothing if it leaves the image, diverges or the
  /// patches disagree.
  std::optional<cv::Point2d> track(const cv::Mat& ref, int u_ref, int v_ref, const cv::Mat& cur,
                                   cv::Point2d initial) const;

 private:
  SubpixelConfig config_;
};

}  // namespace vtr::odometry
