#pragma once
// The stereo front end: a rectified pair in, a StereoFrame out. Conditions a dark, noisy
// pair (image_conditioning.hpp), detects keypoints,
// spreads the left ones over a grid, fills the cells the detector left sparse with
// weaker corners of their own (cell_fill.hpp, marked StereoFeature::fill), describes
// what is kept, matches it along epipolar rows and triangulates each match.
#include <memory>
#include <opencv2/core.hpp>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/vision/feature_detector.hpp"
#include "vtr/vision/grid_bucketing.hpp"
#include "vtr/vision/image_conditioning.hpp"
#include "vtr/vision/patch_stereo_matcher.hpp"
#include "vtr/vision/stereo_frame.hpp"
#include "vtr/vision/stereo_matcher.hpp"

namespace vtr::vision {

/// How left keypoints find their right-image match.
enum class StereoMethod {
  kPatch,       ///< SAD patch search along the row (PatchStereoMatcher), default
  kDescriptor,  ///< keypoints + descriptors in both images (StereoMatcher)
};

struct StereoExtractorConfig {
  FeatureType feature_type = FeatureType::kOrbUpright;
  OrbConfig orb;
  GridConfig grid;
  /// Denoise, brighten and raise the FAST thresholds on a dark, noisy pair.
  ConditioningConfig conditioning;
  StereoMethod method = StereoMethod::kPatch;
  PatchStereoConfig patch;
  StereoMatchConfig stereo;
  double pixel_sigma = 0.5;  ///< px, for the triangulation covariance
};

struct ExtractionTimes {
  double detect_ms = 0.0;  ///< conditioning included
  double stereo_ms = 0.0;
  double noise_sigma = 0.0;  ///< what conditioning found and did (image_conditioning.hpp)
  double gain = 1.0;
  bool denoised = false;
};

class StereoExtractor {
 public:
  StereoExtractor(const camera::StereoRig& rig, const StereoExtractorConfig& config = {});

  /// Throws std::invalid_argument when an image is empty, not 8-bit
  /// grayscale, or of another size than the rig's.
  StereoFrame extract(const cv::Mat& left, const cv::Mat& right, double timestamp,
                      ExtractionTimes* times = nullptr);

  const camera::StereoRig& rig() const { return rig_; }

 private:
  camera::StereoRig rig_;
  StereoExtractorConfig config_;
  std::vector<StereoMatch> matchPatches(const std::vector<cv::KeyPoint>& left_keypoints,
                                        const cv::Mat& left, const cv::Mat& right) const;

  std::unique_ptr<FeatureDetector> detector_;
  StereoMatcher matcher_;
  PatchStereoMatcher patch_matcher_;
};

}  // namespace vtr::vision
