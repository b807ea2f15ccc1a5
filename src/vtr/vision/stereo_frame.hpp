#pragma once
// StereoFrame: the unit that odometry, teach and repeat consume. One rectified
// stereo pair reduced to stereo-matched keypoints, each with a descriptor, a
// stereo observation (uL, v, d) and a 3D point in the left camera frame.
#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::vision {

/// kOrb: ORB with each keypoint's intensity-centroid orientation (rotation invariant);
/// kOrbUpright: the same keypoints described at angle 0, which survives a moving sun far
/// better (the orientation of a patch swings with its shading) and suits a camera that
/// hardly rolls between teach and repeat. Maps record which one they were taught with.
enum class FeatureType : std::uint8_t { kOrb = 0, kOrbUpright = 1 };

const char* toString(FeatureType type);

struct StereoFeature {
  camera::StereoObservation obs;                  ///< left pixel and disparity (subpixel)
  geometry::Vec3 p_c = geometry::Vec3::Zero();    ///< triangulated point, left camera frame
  geometry::Mat3 cov_c = geometry::Mat3::Zero();  ///< covariance of p_c (m^2), first order
  float response = 0.0f;                          ///< detector score
  std::uint8_t octave = 0;                        ///< pyramid level the keypoint came from
  /// Found by the fill of a sparse grid cell (cell_fill.hpp), not among the detector's
  /// strongest: weaker corners, used for tracks and localization, not for VO's motion.
  bool fill = false;
};

struct StereoFrame {
  double timestamp = 0.0;  ///< seconds
  FeatureType feature_type = FeatureType::kOrbUpright;
  std::vector<StereoFeature> features;
  /// One row per feature; CV_8U (binary, Hamming distance) for ORB.
  cv::Mat descriptors;
  /// The rectified left image (reference counted, not copied; a borrowed buffer, which
  /// cv::Mat cannot keep alive, is copied), for subpixel refinement of matches; may be empty.
  cv::Mat left_image;

  std::size_t size() const { return features.size(); }
};

}  // namespace vtr::vision
