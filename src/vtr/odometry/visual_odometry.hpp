#pragma once
// Stereo visual odometry on StereoFrames (frame to keyframe).
//
// Each frame's features are matched against the reference keyframe's with a
// search window from the constant-velocity motion prior; 3-point RANSAC on
// 3D-2D stereo correspondences gives an outlier-free set; Gauss-Newton on the
// stereo reprojection error (u, v, uR) with a Cauchy loss refines the motion.
// A bad frame (few matches, failed RANSAC) is reported and predicted through.
//
// Given the motion the vehicle was commanded to make (motion_prior.hpp), the search is
// centred on it instead of on constant velocity, and a fit is refused when it disagrees with
// it beyond its tolerances or when its inliers bunch in a corner of the image: that frame is
// predicted by the command, so an estimate never jumps where the vehicle cannot have gone.
#include <memory>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/odometry/frame_estimate.hpp"
#include "vtr/odometry/motion_prior.hpp"
#include "vtr/odometry/odometry_config.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::odometry {

class VisualOdometry {
 public:
  VisualOdometry(const camera::StereoRig& rig, const OdometryConfig& config = {});
  ~VisualOdometry();
  VisualOdometry(VisualOdometry&&) noexcept;
  VisualOdometry& operator=(VisualOdometry&&) noexcept;

  /// Processes the next frame of the sequence. prior: the commanded motion since the last
  /// frame (nullptr: none, constant velocity).
  FrameEstimate process(const vision::StereoFrame& frame, const MotionPrior* prior = nullptr);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace vtr::odometry
