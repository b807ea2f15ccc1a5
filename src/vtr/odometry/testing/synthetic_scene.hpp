#pragma once
// Synthetic stereo scenes for odometry tests: random landmarks with fixed
// random binary descriptors, observed by a rectified rig at given poses.
#include <random>
#include <vector>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/odometry/correspondence.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::odometry::testing {

inline camera::StereoRig testRig() { return {500.0, 500.0, 320.0, 240.0, 0.24, 640, 480}; }

struct Scene {
  std::vector<geometry::Vec3> p_w;  ///< landmarks in the world
  cv::Mat descriptors;              ///< one 32-byte row per landmark
};

inline Scene makeScene(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(-12, 12), y(-3, 1.5), z(2, 40);
  Scene s;
  s.descriptors.create(n, 32, CV_8U);
  cv::RNG cvrng(seed);
  cvrng.fill(s.descriptors, cv::RNG::UNIFORM, 0, 256);
  for (int i = 0; i < n; ++i) s.p_w.emplace_back(x(rng), y(rng), z(rng));
  return s;
}

/// The stereo frame seen from T_w_c, with pixel noise sigma_px; landmark_of, when given,
/// receives the scene landmark of each feature.
inline vision::StereoFrame observe(const Scene& s, const camera::StereoRig& rig,
                                   const geometry::Transform& T_w_c, double sigma_px,
                                   std::mt19937& rng, std::vector<int>* landmark_of = nullptr) {
  std::normal_distribution<double> noise(0.0, sigma_px);
  vision::StereoFrame f;
  std::vector<int> rows;
  const geometry::Transform T_c_w = T_w_c.inverse();
  for (std::size_t i = 0; i < s.p_w.size(); ++i) {
    const geometry::Vec3 p_c = T_c_w * s.p_w[i];
    if (p_c.z() < 1.0) continue;
    camera::StereoObservation o = camera::project(rig, p_c);
    if (o.u < 5 || o.v < 5 || o.u > rig.width - 5 || o.v > rig.height - 5 || o.d < 1) continue;
    o.u += noise(rng);
    o.v += noise(rng);
    o.d += noise(rng);
    vision::StereoFeature feat;
    feat.obs = o;
    feat.p_c = camera::triangulate(rig, o);
    feat.cov_c = camera::triangulationCovariance(rig, o, std::max(sigma_px, 0.1));
    f.features.push_back(feat);
    rows.push_back(int(i));
  }
  f.descriptors.create(int(rows.size()), 32, CV_8U);
  for (std::size_t k = 0; k < rows.size(); ++k)
    s.descriptors.row(rows[k]).copyTo(f.descriptors.row(int(k)));
  if (landmark_of) *landmark_of = rows;
  return f;
}

}  // namespace vtr::odometry::testing
