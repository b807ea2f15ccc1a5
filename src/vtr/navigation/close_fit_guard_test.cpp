#include "vtr/navigation/close_fit_guard.hpp"

#include <gtest/gtest.h>

namespace vtr::navigation {
namespace {

using localization::LocalizationResult;

geometry::Transform at(double x, double y) {
  geometry::Transform T = geometry::Transform::Identity();
  T.translation() = geometry::Vec3(x, y, 0.0);
  return T;
}

LocalizationResult fit(int inliers, const geometry::Transform& T_m_c) {
  LocalizationResult r;
  r.localized = true;
  r.inliers = inliers;
  r.T_m_c = T_m_c;
  return r;
}

TEST(CloseFitGuard, CloseTierFitsCannotWalkThePoseAwayFromVo) {
  CloseFitGuard guard({});  // min_inliers 20, close gate 0.10 m / 1.5 deg
  guard.anchor(at(0.0, 0.0));
  // VO moves 0.5 m forward a frame; each fit on 15 inliers puts the pose 4 cm further left.
  geometry::Transform pose = at(0.0, 0.0);
  int accepted = 0;
  for (int k = 1; k <= 4; ++k) {
    guard.propagate(at(0.5, 0.0));
    const geometry::Transform prior = pose * at(0.5, 0.0);
    LocalizationResult r = fit(15, prior * at(0.0, 0.04));
    const bool refused = guard.check(r, prior);
    EXPECT_EQ(refused, !r.localized);
    if (r.localized) {
      ++accepted;
      pose = r.T_m_c;
    } else {
      EXPECT_TRUE(r.T_m_c.isApprox(prior));
      EXPECT_NE(r.reason.find("from VO since the last fit of 20 or more inliers"),
                std::string::npos)
          << r.reason;
    }
  }
  EXPECT_EQ(accepted, 2);  // 4 cm, 8 cm from VO; 12 cm is refused, and so is the next
  EXPECT_NEAR(pose.translation().y(), 0.08, 1e-9);
  // A fit on the normal rule anchors: close fits near it are accepted again.
  guard.propagate(at(0.5, 0.0));
  LocalizationResult full = fit(25, at(2.5, 0.3));
  EXPECT_FALSE(guard.check(full, at(2.5, 0.08)));
  EXPECT_TRUE(full.localized);
  guard.propagate(at(0.5, 0.0));
  LocalizationResult close = fit(13, at(3.0, 0.35));
  EXPECT_FALSE(guard.check(close, at(3.0, 0.3)));
  EXPECT_TRUE(close.localized);
}

TEST(CloseFitGuard, FollowsTheHandoffAndLeavesFailedFramesAlone) {
  CloseFitGuard guard({});
  guard.anchor(at(2.0, 0.0));
  guard.moveTo(at(-2.5, 0.0));
  EXPECT_TRUE(guard.voPose().isApprox(at(-0.5, 0.0)));
  LocalizationResult failed;
  failed.reason = "9 matches";
  EXPECT_FALSE(guard.check(failed, at(-0.5, 0.0)));
  EXPECT_EQ(failed.reason, "9 matches");
  LocalizationResult close = fit(12, at(-0.45, 0.0));
  EXPECT_FALSE(guard.check(close, at(-0.5, 0.0)));
  EXPECT_TRUE(close.localized);
}

}  // namespace
}  // namespace vtr::navigation
