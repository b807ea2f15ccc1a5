#include "vtr/localization/landmark_ransac.hpp"

#include <algorithm>
#include <cmath>

#include "vtr/odometry/motion_ransac.hpp"
#include "vtr/odometry/pose_refiner.hpp"

namespace vtr::localization {
namespace {

using odometry::Correspondence;

bool rigidSample(const Correspondence& a, const Correspondence& b,
                 const LandmarkRansacConfig& cfg) {
  const double d_m = (a.p_r - b.p_r).norm();
  const double d_c = (a.p_c - b.p_c).norm();
  return std::abs(d_m - d_c) <= cfg.rigidity_tol_m + cfg.rigidity_tol_ratio * d_m && d_m > 0.05;
}

// Samples needed to draw one all-inlier triple with the configured confidence.
int iterationsFor(std::size_t inliers, std::size_t n, const LandmarkRansacConfig& cfg) {
  const double w = static_cast<double>(inliers) / static_cast<double>(n);
  const double p_clean = w * w * w;
  if (p_clean >= 1.0 - 1e-12) return cfg.min_iterations;
  if (p_clean <= 1e-12) return cfg.max_iterations;
  const double k = std::log(1.0 - cfg.confidence) / std::log(1.0 - p_clean);
  return std::clamp(static_cast<int>(std::ceil(k)), cfg.min_iterations, cfg.max_iterations);
}

class Search {
 public:
  Search(const camera::StereoRig& rig, const std::vector<Correspondence>& cs,
         const LandmarkRansacConfig& cfg)
      : rig_(rig), cs_(cs), cfg_(cfg) {}

  // Scores T; when it beats the best so far, refines it on (a subsample of)
  // its inliers until the inlier set stops growing. Returns true on a new best.
  bool consider(const geometry::Transform& T) {
    std::vector<int> inliers = inliersIfBetter(T);
    if (inliers.size() <= best_.inliers.size() || inliers.size() < 3) return false;
    best_.T_c_m = T;
    best_.inliers = std::move(inliers);
    const odometry::RefineConfig local{cfg_.local_iterations, cfg_.cauchy_scale_px, false, 1e-10};
    for (int round = 0; round < 3 && best_.inliers.size() >= 6; ++round) {
      const geometry::Transform T_refined =
          odometry::refinePose(rig_, best_.T_c_m, cs_, subsample(best_.inliers), local).T_c_r;
      std::vector<int> refined = oneSidedInliers(rig_, T_refined, cs_, cfg_.threshold_px);
      if (refined.size() < best_.inliers.size()) break;
      const bool grew = refined.size() > best_.inliers.size();
      best_.T_c_m = T_refined;
      best_.inliers = std::move(refined);
      if (!grew) break;
    }
    return true;
  }

  LandmarkRansacResult& best() { return best_; }

 private:
  const camera::StereoRig& rig_;
  const std::vector<Correspondence>& cs_;
  const LandmarkRansacConfig& cfg_;
  LandmarkRansacResult best_;

  // Inliers of T, or an empty set as soon as T cannot beat the best.
  std::vector<int> inliersIfBetter(const geometry::Transform& T) const {
    const double t2 = cfg_.threshold_px * cfg_.threshold_px;
    const std::size_t n = cs_.size(), allowed = n - std::min(n, best_.inliers.size());
    std::vector<int> inliers;
    std::size_t outliers = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (odometry::squaredReprojectionError(rig_, T, cs_[i]) < t2)
        inliers.push_back(static_cast<int>(i));
      else if (++outliers >= allowed)
        return {};
    }
    return inliers;
  }

  // At most local_max_points indices, evenly spread.
  std::vector<int> subsample(const std::vector<int>& inliers) const {
    const std::size_t n = inliers.size(), cap = static_cast<std::size_t>(cfg_.local_max_points);
    if (cap == 0 || n <= cap) return inliers;
    std::vector<int> out(cap);
    for (std::size_t k = 0; k < cap; ++k) out[k] = inliers[k * n / cap];
    return out;
  }
};

}  // namespace

std::vector<int> oneSidedInliers(const camera::StereoRig& rig, const geometry::Transform& T_c_m,
                                 const std::vector<Correspondence>& cs, double threshold_px) {
  const double t2 = threshold_px * threshold_px;
  std::vector<int> inliers;
  inliers.reserve(cs.size());
  for (std::size_t i = 0; i < cs.size(); ++i)
    if (odometry::squaredReprojectionError(rig, T_c_m, cs[i]) < t2)
      inliers.push_back(static_cast<int>(i));
  return inliers;
}

LandmarkRansacResult estimateLandmarkPose(const camera::StereoRig& rig,
                                          const std::vector<Correspondence>& cs,
                                          const geometry::Transform& T_c_m_prior,
                                          const LandmarkRansacConfig& cfg, std::mt19937& rng) {
  Search search(rig, cs, cfg);
  if (cs.size() < 3) return search.best();
  int needed = cfg.max_iterations;
  if (search.consider(T_c_m_prior))
    needed = iterationsFor(search.best().inliers.size(), cs.size(), cfg);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(cs.size()) - 1);
  int it = 0;
  for (; it < needed; ++it) {
    const int i = pick(rng), j = pick(rng), k = pick(rng);
    if (i == j || j == k || i == k) continue;
    if (!rigidSample(cs[i], cs[j], cfg) || !rigidSample(cs[j], cs[k], cfg) ||
        !rigidSample(cs[i], cs[k], cfg))
      continue;
    const auto T =
        odometry::fitRigid({cs[i].p_r, cs[j].p_r, cs[k].p_r}, {cs[i].p_c, cs[j].p_c, cs[k].p_c});
    if (T && search.consider(*T))
      needed = iterationsFor(search.best().inliers.size(), cs.size(), cfg);
  }
  search.best().iterations = it;
  return search.best();
}

}  // namespace vtr::localization
