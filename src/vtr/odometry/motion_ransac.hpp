#pragma once
// Robust relative motion from stereo correspondences: 3-point RANSAC with
// closed-form 3D-3D hypotheses (Kabsch/Horn on three triangulated point
// pairs), scored by stereo reprojection error in both frames, each new best
// hypothesis refined on its inliers (LO-RANSAC).
//
// Why 3D-3D and not P3P: both frames carry stereo depth, the 3-point rigid fit
// is a single SVD with no root finding and no ambiguity (P3P gives up to four
// solutions), and scoring in image space keeps the inlier test honest about
// the depth noise of far points.
#include <optional>
#include <random>
#include <vector>

#include "vtr/odometry/correspondence.hpp"

namespace vtr::odometry {

struct RansacConfig {
  int iterations = 100;
  double threshold_px = 2.0;
  int min_inliers = 12;
  unsigned seed = 42;
};

struct RansacResult {
  geometry::Transform T_c_r;
  std::vector<int> inliers;
};

/// Rigid transform T_b_a minimising sum |p_b - T_b_a p_a|^2 (no scale).
std::optional<geometry::Transform> fitRigid(const std::vector<geometry::Vec3>& p_a,
                                            const std::vector<geometry::Vec3>& p_b);

/// Best hypothesis (the prior, if given, competes with the sampled ones), or
/// nothing when fewer than min_inliers agree.
std::optional<RansacResult> estimateMotionRansac(const camera::StereoRig& rig,
                                                 const std::vector<Correspondence>& cs,
                                                 const std::optional<geometry::Transform>& prior,
                                                 const RansacConfig& config, std::mt19937& rng);

}  // namespace vtr::odometry
