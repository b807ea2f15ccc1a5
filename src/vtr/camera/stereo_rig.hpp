#pragma once
// A rectified stereo rig: both cameras share the intrinsics (fx, fy, cx, cy),
// the right camera sits `baseline` metres along the left camera's +x axis, and
// images are `width` x `height` pixels. Camera frame: x right, y down, z forward.
#include <optional>
#include <string>

#include "vtr/geometry/se3.hpp"

namespace vtr::camera {

struct StereoRig {
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
  double baseline = 0.0;  ///< metres, > 0
  int width = 0;
  int height = 0;

  /// f * b, disparity of a point at depth z is fb / z.
  double fb() const { return fx * baseline; }
};

/// Limits of a usable rig: a baseline under 1 mm gives no depth, a focal length over
/// 100000 px or a side over 100000 px is a typo.
inline constexpr double kMinBaselineM = 1e-3;
inline constexpr double kMaxFocalPx = 1e5;
inline constexpr int kMaxImageSidePx = 100000;

/// Describes what is wrong with a rig ("baseline must be > 0, got 0"), or
/// nothing when it is usable: every number finite and within the limits above, the
/// principal point inside the image.
std::optional<std::string> validationError(const StereoRig& rig);

/// Throws std::invalid_argument naming `source` when the rig is unusable.
void validateOrThrow(const StereoRig& rig, const std::string& source);

/// Two rigs describe the same camera within a relative tolerance.
bool sameRig(const StereoRig& a, const StereoRig& b, double relative_tolerance = 1e-3);

/// Stereo observation of a 3D point: left pixel (u, v) and disparity d = uL - uR.
struct StereoObservation {
  double u = 0.0;
  double v = 0.0;
  double d = 0.0;
};

/// Projects p_c (camera frame, z > 0) to a stereo observation.
StereoObservation project(const StereoRig& rig, const geometry::Vec3& p_c);

/// Triangulates a stereo observation (d > 0) to a point in the camera frame.
geometry::Vec3 triangulate(const StereoRig& rig, const StereoObservation& obs);

/// First-order covariance of the triangulated point given pixel noise sigma_px
/// on u, v and uR (so disparity noise sqrt(2) sigma_px).
geometry::Mat3 triangulationCovariance(const StereoRig& rig, const StereoObservation& obs,
                                       double sigma_px);

}  // namespace vtr::camera
