#pragma once
// A feature seen in a reference frame r and the current frame c, each with its
// stereo observation and triangulated point.
#include <vector>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::odometry {

struct Correspondence {
  int ref = -1;  ///< feature index in the reference frame
  int cur = -1;  ///< feature index in the current frame
  geometry::Vec3 p_r;
  camera::StereoObservation obs_r;
  geometry::Vec3 p_c;
  camera::StereoObservation obs_c;
};

/// Squared stereo reprojection error (u, v, uR) of p_r seen from c via T_c_r.
double squaredReprojectionError(const camera::StereoRig& rig, const geometry::Transform& T_c_r,
                                const Correspondence& c);

/// Indices of correspondences whose reprojection error in both directions
/// (r into c and c into r) is below threshold_px.
std::vector<int> inlierIndices(const camera::StereoRig& rig, const geometry::Transform& T_c_r,
                               const std::vector<Correspondence>& correspondences,
                               double threshold_px);

}  // namespace vtr::odometry
