#pragma once
// Robust pose of the current camera against map landmarks (design.md 4,
// "robust estimate"). Unlike odometry::estimateMotionRansac, only one side is
// a stereo observation: a landmark p_m has a 3D position but no observation
// in a reference image. Hypotheses are closed-form 3-point rigid fits
// (odometry::fitRigid) of landmark positions p_m to the current triangulated
// points p_c, so T_c_m = argmin sum |p_c - T_c_m p_m|^2 over the sample; they
// are scored by the stereo reprojection error (u, v, uR) of p_m in the current
// frame only. A hypothesis that beats the best so far is refined on its
// inliers (at most local_max_points of them, evenly spread) with the
// one-sided Gauss-Newton refiner (odometry::refinePose with symmetric =
// false) and rescored (LO-RANSAC); scoring stops early once a hypothesis
// cannot beat the best. The number of samples adapts
// to the inlier share seen so far (stop once a clean sample was drawn with
// the given confidence). A rigidity pre-check (pairwise distances of the
// three landmarks and the three current points agree) rejects most bad
// samples before scoring.
#include <random>
#include <vector>

#include "vtr/odometry/correspondence.hpp"

namespace vtr::localization {

struct LandmarkRansacConfig {
  int max_iterations = 300;
  int min_iterations = 30;
  double confidence = 0.999;
  double threshold_px = 3.0;  ///< on |(u, v, uR) residual|
  /// Pairwise distances may differ by tol_m + tol_ratio * distance.
  double rigidity_tol_m = 0.3;
  double rigidity_tol_ratio = 0.15;
  int local_iterations = 5;    ///< Gauss-Newton steps per local optimisation
  int local_max_points = 300;  ///< local optimisation on at most this many inliers (0 = all)
  double cauchy_scale_px = 1.0;
};

struct LandmarkRansacResult {
  geometry::Transform T_c_m = geometry::Transform::Identity();
  std::vector<int> inliers;  ///< indices into the correspondences
  int iterations = 0;        ///< samples drawn
};

/// Indices of correspondences whose landmark p_r reprojects into the current
/// frame through T_c_m within threshold_px (one-sided).
std::vector<int> oneSidedInliers(const camera::StereoRig& rig, const geometry::Transform& T_c_m,
                                 const std::vector<odometry::Correspondence>& cs,
                                 double threshold_px);

/// Best hypothesis; the prior competes with the sampled ones. Inliers are
/// empty when no hypothesis explained at least three correspondences.
LandmarkRansacResult estimateLandmarkPose(const camera::StereoRig& rig,
                                          const std::vector<odometry::Correspondence>& cs,
                                          const geometry::Transform& T_c_m_prior,
                                          const LandmarkRansacConfig& config, std::mt19937& rng);

}  // namespace vtr::localization
