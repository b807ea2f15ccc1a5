#pragma once
// The shared front of the teach and repeat pipelines (design.md section 6): a rectified
// stereo pair in, its stereo features and the visual-odometry estimate out, timed.
//
//   left, right, stamp ──> StereoExtractor ──> StereoFrame ──> VisualOdometry ──> TrackedFrame
//
// Both pipelines take a TrackedFrame, so a caller that has its own features and VO (a
// replayed log, a test) and one that has only images are wired the same way.
#include <opencv2/core.hpp>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/odometry/frame_estimate.hpp"
#include "vtr/odometry/odometry_config.hpp"
#include "vtr/odometry/visual_odometry.hpp"
#include "vtr/vision/stereo_extractor.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::navigation {

struct FrontEndConfig {
  vision::StereoExtractorConfig extractor;
  odometry::OdometryConfig odometry;
};

/// One frame through the front end.
struct TrackedFrame {
  vision::StereoFrame frame;
  odometry::FrameEstimate estimate;
  double extract_ms = 0.0;   ///< detection + stereo matching
  double odometry_ms = 0.0;  ///< visual odometry
  /// What image conditioning found and did (vision/image_conditioning.hpp).
  double image_noise = 0.0;  ///< grey levels, left image
  double image_gain = 1.0;
  bool denoised = false;
};

class FrontEnd {
 public:
  FrontEnd(const camera::StereoRig& rig, const FrontEndConfig& config = {});

  /// Throws std::invalid_argument for an empty image, one that is not 8-bit grayscale or
  /// one of another size than the rig's. prior: the motion commanded since the last frame
  /// (visual_odometry.hpp; nullptr: none).
  TrackedFrame process(const cv::Mat& left, const cv::Mat& right, double timestamp,
                       const odometry::MotionPrior* prior = nullptr);

  const camera::StereoRig& rig() const { return extractor_.rig(); }

 private:
  vision::StereoExtractor extractor_;
  odometry::VisualOdometry vo_;
};

}  // namespace vtr::navigation
