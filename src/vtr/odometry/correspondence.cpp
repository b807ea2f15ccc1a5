#include "vtr/odometry/correspondence.hpp"

namespace vtr::odometry {
namespace {

double squaredError(const camera::StereoRig& rig, const geometry::Vec3& p,
                    const camera::StereoObservation& obs) {
  if (p.z() <= 1e-3) return 1e12;
  const camera::StereoObservation pred = camera::project(rig, p);
  const double du = pred.u - obs.u;
  const double dv = pred.v - obs.v;
  const double dr = (pred.u - pred.d) - (obs.u - obs.d);
  return du * du + dv * dv + dr * dr;
}

}  // namespace

double squaredReprojectionError(const camera::StereoRig& rig, const geometry::Transform& T_c_r,
                                const Correspondence& c) {
  return squaredError(rig, T_c_r * c.p_r, c.obs_c);
}

std::vector<int> inlierIndices(const camera::StereoRig& rig, const geometry::Transform& T_c_r,
                               const std::vector<Correspondence>& correspondences,
                               double threshold_px) {
  const double t2 = threshold_px * threshold_px;
  const geometry::Transform T_r_c = T_c_r.inverse();
  std::vector<int> inliers;
  inliers.reserve(correspondences.size());
  for (std::size_t i = 0; i < correspondences.size(); ++i) {
    const Correspondence& c = correspondences[i];
    if (squaredError(rig, T_c_r * c.p_r, c.obs_c) < t2 &&
        squaredError(rig, T_r_c * c.p_c, c.obs_r) < t2) {
      inliers.push_back(static_cast<int>(i));
    }
  }
  return inliers;
}

}  // namespace vtr::odometry
