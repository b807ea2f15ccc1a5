#include "vtr/navigation/tracked_matches.hpp"

#include <gtest/gtest.h>

namespace vtr::navigation {
namespace {

using localization::CarriedMatch;
using localization::LocalizationResult;
using odometry::TrackId;

std::vector<TrackId> ids(std::initializer_list<std::uint64_t> values) {
  std::vector<TrackId> out;
  for (std::uint64_t v : values) out.push_back(TrackId{v});
  return out;
}

geometry::Vec3 at(int landmark) { return {0.1 * landmark, 1.0, 5.0}; }

LocalizationResult localizedWith(std::vector<int> features, std::vector<int> landmarks) {
  LocalizationResult r;
  r.localized = true;
  r.inlier_features = std::move(features);
  r.inlier_landmarks = std::move(landmarks);
  for (int j : r.inlier_landmarks) r.inlier_points_m.push_back(at(j));
  return r;
}

CarriedMatch pair(int feature, int landmark) { return {feature, landmark, at(landmark)}; }

TEST(TrackedMatches, InliersOfALocalizedFrameAreCarriedToTheFeaturesContinuingTheirTracks) {
  TrackedMatches tm;
  EXPECT_TRUE(tm.carried(ids({1, 2, 3})).empty());
  tm.update(ids({10, 11, 12, 13}), localizedWith({0, 2, 3}, {100, 102, 103}));
  EXPECT_EQ(tm.size(), 3u);
  // The next frame: track 12 is now feature 0, 10 is feature 2, 11 (not an inlier) and
  // 13 (lost) are gone, 20 is new.
  const std::vector<CarriedMatch> c = tm.carried(ids({12, 20, 10, 11}));
  EXPECT_EQ(c, (std::vector<CarriedMatch>{pair(0, 102), pair(2, 100)}));
}

TEST(TrackedMatches, AFrameNotLocalizedKeepsThePairsWhoseTracksGoOn) {
  TrackedMatches tm;
  tm.update(ids({10, 11, 12}), localizedWith({0, 1, 2}, {100, 101, 102}));
  LocalizationResult failed;  // not localized, its inliers (if any) are not trusted
  failed.inlier_features = {0};
  failed.inlier_landmarks = {555};
  failed.inlier_points_m = {at(555)};
  tm.update(ids({11, 30, 12}), failed);
  EXPECT_EQ(tm.carried(ids({12, 11, 10})), (std::vector<CarriedMatch>{pair(0, 102), pair(1, 101)}));
  EXPECT_EQ(tm.size(), 2u);  // track 10 ended
}

TEST(TrackedMatches, ALocalizedFrameReplacesThePairsItDidNotConfirm) {
  TrackedMatches tm;
  tm.update(ids({10, 11}), localizedWith({0, 1}, {100, 101}));
  // Localized again: track 11's pair was not among its inliers (an outlier now).
  tm.update(ids({10, 11, 12}), localizedWith({0, 2}, {100, 107}));
  EXPECT_EQ(tm.carried(ids({10, 11, 12})), (std::vector<CarriedMatch>{pair(0, 100), pair(2, 107)}));
}

TEST(TrackedMatches, AcrossAHandoffThePositionsMoveIntoTheNewSubmapFrame) {
  TrackedMatches tm;
  tm.update(ids({10, 11}), localizedWith({0, 1}, {100, 101}));
  tm.forgetLandmarkIndices();  // another experience selection: same frame, other indices
  std::vector<CarriedMatch> c = tm.carried(ids({10}));
  ASSERT_EQ(c.size(), 1u);
  EXPECT_EQ(c[0].landmark, -1);
  EXPECT_TRUE(c[0].p_m.isApprox(at(100)));
  geometry::Transform T_mnew_mold = geometry::Transform::Identity();
  T_mnew_mold.translation() = geometry::Vec3(-2.5, 0.0, 0.1);
  tm.moveTo(T_mnew_mold);
  c = tm.carried(ids({11, 10}));
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].feature, 0);
  EXPECT_EQ(c[0].landmark, -1);
  EXPECT_TRUE(c[0].p_m.isApprox(at(101) + geometry::Vec3(-2.5, 0.0, 0.1)));
}

TEST(TrackedMatches, ResetAndBadIndicesLeaveNothingCarried) {
  TrackedMatches tm;
  tm.update(ids({10, 11}), localizedWith({0, 5, -1}, {100, 101, 102}));
  EXPECT_EQ(tm.size(), 1u);  // features 5 and -1 do not exist in that frame
  tm.reset();
  EXPECT_EQ(tm.size(), 0u);
  EXPECT_TRUE(tm.carried(ids({10, 11})).empty());
}

}  // namespace
}  // namespace vtr::navigation
