#pragma once
// Synthetic submaps and frames for localization tests and benchmarks: the
// random landmark scene of odometry/testing (landmarks with random binary
// descriptors) stored as a submap with m = the scene's world frame, observed
// from known camera poses T_m_c.
#include <memory>
#include <random>

#include "vtr/geometry/rotations.hpp"
#include "vtr/map/submap.hpp"
#include "vtr/odometry/testing/synthetic_scene.hpp"

namespace vtr::localization::testing {

using odometry::testing::makeScene;
using odometry::testing::Scene;
using odometry::testing::testRig;

inline std::shared_ptr<map::Submap> submapFromScene(const Scene& scene, map::SubmapId id = {3}) {
  auto submap = std::make_shared<map::Submap>();
  submap->id = id;
  submap->landmarks_m.resize(3, static_cast<int>(scene.p_w.size()));
  for (std::size_t i = 0; i < scene.p_w.size(); ++i)
    submap->landmarks_m.col(static_cast<int>(i)) = scene.p_w[i].cast<float>();
  submap->descriptors = scene.descriptors.clone();
  submap->observations.assign(scene.p_w.size(), 2);
  return submap;
}

/// The frame seen from T_m_c with pixel noise sigma_px (u, v and d).
inline vision::StereoFrame observe(const Scene& scene, const geometry::Transform& T_m_c,
                                   double sigma_px, unsigned seed) {
  std::mt19937 rng(seed);
  return odometry::testing::observe(scene, testRig(), T_m_c, sigma_px, rng);
}

/// Replaces the descriptors of `fraction` of the features (chosen at random)
/// with random bytes: an appearance change.
inline void changeDescriptors(vision::StereoFrame& frame, double fraction, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution change(fraction);
  std::uniform_int_distribution<int> byte(0, 255);
  for (int r = 0; r < frame.descriptors.rows; ++r) {
    if (!change(rng)) continue;
    for (int c = 0; c < frame.descriptors.cols; ++c)
      frame.descriptors.at<std::uint8_t>(r, c) = static_cast<std::uint8_t>(byte(rng));
  }
}

/// Flips `bits` random bits of every descriptor (sensor noise, viewpoint).
inline void flipDescriptorBits(vision::StereoFrame& frame, int bits, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> bit(0, frame.descriptors.cols * 8 - 1);
  for (int r = 0; r < frame.descriptors.rows; ++r) {
    for (int k = 0; k < bits; ++k) {
      const int b = bit(rng);
      frame.descriptors.at<std::uint8_t>(r, b / 8) ^= static_cast<std::uint8_t>(1u << (b % 8));
    }
  }
}

/// T_m_c moved by `metres` along a fixed oblique direction and rotated by
/// `degrees` about a fixed oblique axis (both in the camera frame).
inline geometry::Transform offsetPose(const geometry::Transform& T_m_c, double metres,
                                      double degrees) {
  const geometry::Vec3 direction = geometry::Vec3(1.0, -0.3, 0.5).normalized();
  const geometry::Vec3 axis = geometry::Vec3(0.2, 1.0, -0.1).normalized();
  const geometry::Mat3 C = geometry::expSO3(axis * degrees * M_PI / 180.0);
  return T_m_c * geometry::makeTransform(C, direction * metres);
}

/// A camera pose a little ahead of the scene origin, turned slightly.
inline geometry::Transform truePose() {
  return geometry::makeTransform(geometry::expSO3({0.01, 0.05, -0.02}), {0.3, -0.05, 1.0});
}

}  // namespace vtr::localization::testing
