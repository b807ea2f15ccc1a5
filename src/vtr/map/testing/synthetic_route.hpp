#pragma once
// Test helper (library vtr_map_testing, not installed): synthetic teach data for tests
// and benchmarks, generated on demand so a route of any length costs constant memory.
//
// SyntheticRoute: a vehicle drives a gentle curve over rolling hills at a
// fixed step per frame; landmarks sit every `landmark_spacing_m` along the
// route, `ground_fraction` of them on the ground surface (roll 0, so the
// ground across the path is level) and the rest as clutter above it, beside
// a clear corridor of clear_corridor_m. Frame k
// sees the landmarks between near_m and far_m ahead inside the field of view,
// with exact odometry (o = the first camera frame) and track id = landmark index.
//
// syntheticSubmap: a random, self-consistent submap of a given size.
// syntheticExperience: a random experience of a pass in a submap, the same for the same ids.
#include <cstdint>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"
#include "vtr/map/experience.hpp"
#include "vtr/map/submap.hpp"
#include "vtr/odometry/frame_estimate.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::map::testing {

struct SyntheticRouteConfig {
  double length_m = 50.0;
  double step_m = 0.3;             ///< distance driven per frame
  double curve_amplitude_m = 5.0;  ///< lateral sine of the path (0 = straight)
  double curve_wavelength_m = 60.0;
  double hill_amplitude_m = 1.0;  ///< vertical sine of the ground (0 = flat)
  double hill_wavelength_m = 40.0;
  double landmark_spacing_m = 0.02;
  double ground_fraction = 0.7;
  double lateral_extent_m = 8.0;  ///< landmarks within +-this of the path
  double clear_corridor_m = 2.0;  ///< no clutter closer than this to the path
  double near_m = 1.0;
  double far_m = 20.0;
  double half_fov_tan = 0.8;  ///< |lateral| / forward limit in the camera
  double noise_m = 0.0;       ///< std of the noise added to p_c
  int descriptor_bytes = 32;
  int max_features = 0;  ///< per frame, 0 = no cap
  unsigned seed = 7;
  /// Camera mount: camera 1.2 m up, looking forward (camera z = vehicle x).
  geometry::Transform T_v_c = defaultMount();

  static geometry::Transform defaultMount();
};

struct SyntheticFrame {
  vision::StereoFrame frame;
  odometry::FrameEstimate estimate;
  geometry::Transform T_w_v;  ///< ground truth
};

class SyntheticRoute {
 public:
  explicit SyntheticRoute(const SyntheticRouteConfig& config = {});

  std::size_t frameCount() const;
  SyntheticFrame frame(std::size_t k) const;
  /// frame(k) as `rig` would see it: observations (u, v, uR) projected through the rig,
  /// features outside its image dropped with their descriptor rows.
  SyntheticFrame observedFrame(std::size_t k, const camera::StereoRig& rig) const;

  /// Ground-truth vehicle pose at arc length s (x forward along the path, z up, roll 0).
  geometry::Transform T_w_v(double s) const;
  /// Landmark i in the world frame, and whether it lies on the ground.
  geometry::Vec3 landmark_w(std::uint64_t i) const;
  bool isGround(std::uint64_t i) const;
  /// The descriptor of landmark i (deterministic bytes).
  void descriptor(std::uint64_t i, std::uint8_t* out) const;
  /// Pose of the world in the odometry frame o (the first camera).
  const geometry::Transform& T_o_w() const { return T_o_w_; }
  const SyntheticRouteConfig& config() const { return config_; }

 private:
  SyntheticRouteConfig config_;
  geometry::Transform T_o_w_;
};

/// A random valid submap with `landmarks` landmarks and `poses` reference poses.
Submap syntheticSubmap(SubmapId id, int landmarks, int poses = 11, unsigned seed = 1);

/// A random valid experience of `pass` in `submap` with `landmarks` landmarks (32-byte
/// descriptors), determined by the ids and `seed`; created_utc left empty.
SubmapExperience syntheticExperience(SubmapId submap, PassId pass, int landmarks,
                                     unsigned seed = 1);

}  // namespace vtr::map::testing
