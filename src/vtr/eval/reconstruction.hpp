#pragma once
// The teach's global reconstruction against ground truth, the paper's Fig. 6 (Furgale &
// Barfoot 2010): the submaps chained through their edges drift away from the true route
// ("flying a kilometer into the air") while the rover, which only ever uses one submap,
// still follows it. Both tracks start at the first true pose:
//
//   p_w_est(k) = T_w_v(0) * T_v0_v(k) * 0       (the chain, anchored at the truth)
//   error(k)   = |p_w_est(k) - p_w_true(k)|
#include <vector>

#include "vtr/geometry/se3.hpp"

namespace vtr::eval {

/// One pose of the chain and the true pose at the same time.
struct ChainPair {
  geometry::Transform T_v0_v_est = geometry::Transform::Identity();  ///< from the chain
  geometry::Transform T_w_v_true = geometry::Transform::Identity();  ///< ground truth
};

/// Both tracks in the world frame, with distance along the true one.
struct Reconstruction {
  std::vector<geometry::Vec3> p_w_est, p_w_true;
  std::vector<double> distance_m;     ///< along the true track
  std::vector<double> error_m;        ///< |p_w_est - p_w_true| per pose
  double length_m = 0.0;              ///< true track length
  double final_error_m = 0.0;         ///< at the last pose
  double final_error_percent = 0.0;   ///< of length_m (0 for a track without length)
  double final_height_error_m = 0.0;  ///< z of the chain minus true z at the last pose
};

/// Anchors the chain at the first true pose and measures it. Throws std::invalid_argument
/// for fewer than 2 pairs.
Reconstruction compareReconstruction(const std::vector<ChainPair>& pairs);

}  // namespace vtr::eval
