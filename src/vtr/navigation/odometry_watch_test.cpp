// The VO state of a repeat: the command's prior and its tolerances, tracked -> predicted ->
// lost after max_predicted_m on prediction, back on a tracked or localized frame, and the
// lost timeout.
#include "vtr/navigation/odometry_watch.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace vtr::navigation {
namespace {

using odometry::TrackingStatus;
constexpr double kDeg = std::numbers::pi / 180.0;

/// The vehicle moved `m` straight ahead.
geometry::Transform ahead(double m) {
  geometry::Transform T = geometry::Transform::Identity();
  T.translation().x() = m;
  return T;
}

TEST(OdometryWatch, ThePriorIsTheLastCommandHeldOverDtWithItsTolerances) {
  OdometryWatchConfig c;
  OdometryWatch watch(c, geometry::Transform::Identity());
  EXPECT_DOUBLE_EQ(watch.prior(0.1).along_m, 0.0);  // standing: nothing commanded yet
  watch.commanded({0.5, 0.0});
  watch.observe(TrackingStatus::kTracked, false, ahead(0.05), 0.1);  // at 0.5 m/s
  watch.commanded({0.5, 0.2});
  const odometry::MotionPrior p = watch.prior(0.1);
  EXPECT_DOUBLE_EQ(p.along_m, 0.05);
  EXPECT_DOUBLE_EQ(p.yaw_rad, 0.02);
  EXPECT_NEAR(p.along_tolerance_m, c.along_noise_m + c.slip_speed_fraction * 0.05, 1e-12);
  EXPECT_NEAR(p.lateral_tolerance_m, c.lateral_noise_m + c.lateral_slip_fraction * 0.05, 1e-12);
  // The turn rate changed by 0.2 rad/s since the frame before: it may have taken effect late.
  EXPECT_NEAR(p.yaw_tolerance_rad,
              c.yaw_noise_deg * kDeg + (c.yaw_rate_slip + c.yaw_slip_fraction * 0.2 + 0.2) * 0.1,
              1e-12);
  // Twice the dt, twice the motion (a dropped frame).
  EXPECT_DOUBLE_EQ(watch.prior(0.2).along_m, 0.1);
}

TEST(OdometryWatch, AVehicleStillSlowingFromAPassBeforeWidensThePriorsTolerance) {
  OdometryWatchConfig c;
  OdometryWatch watch(c, geometry::Transform::Identity());
  watch.observe(TrackingStatus::kTracked, false, ahead(0.05), 0.1);  // 0.5 m/s by VO
  const odometry::MotionPrior p = watch.prior(0.1);                  // nothing commanded
  EXPECT_DOUBLE_EQ(p.along_m, 0.0);
  EXPECT_NEAR(p.along_tolerance_m, c.along_noise_m + 0.5 * 0.1, 1e-12);
}

TEST(OdometryWatch, PredictedThenLostAfterMaxPredictedAndBackWhenVoTracksOrTheMapLocalizes) {
  OdometryWatchConfig c;
  c.max_predicted_m = 0.3;
  c.lost_timeout_s = 1.0;
  OdometryWatch watch(c, geometry::Transform::Identity());
  EXPECT_EQ(watch.observe(TrackingStatus::kTracked, false, ahead(0.05), 0.1), VoState::kTracked);
  for (int k = 0; k < 6; ++k)  // 0.30 m on prediction, not localized: still predicted
    EXPECT_EQ(watch.observe(TrackingStatus::kPredicted, false, ahead(0.05), 0.1),
              VoState::kPredicted);
  EXPECT_NEAR(watch.predictedDistance(), 0.30, 1e-9);
  EXPECT_EQ(watch.observe(TrackingStatus::kPredicted, false, ahead(0.05), 0.1), VoState::kLost);
  EXPECT_FALSE(watch.timedOut());
  // Localized against the map: the pose is had again, the distance on prediction starts over.
  EXPECT_EQ(watch.observe(TrackingStatus::kPredicted, true, ahead(0.0), 0.1), VoState::kPredicted);
  EXPECT_DOUBLE_EQ(watch.predictedDistance(), 0.0);
  for (int k = 0; k < 7; ++k) watch.observe(TrackingStatus::kPredicted, false, ahead(0.05), 0.1);
  ASSERT_EQ(watch.state(), VoState::kLost);
  for (int k = 0; k < 10; ++k) watch.observe(TrackingStatus::kPredicted, false, ahead(0.0), 0.1);
  EXPECT_TRUE(watch.timedOut());  // standing lost for lost_timeout_s
  EXPECT_EQ(watch.observe(TrackingStatus::kTracked, false, ahead(0.0), 0.1), VoState::kTracked);
  EXPECT_FALSE(watch.timedOut());
  EXPECT_EQ(watch.counts().tracked, 2u);
  EXPECT_EQ(watch.counts().predicted, 6u + 1u + 6u);
  EXPECT_EQ(watch.counts().lost, 1u + 1u + 10u);
}

TEST(OdometryWatch, WithoutTheCommandNothingIsEverLost) {
  OdometryWatchConfig c;
  c.use_command = false;
  c.max_predicted_m = 0.1;
  OdometryWatch watch(c, geometry::Transform::Identity());
  for (int k = 0; k < 20; ++k)
    EXPECT_EQ(watch.observe(TrackingStatus::kPredicted, false, ahead(0.05), 0.1),
              VoState::kPredicted);
}

}  // namespace
}  // namespace vtr::navigation
