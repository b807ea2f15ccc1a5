#pragma once
// Keypoints and descriptors behind one interface, so the feature type is a
// configuration choice. Implementations: OrbDetector.
#include <memory>
#include <opencv2/core.hpp>
#include <vector>

#include "vtr/vision/stereo_frame.hpp"

namespace vtr::vision {

class FeatureDetector {
 public:
  virtual ~FeatureDetector() = default;
  /// Detects keypoints in an 8-bit grayscale image and describes them; one
  /// descriptor row per keypoint.
  virtual void detectAndDescribe(const cv::Mat& image, std::vector<cv::KeyPoint>& keypoints,
                                 cv::Mat& descriptors) = 0;
  /// Keypoints only (with their orientation when the type has one).
  virtual std::vector<cv::KeyPoint> detect(const cv::Mat& image) = 0;
  /// Descriptors of keypoints from detect() on the same image, one row per keypoint;
  /// keypoints the descriptor cannot cover are removed from `keypoints`.
  virtual cv::Mat describe(const cv::Mat& image, std::vector<cv::KeyPoint>& keypoints) = 0;
  virtual FeatureType type() const = 0;
  /// FAST threshold of the next detect() (grey levels; image_conditioning.hpp raises it on a
  /// noisy pair).
  virtual void setFastThreshold(int threshold) = 0;
  /// Scale between pyramid levels (octave o has scale factor^o).
  virtual double scaleFactor() const = 0;
};

struct OrbConfig {
  int max_features = 1500;  ///< detector candidates before bucketing
  double scale_factor = 1.2;
  int levels = 3;
  int fast_threshold = 15;
  int edge_threshold = 19;
  int patch_size = 31;
};

/// type: kOrb or kOrbUpright (stereo_frame.hpp); throws std::invalid_argument otherwise.
std::unique_ptr<FeatureDetector> makeOrbDetector(const OrbConfig& config, FeatureType type);

}  // namespace vtr::vision
