#pragma once
// Guided matching of a reference frame's features into the current frame:
// each reference point is projected through the motion prior T_c_r and
// matched by Hamming distance to current features within a search radius
// (ratio test, mutual best match, disparity gate).
#include <vector>

#include "vtr/odometry/correspondence.hpp"
#include "vtr/odometry/subpixel_tracker.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::odometry {

/// Which features take part, in both frames (vision::StereoFeature::fill).
enum class FeatureSubset {
  kAll,
  kStrong,  ///< the detector's strongest
  kFill,    ///< the fill of sparse grid cells
};

struct FrameMatchConfig {
  double search_radius_px = 40.0;
  int max_distance = 64;
  double ratio = 0.9;
  double max_depth_m = 80.0;
  FeatureSubset subset = FeatureSubset::kAll;
};

std::vector<Correspondence> matchFrames(const camera::StereoRig& rig,
                                        const vision::StereoFrame& ref,
                                        const vision::StereoFrame& cur,
                                        const geometry::Transform& T_c_r_prior,
                                        const FrameMatchConfig& config);

/// Moves each current observation to where the reference keypoint's patch
/// lies in the current image (subpixel), keeping its disparity, and
/// re-triangulates it. Correspondences that cannot be refined are kept as they
/// are. Returns how many were refined.
int refineCorrespondences(const camera::StereoRig& rig, const cv::Mat& ref_image,
                          const cv::Mat& cur_image, const SubpixelTracker& tracker,
                          std::vector<Correspondence>& correspondences);

}  // namespace vtr::odometry
