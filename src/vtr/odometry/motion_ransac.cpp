#include "vtr/odometry/motion_ransac.hpp"

#include <Eigen/SVD>

#include "vtr/odometry/pose_refiner.hpp"

namespace vtr::odometry {

std::optional<geometry::Transform> fitRigid(const std::vector<geometry::Vec3>& p_a,
                                            const std::vector<geometry::Vec3>& p_b) {
  const std::size_t n = p_a.size();
  if (n < 3 || p_b.size() != n) return std::nullopt;
  geometry::Vec3 mean_a = geometry::Vec3::Zero(), mean_b = geometry::Vec3::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    mean_a += p_a[i];
    mean_b += p_b[i];
  }
  mean_a /= double(n);
  mean_b /= double(n);
  geometry::Mat3 S = geometry::Mat3::Zero();
  for (std::size_t i = 0; i < n; ++i) S += (p_b[i] - mean_b) * (p_a[i] - mean_a).transpose();
  const Eigen::JacobiSVD<geometry::Mat3> svd(S, Eigen::ComputeFullU | Eigen::ComputeFullV);
  if (svd.singularValues()(1) < 1e-9 * std::max(1.0, svd.singularValues()(0)))
    return std::nullopt;  // collinear points
  geometry::Mat3 D = geometry::Mat3::Identity();
  if ((svd.matrixU() * svd.matrixV().transpose()).determinant() < 0) D(2, 2) = -1;
  const geometry::Mat3 C = svd.matrixU() * D * svd.matrixV().transpose();
  return geometry::makeTransform(C, mean_b - C * mean_a);
}

std::optional<RansacResult> estimateMotionRansac(const camera::StereoRig& rig,
                                                 const std::vector<Correspondence>& cs,
                                                 const std::optional<geometry::Transform>& prior,
                                                 const RansacConfig& cfg, std::mt19937& rng) {
  if (static_cast<int>(cs.size()) < std::max(3, cfg.min_inliers)) return std::nullopt;
  RansacResult best{geometry::Transform::Identity(), {}};
  // Locally optimised RANSAC: a hypothesis that beats the best so far is
  // refined on its inliers and scored again, since a three-point fit from
  // noisy stereo depths is only roughly right.
  const RefineConfig local{5, cfg.threshold_px, true, 1e-8};
  auto consider = [&](const geometry::Transform& T) {
    std::vector<int> inliers = inlierIndices(rig, T, cs, cfg.threshold_px);
    if (inliers.size() <= best.inliers.size() || inliers.size() < 6) return;
    best = {T, std::move(inliers)};
    for (int round = 0; round < 3; ++round) {
      const geometry::Transform T_refined =
          refinePose(rig, best.T_c_r, cs, best.inliers, local).T_c_r;
      std::vector<int> refined = inlierIndices(rig, T_refined, cs, cfg.threshold_px);
      if (refined.size() < best.inliers.size()) break;
      best = {T_refined, std::move(refined)};
    }
  };
  if (prior) consider(*prior);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(cs.size()) - 1);
  std::vector<geometry::Vec3> a(3), b(3);
  for (int it = 0; it < cfg.iterations; ++it) {
    const int i = pick(rng), j = pick(rng), k = pick(rng);
    if (i == j || j == k || i == k) continue;
    a = {cs[i].p_r, cs[j].p_r, cs[k].p_r};
    b = {cs[i].p_c, cs[j].p_c, cs[k].p_c};
    if (const auto T = fitRigid(a, b)) consider(*T);
  }
  if (static_cast<int>(best.inliers.size()) < cfg.min_inliers) return std::nullopt;
  return best;
}

}  // namespace vtr::odometry
