#include "vtr/calibration/rig_check.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "vtr/calibration/testing/euroc_raw.hpp"

namespace vtr::calibration {
namespace {

RigCheckReport goodFigures() {
  RigCheckReport r;
  r.row_matches = 800;
  r.median_abs_dy = 0.12;
  r.p90_abs_dy = 0.4;
  r.median_stereo_points = 400;
  r.disparity_median = 12.0;
  return r;
}

TEST(RigCheck, VerdictFollowsTheWorstFigure) {
  RigCheckReport r = goodFigures();
  judgeRigCheck(&r);
  EXPECT_EQ(r.verdict, Verdict::kGood);
  r.median_abs_dy = 0.8;
  judgeRigCheck(&r);
  EXPECT_EQ(r.verdict, Verdict::kMarginal);
  EXPECT_NE(r.findings.front().find("Rows are off by 0.80 px"), std::string::npos);
  r.median_abs_dy = 2.5;
  judgeRigCheck(&r);
  EXPECT_EQ(r.verdict, Verdict::kBad);
  EXPECT_NE(r.findings.front().find("Recalibrate"), std::string::npos);
  r = goodFigures();
  r.median_stereo_points = 25;
  judgeRigCheck(&r);
  EXPECT_EQ(r.verdict, Verdict::kBad);
  EXPECT_NE(r.findings.front().find("Only 25 stereo points"), std::string::npos);
  r = goodFigures();
  r.disparity_median = 1.0;
  judgeRigCheck(&r);
  EXPECT_EQ(r.verdict, Verdict::kBad);
  EXPECT_NE(r.findings.front().find("too far for the baseline"), std::string::npos);
  r = goodFigures();
  r.row_matches = 3;
  judgeRigCheck(&r);
  EXPECT_EQ(r.verdict, Verdict::kBad);
  EXPECT_NE(formatRigCheck(r).find("verdict: BAD"), std::string::npos);
}

TEST(RigCheck, EurocIsGoodEnough) {
  const auto dataset = io::openDataset(testing::eurocMicro());
  RigCheckConfig config;
  config.frames = 6;
  const RigCheckReport r = checkRig(*dataset, config);
  std::cout << formatRigCheck(r);
  ASSERT_EQ(r.frames.size(), 6u);
  EXPECT_EQ(r.frames.back().index, 94u);
  EXPECT_LT(r.median_abs_dy, 0.3);
  EXPECT_GT(r.median_stereo_points, 100.0);
  EXPECT_NE(r.verdict, Verdict::kBad);
}

TEST(RigCheck, AMiscalibratedRigIsBad) {
  // The right camera's mount off by 0.5 deg about its x axis: rows ~3.8 px apart.
  io::testing::TestFolder dir("rig_check");
  testing::writeEurocAsRaw(dir.path(), geometry::expSO3({0.5 * M_PI / 180.0, 0.0, 0.0}));
  RigCheckConfig config;
  config.frames = 4;
  const RigCheckReport r = checkRig(*io::openDataset(dir.path()), config);
  std::cout << formatRigCheck(r);
  EXPECT_GT(r.median_abs_dy, 2.5);
  EXPECT_EQ(r.verdict, Verdict::kBad);
  EXPECT_NE(r.findings.front().find("Recalibrate"), std::string::npos);
}

}  // namespace
}  // namespace vtr::calibration
