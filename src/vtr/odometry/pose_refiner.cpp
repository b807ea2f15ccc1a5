#include "vtr/odometry/pose_refiner.hpp"

#include <cmath>

namespace vtr::odometry {
namespace {

using geometry::Mat3;
using geometry::Mat6;
using geometry::Vec3;
using geometry::Vec6;
using Jac36 = Eigen::Matrix<double, 3, 6>;

// Residual (u, v, uR) and its Jacobian with respect to the point p.
void projectWithJacobian(const camera::StereoRig& rig, const Vec3& p, Vec3& pred, Mat3& J) {
  const double iz = 1.0 / p.z();
  const double iz2 = iz * iz;
  pred << rig.fx * p.x() * iz + rig.cx, rig.fy * p.y() * iz + rig.cy,
      rig.fx * (p.x() - rig.baseline) * iz + rig.cx;
  J << rig.fx * iz, 0, -rig.fx * p.x() * iz2, 0, rig.fy * iz, -rig.fy * p.y() * iz2, rig.fx * iz, 0,
      -rig.fx * (p.x() - rig.baseline) * iz2;
}

Vec3 measured(const camera::StereoObservation& o) { return {o.u, o.v, o.u - o.d}; }

struct Accumulator {
  Mat6 H = Mat6::Zero();
  Vec6 g = Vec6::Zero();
  double sq = 0.0;
  int n = 0;
  void add(const Vec3& r, const Jac36& J, double scale2) {
    const double e2 = r.squaredNorm();
    const double w = 1.0 / (1.0 + e2 / scale2);
    H.noalias() += w * J.transpose() * J;
    g.noalias() += w * J.transpose() * r;
    sq += e2;
    ++n;
  }
};

Accumulator linearize(const camera::StereoRig& rig, const geometry::Transform& T_c_r,
                      const std::vector<Correspondence>& cs, const std::vector<int>& idx,
                      const RefineConfig& cfg) {
  Accumulator acc;
  const double scale2 = cfg.cauchy_scale_px * cfg.cauchy_scale_px;
  const geometry::Transform T_r_c = T_c_r.inverse();
  Vec3 pred;
  Mat3 Jp;
  Jac36 Jxi;
  for (int i : idx) {
    const Correspondence& c = cs[i];
    // Reference point into the current frame; left perturbation of T_c_r.
    const Vec3 p_c = T_c_r * c.p_r;
    if (p_c.z() > 1e-3) {
      projectWithJacobian(rig, p_c, pred, Jp);
      Jxi << Mat3::Identity(), -geometry::skew(p_c);
      acc.add(pred - measured(c.obs_c), Jp * Jxi, scale2);
    }
    if (!cfg.symmetric) continue;
    // Current point into the reference frame: p_r = T_r_c exp(-xi) p_c.
    const Vec3 p_r = T_r_c * c.p_c;
    if (p_r.z() > 1e-3) {
      projectWithJacobian(rig, p_r, pred, Jp);
      Jxi << Mat3::Identity(), -geometry::skew(c.p_c);
      acc.add(pred - measured(c.obs_r), -Jp * T_r_c.linear() * Jxi, scale2);
    }
  }
  return acc;
}

}  // namespace

RefineResult refinePose(const camera::StereoRig& rig, const geometry::Transform& T_c_r_initial,
                        const std::vector<Correspondence>& cs, const std::vector<int>& idx,
                        const RefineConfig& cfg) {
  RefineResult result{T_c_r_initial, 0.0, 0};
  for (int it = 0; it < cfg.iterations; ++it) {
    const Accumulator acc = linearize(rig, result.T_c_r, cs, idx, cfg);
    if (acc.n < 6) break;
    const Vec6 step = acc.H.ldlt().solve(-acc.g);
    if (!step.allFinite()) break;
    result.T_c_r = geometry::normalized(geometry::expSE3(step) * result.T_c_r);
    result.iterations = it + 1;
    if (step.squaredNorm() < cfg.convergence_step) break;
  }
  const Accumulator final_acc = linearize(rig, result.T_c_r, cs, idx, cfg);
  result.rms_px = final_acc.n > 0 ? std::sqrt(final_acc.sq / final_acc.n) : 0.0;
  return result;
}

}  // namespace vtr::odometry
