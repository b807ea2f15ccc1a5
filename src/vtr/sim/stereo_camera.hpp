#pragma once
// The simulated stereo camera: a rectified pinhole pair (the Bumblebee XB3's
// 0.24 m baseline by default) on a mount T_v_c, with sensor noise and
// optional motion blur (the average of sub-frames rendered along the motion
// during the exposure).
#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::sim {

/// 640x480, fx = fy = 400 (77 degrees horizontal field of view), centred.
camera::StereoRig defaultSimRig();

/// Camera frame (x right, y down, z forward) on the vehicle (x forward, y
/// left, z up): `height` above the ground, `forward` ahead of the axle
/// centre, optical axis pitched down by `tilt_down` radians.
geometry::Transform cameraMount(double height, double forward, double tilt_down);

struct StereoCameraConfig {
  camera::StereoRig rig = defaultSimRig();
  geometry::Transform T_v_c = cameraMount(1.0, 0.3, 12.0 * M_PI / 180.0);
  double noise_sigma = 1.0;    ///< gray levels per pixel
  double exposure_time = 0.0;  ///< seconds; > 0 turns motion blur on
  int blur_subframes = 4;
};

}  // namespace vtr::sim
