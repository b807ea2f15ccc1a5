#include "vtr/navigation/gate_refusals.hpp"

#include <gtest/gtest.h>

namespace vtr::navigation {
namespace {

using geometry::Transform;

Transform shifted(double x) {
  Transform T = Transform::Identity();
  T.translation().x() = x;
  return T;
}

/// A fit `correction_x` m to the side of the prior, refused by the 0.4 m tracking gate.
localization::LocalizationResult refused(const Transform& prior, double correction_x, int inliers) {
  localization::LocalizationResult r;
  r.fit = prior * shifted(correction_x);
  r.inliers = inliers;
  r.correction_m = std::abs(correction_x);
  r.localized = r.correction_m <= 0.4;
  r.T_m_c = r.localized ? *r.fit : prior;
  return r;
}

TEST(GateRefusals, ThreeAgreeingWellSupportedRefusalsRelocalize) {
  GateRefusals g({}, 3);
  Transform prior = shifted(2.0);
  for (int k = 0; k < 3; ++k) {
    EXPECT_FALSE(g.relocalize()) << "frame " << k;
    g.observe(refused(prior, 0.50 + 0.01 * k, 300), prior);
    prior = prior * shifted(0.1);  // VO moves on
  }
  EXPECT_TRUE(g.relocalize());
  g.observe(refused(prior, 0.0, 300), prior);  // localized: back to tracking
  EXPECT_FALSE(g.relocalize());
  EXPECT_EQ(g.streak(), 0);
}

TEST(GateRefusals, DisagreeingWeakOrOffRefusalsDoNot) {
  const Transform prior = Transform::Identity();
  GateRefusals jumping({}, 3);  // corrections 10 cm apart: matches on something that moves
  for (double x : {0.5, 0.6, 0.7, 0.8}) jumping.observe(refused(prior, x, 300), prior);
  EXPECT_FALSE(jumping.relocalize());
  EXPECT_EQ(jumping.streak(), 1);
  GateRefusals weak({}, 3);  // 39 inliers, under relocalize_min_inliers (40)
  for (int k = 0; k < 5; ++k) weak.observe(refused(prior, 0.5, 39), prior);
  EXPECT_FALSE(weak.relocalize());
  GateRefusals off({}, 0);
  for (int k = 0; k < 5; ++k) off.observe(refused(prior, 0.5, 300), prior);
  EXPECT_FALSE(off.relocalize());
  GateRefusals failed({}, 3);  // frames without a fit break the run
  for (int k = 0; k < 4; ++k) {
    failed.observe(refused(prior, 0.5, 300), prior);
    if (k == 1) failed.observe(localization::LocalizationResult{}, prior);
  }
  EXPECT_FALSE(failed.relocalize());
}

}  // namespace
}  // namespace vtr::navigation
