#pragma once
// Tuning of visual odometry, with the defaults used everywhere.

namespace vtr::odometry {

struct OdometryConfig {
  /// Search radius (px) around the motion-prior prediction when matching.
  double search_radius_px = 40.0;
  /// Wider radius used when the prior failed (after a predicted frame).
  double search_radius_lost_px = 120.0;
  /// Maximum Hamming distance of a descriptor match.
  int max_descriptor_distance = 80;
  /// Best/second-best distance ratio for a unique match.
  double match_ratio = 0.9;
  /// RANSAC: iterations and inlier threshold (px, on left and right images).
  int ransac_iterations = 100;
  double ransac_threshold_px = 3.0;
  /// Fewest inliers for a frame to count as tracked.
  int min_inliers = 12;
  /// Gauss-Newton iterations and Cauchy loss scale (px).
  int refine_iterations = 10;
  double cauchy_scale_px = 1.0;
  /// Keyframe policy: keep the keyframe while motion is below these and
  /// enough of its features are still matched.
  /// (A slow rover moves a few cm per frame: chaining every frame would add
  /// the noise of each tiny step; a car moves ~1 m and makes every frame a keyframe.)
  double keyframe_min_translation_m = 0.25;
  double keyframe_min_rotation_deg = 3.0;
  double keyframe_min_match_fraction = 0.3;
  /// With a motion prior (the command): a fit whose inliers cover fewer cells than this of
  /// a 4 x 4 grid over the image is too poorly constrained to trust and is predicted through
  /// by the prior. (Without one there is nothing better than the fit to go by: it is kept.)
  int min_inlier_cells = 3;
  /// Points farther than this (depth, m) are not used for motion estimation.
  double max_depth_m = 80.0;
  /// Refine matched positions to subpixel against the keyframe image (KLT).
  bool subpixel_refinement = true;
  unsigned random_seed = 42;
};

}  // namespace vtr::odometry
