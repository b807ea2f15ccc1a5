#include "vtr/localization/landmark_matcher.hpp"

#include <gtest/gtest.h>

#include "vtr/localization/feature_grid.hpp"
#include "vtr/localization/testing/synthetic_map.hpp"
#include "vtr/vision/hamming.hpp"

namespace vtr::localization {
namespace {

using namespace vtr::localization::testing;

TEST(FeatureGrid, FindsExactlyTheFeaturesWithinTheRadius) {
  const Scene scene = makeScene(2000, 2);
  const vision::StereoFrame frame = observe(scene, truePose(), 0.0, 1);
  const FeatureGrid grid(frame, 640, 480, 25.0);
  for (const auto& [u, v, radius] : {std::tuple{100.0, 100.0, 30.0},
                                     {620.0, 470.0, 60.0},
                                     {-10.0, 240.0, 40.0},
                                     {320.0, 240.0, 7.0}}) {
    std::size_t expected = 0, found = 0;
    for (const auto& f : frame.features) expected += std::hypot(f.obs.u - u, f.obs.v - v) <= radius;
    grid.forEachWithin(u, v, radius, [&](const FeatureGrid::Entry&) { ++found; });
    EXPECT_EQ(found, expected) << u << " " << v << " " << radius;
  }
}

TEST(LandmarkMatcher, MatchesVisibleLandmarksToTheirOwnFeatures) {
  const Scene scene = makeScene(3000, 2);
  const auto submap = submapFromScene(scene);
  const vision::StereoFrame frame = observe(scene, truePose(), 0.3, 1);
  const LandmarkMatches m =
      matchLandmarks(testRig(), *submap, frame, offsetPose(truePose(), 0.05, 0.5).inverse(), {});
  EXPECT_GT(m.candidates, static_cast<int>(frame.size()) * 9 / 10);
  EXPECT_GT(m.correspondences.size(), frame.size() * 9 / 10);
  for (const auto& c : m.correspondences) {
    EXPECT_EQ(
        vision::hammingDistance(submap->descriptors.ptr(c.ref), frame.descriptors.ptr(c.cur), 32),
        0);
    EXPECT_TRUE(c.p_r.isApprox(scene.p_w[static_cast<std::size_t>(c.ref)], 1e-5));
  }
}

TEST(LandmarkMatcher, CullsLandmarksBehindAndBeyondMaxDepth) {
  const Scene scene = makeScene(1000, 2);  // z in [2, 40] in m
  const auto submap = submapFromScene(scene);
  const vision::StereoFrame frame = observe(scene, geometry::Transform::Identity(), 0.0, 1);
  const geometry::Transform turned_back =
      geometry::makeTransform(geometry::expSO3({0.0, M_PI, 0.0}), geometry::Vec3::Zero());
  EXPECT_EQ(matchLandmarks(testRig(), *submap, frame, turned_back, {}).candidates, 0);
  LandmarkMatchConfig near;
  near.max_depth_m = 10.0;
  const LandmarkMatches m =
      matchLandmarks(testRig(), *submap, frame, geometry::Transform::Identity(), near);
  EXPECT_GT(m.candidates, 0);
  for (const auto& c : m.correspondences) EXPECT_LE(c.p_r.z(), 10.0 + 1e-4);
}

}  // namespace
}  // namespace vtr::localization
