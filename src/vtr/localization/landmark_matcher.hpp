#pragma once
// Guided matching of a submap's landmarks into the current stereo frame
// (design.md 4, paper III-B "match descriptors"): every landmark p_m is moved
// into the current camera with the pose prior, p_c = T_c_m p_m, and culled
// when it lies behind the camera, too near or too far, or outside the image
// (plus the search radius). The survivors are the candidates; each is
// compared by Hamming distance with the current features within the search
// radius of its predicted pixel whose disparity is close to the predicted one
// (a grid index keeps this local). A match must be below max_distance, pass
// the ratio test against the second best and be the mutual best (the feature's
// best landmark is this landmark).
#include <vector>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/map/submap.hpp"
#include "vtr/odometry/correspondence.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::localization {

struct LandmarkMatchConfig {
  double search_radius_px = 30.0;
  int max_distance = 64;  ///< Hamming, of 256 bits for ORB
  double ratio = 0.85;    ///< best < ratio * second best
  double min_depth_m = 0.5;
  double max_depth_m = 60.0;
  /// A feature's disparity must be within gate_px + gate_ratio * d_pred of
  /// the predicted disparity d_pred.
  double disparity_gate_px = 3.0;
  double disparity_gate_ratio = 0.3;
  /// Match at most this many candidates, evenly spread over the landmark
  /// list (0 = all): a wide search needs only enough for a robust estimate.
  int max_candidates = 0;
};

struct LandmarkMatches {
  int candidates = 0;  ///< landmarks predicted inside the image (before max_candidates)
  /// ref = landmark index, cur = feature index, p_r = landmark in m,
  /// obs_r = its predicted observation, p_c / obs_c = the current feature.
  std::vector<odometry::Correspondence> correspondences;
};

/// The submap's and the frame's descriptors must have the same width (the
/// caller checks).
LandmarkMatches matchLandmarks(const camera::StereoRig& rig, const map::Submap& submap,
                               const vision::StereoFrame& frame,
                               const geometry::Transform& T_c_m_prior,
                               const LandmarkMatchConfig& config);

}  // namespace vtr::localization
