#pragma once
// Gauss-Newton refinement of the relative motion T_c_r by minimising the
// stereo reprojection error (u, v, uR) of reference points in the current
// frame and of current points in the reference frame, under a Cauchy loss
// (iteratively reweighted least squares). Own implementation: a 6x6 normal
// system per iteration is far cheaper than a general solver (measured in
// docs/benchmarks.md).
#include <vector>

#include "vtr/odometry/correspondence.hpp"

namespace vtr::odometry {

struct RefineConfig {
  int iterations = 10;
  double cauchy_scale_px = 1.0;
  bool symmetric = true;  ///< also reproject current points into the reference
  double convergence_step = 1e-8;
};

struct RefineResult {
  geometry::Transform T_c_r;
  double rms_px = 0.0;  ///< RMS of per-point reprojection error at the end
  int iterations = 0;
};

RefineResult refinePose(const camera::StereoRig& rig, const geometry::Transform& T_c_r_initial,
                        const std::vector<Correspondence>& correspondences,
                        const std::vector<int>& indices, const RefineConfig& config);

}  // namespace vtr::odometry
