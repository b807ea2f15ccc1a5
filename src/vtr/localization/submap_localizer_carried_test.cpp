// Matches carried from earlier frames (CarriedMatch) beside the descriptor matches.
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <set>

#include "vtr/localization/submap_localizer.hpp"
#include "vtr/localization/testing/synthetic_map.hpp"

namespace vtr::localization {
namespace {

using namespace testing;

class CarriedMatchTest : public ::testing::Test {
 protected:
  CarriedMatchTest() : scene_(makeScene(3000, 11)), localizer_(testRig()) {
    localizer_.setSubmap(submapFromScene(scene_));
    frame_ = observe(scene_, truePose(), 0.2, 5);
    const LocalizationResult all = localizer_.localize(frame_, truePose());
    EXPECT_TRUE(all.localized) << all.reason;
    for (std::size_t k = 0; k < all.inlier_features.size(); ++k)
      truth_.push_back({all.inlier_features[k], all.inlier_landmarks[k], all.inlier_points_m[k]});
    // Every descriptor changed: this frame finds no landmark by appearance.
    changed_ = frame_;
    changed_.descriptors = frame_.descriptors.clone();  // cv::Mat copies share their data
    changeDescriptors(changed_, 1.0, 9);
  }
  std::vector<CarriedMatch> first(std::size_t n) const {
    return {truth_.begin(), truth_.begin() + static_cast<std::ptrdiff_t>(n)};
  }
  Scene scene_;
  SubmapLocalizer localizer_;
  vision::StereoFrame frame_, changed_;
  std::vector<CarriedMatch> truth_;  ///< feature -> its landmark, from the unchanged frame
};

TEST_F(CarriedMatchTest, InlierFeaturesAndLandmarksAreReportedInPairs) {
  ASSERT_GT(truth_.size(), 300u);
  std::set<int> features;
  for (const CarriedMatch& m : truth_) {
    ASSERT_GE(m.feature, 0);
    ASSERT_LT(m.feature, static_cast<int>(frame_.size()));
    features.insert(m.feature);
  }
  EXPECT_EQ(features.size(), truth_.size());  // one landmark per feature
}

TEST_F(CarriedMatchTest, CarriedMatchesLocalizeAFrameWhoseDescriptorsAllChanged) {
  const geometry::Transform prior = offsetPose(truePose(), 0.05, 0.5);
  const LocalizationResult none = localizer_.localize(changed_, prior);
  ASSERT_FALSE(none.localized);
  EXPECT_EQ(none.carried, 0);
  const LocalizationResult r = localizer_.localize(changed_, prior, false, first(25));
  ASSERT_TRUE(r.localized) << r.reason;
  EXPECT_EQ(r.carried, 25);
  EXPECT_GE(r.inliers, 24);
  EXPECT_LE(r.inliers, 25 + none.matches);
  EXPECT_LT((r.T_m_c.translation() - truePose().translation()).norm(), 0.02);
  EXPECT_LT(geometry::rotationAngle(r.T_m_c.inverse() * truePose()) * 180.0 / M_PI, 0.2);
}

TEST_F(CarriedMatchTest, PairsOfAnotherLandmarkSetLocalizeByTheirPositions) {
  // As after a handoff: no index into this set, the landmark's position in m instead.
  std::vector<CarriedMatch> carried = first(25);
  for (CarriedMatch& m : carried) m.landmark = -1;
  const LocalizationResult r =
      localizer_.localize(changed_, offsetPose(truePose(), 0.05, 0.5), false, carried);
  ASSERT_TRUE(r.localized) << r.reason;
  EXPECT_EQ(r.carried, 25);
  EXPECT_LT((r.T_m_c.translation() - truePose().translation()).norm(), 0.02);
  for (std::size_t k = 0; k < r.inlier_features.size(); ++k)
    if (r.inlier_landmarks[k] < 0) {
      const auto it = std::find_if(carried.begin(), carried.end(), [&](const CarriedMatch& m) {
        return m.feature == r.inlier_features[k];
      });
      ASSERT_NE(it, carried.end());
      EXPECT_TRUE(r.inlier_points_m[k].isApprox(it->p_m));
    }
  // The positions moved by 0.5 m (a wrong edge): no pose agrees with the prior.
  for (CarriedMatch& m : carried) m.p_m.x() += 0.5;
  EXPECT_FALSE(
      localizer_.localize(changed_, offsetPose(truePose(), 0.05, 0.5), false, carried).localized);
}

TEST_F(CarriedMatchTest, WrongCarriedMatchesAreOutliers) {
  // 25 right pairs and 10 whose landmark is another feature's.
  std::vector<CarriedMatch> carried = first(25);
  std::set<int> wrong;
  for (std::size_t k = 25; k < 35; ++k) {
    carried.push_back({truth_[k].feature, truth_[k + 40].landmark});
    wrong.insert(truth_[k].feature);
  }
  const LocalizationResult r =
      localizer_.localize(changed_, offsetPose(truePose(), 0.05, 0.5), false, carried);
  ASSERT_TRUE(r.localized) << r.reason;
  EXPECT_EQ(r.carried, 35);
  for (int f : r.inlier_features) EXPECT_EQ(wrong.count(f), 0u) << "feature " << f;
  EXPECT_GE(r.inliers, 24);
  // Only wrong pairs: no consistent pose.
  std::vector<CarriedMatch> all_wrong;
  for (std::size_t k = 0; k < 30; ++k)
    all_wrong.push_back({truth_[k].feature, truth_[k + 40].landmark});
  EXPECT_FALSE(
      localizer_.localize(changed_, offsetPose(truePose(), 0.05, 0.5), false, all_wrong).localized);
}

TEST_F(CarriedMatchTest, AlreadyMatchedOrInvalidPairsAreNotAdded) {
  // On the unchanged frame every carried pair is matched by its descriptor already.
  const LocalizationResult same = localizer_.localize(frame_, truePose(), false, first(50));
  EXPECT_TRUE(same.localized);
  EXPECT_EQ(same.carried, 0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<CarriedMatch> invalid{{-1, 3},
                                          {0, -1, geometry::Vec3(nan, 0.0, 5.0)},
                                          {static_cast<int>(frame_.size()), 0},
                                          {0, 1 << 30}};
  const LocalizationResult r = localizer_.localize(changed_, truePose(), false, invalid);
  EXPECT_FALSE(r.localized);
  EXPECT_EQ(r.carried, 0);
  // Two pairs of one feature: only the first joins.
  const std::vector<CarriedMatch> twice{truth_[0], {truth_[0].feature, truth_[1].landmark}};
  EXPECT_EQ(localizer_.localize(changed_, truePose(), false, twice).carried, 1);
}

}  // namespace
}  // namespace vtr::localization
