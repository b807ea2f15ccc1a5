#include "vtr/eval/drift.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "vtr/geometry/rotations.hpp"

namespace vtr::eval {
namespace {

using geometry::Transform;
using geometry::Vec3;
using GroundTruth = std::vector<std::optional<Transform>>;

/// Camera moving 1 m per frame along its +z for n frames.
GroundTruth straightLine(int n) {
  GroundTruth gt;
  for (int i = 0; i < n; ++i)
    gt.emplace_back(geometry::makeTransform(Eigen::Matrix3d::Identity(), {0, 0, double(i)}));
  return gt;
}

/// Active rotation by `angle` about the camera's y axis (yaw of a forward camera).
Eigen::Matrix3d yawRotation(double angle) { return geometry::rotY(angle).transpose(); }

TEST(Drift, ConstantScaleErrorGivesThatPercentage) {
  const GroundTruth gt = straightLine(101);
  std::vector<Transform> est;
  for (const auto& T : gt)
    est.push_back(geometry::makeTransform(T->linear(), 1.02 * T->translation()));
  const DriftReport r = evaluateDrift(gt, est, false);
  ASSERT_EQ(r.segments.size(), 3u);
  EXPECT_EQ(r.segments[0].count, 91u);  // starts 0..90 reach 10 m
  EXPECT_EQ(r.segments[2].count, 51u);
  for (const SegmentError& s : r.segments) {
    EXPECT_NEAR(s.translation_percent, 2.0, 1e-9) << s.length_m;
    EXPECT_NEAR(*s.rotation_deg_per_m, 0.0, 1e-9);
  }
  EXPECT_NEAR(*r.mean_translation_percent, 2.0, 1e-9);
  EXPECT_NEAR(r.path_length_m, 100.0, 1e-9);
  EXPECT_NEAR(r.final_error_m, 2.0, 1e-9);
  EXPECT_NEAR(r.final_error_percent, 2.0, 1e-9);
}

TEST(Drift, ConstantRotationRateErrorGivesThatDegPerMetre) {
  const GroundTruth gt = straightLine(101);
  const double rate = 0.001;  // rad per metre of extra yaw
  std::vector<Transform> est;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    est.push_back(geometry::makeTransform(yawRotation(rate * double(i)), gt[i]->translation()));
  }
  const DriftReport r = evaluateDrift(gt, est, false);
  for (const SegmentError& s : r.segments) {
    EXPECT_NEAR(*s.rotation_deg_per_m, rate * 180.0 / std::numbers::pi, 1e-9) << s.length_m;
  }
}

TEST(Drift, EstimateInAnotherFrameIsAlignedAndExactIsZero) {
  const GroundTruth gt = straightLine(60);
  const Transform T_o_w =
      geometry::expSE3((geometry::Vec6() << 3.0, 1.0, -2.0, 0.4, 0.5, -0.6).finished());
  std::vector<Transform> est;
  for (const auto& T : gt) est.push_back(T_o_w * *T);
  const DriftReport r = evaluateDrift(gt, est, false);
  EXPECT_LT(r.ate_rmse_m, 1e-9);
  EXPECT_LT(r.final_error_m, 1e-9);
  EXPECT_LT(*r.mean_translation_percent, 1e-9);
  EXPECT_EQ(r.segments[2].count, 10u);  // 60 frames span 59 m: starts 0..9 reach 50 m
}

TEST(Drift, MissingGroundTruthEntriesAreSkipped) {
  GroundTruth gt = straightLine(101);
  std::vector<Transform> est;
  for (const auto& T : gt)
    est.push_back(geometry::makeTransform(T->linear(), 1.05 * T->translation()));
  for (std::size_t i = 0; i < 20; ++i) gt[i] = std::nullopt;  // GT starts late
  gt[57] = std::nullopt;
  const DriftReport r = evaluateDrift(gt, est, false);
  EXPECT_EQ(r.frames, 101u);
  EXPECT_EQ(r.frames_used, 80u);
  EXPECT_NEAR(r.path_length_m, 80.0, 1e-9);
  // 10 m starts: paired frames 20..90 without 57. The one from 47 must end at
  // 58 (11 m, error 5.5 % of 10 m); the 69 others have exactly 5 %.
  EXPECT_EQ(r.segments[0].count, 70u);
  EXPECT_NEAR(r.segments[0].translation_percent, (69 * 5.0 + 5.5) / 70.0, 1e-9);
  EXPECT_NEAR(r.final_error_m, 4.0, 1e-9);  // 5 % of the 80 m from the first paired frame
}

TEST(Drift, TranslationOnlyUsesTheAlignmentRotation) {
  // GT positions only (identity attitudes); the estimate lives in a frame yawed
  // by 30 degrees and has 3 % scale error, and its attitudes are junk.
  GroundTruth gt;
  std::vector<Transform> est;
  const Eigen::Matrix3d C_o_w = yawRotation(0.52);
  for (int i = 0; i < 101; ++i) {
    const Vec3 p_w(0.6 * i, 0.0, 0.8 * i);  // 1 m per frame
    gt.emplace_back(geometry::makeTransform(Eigen::Matrix3d::Identity(), p_w));
    est.push_back(geometry::makeTransform(yawRotation(0.1 * i), 1.03 * (C_o_w * p_w)));
  }
  const DriftReport r = evaluateDrift(gt, est, true);
  EXPECT_TRUE(r.translation_only);
  for (const SegmentError& s : r.segments) {
    EXPECT_NEAR(s.translation_percent, 3.0, 1e-9) << s.length_m;
    EXPECT_FALSE(s.rotation_deg_per_m.has_value());
  }
  EXPECT_FALSE(r.mean_rotation_deg_per_m.has_value());
  EXPECT_NEAR(r.final_error_percent, 3.0, 1e-9);
}

TEST(Drift, KittiStepAndCustomLengths) {
  const GroundTruth gt = straightLine(101);
  std::vector<Transform> est;
  for (const auto& T : gt) est.push_back(*T);
  DriftConfig config;
  config.segment_lengths = {5.0, 200.0};
  config.start_step = 10;
  const DriftReport r = evaluateDrift(gt, est, false, config);
  EXPECT_EQ(r.segments[0].count, 10u);  // starts 0, 10, ..., 90
  EXPECT_EQ(r.segments[1].count, 0u);   // longer than the path
  const std::string table = formatDriftReport(r);
  EXPECT_NE(table.find("(too short)"), std::string::npos) << table;
  EXPECT_NE(table.find("path length: 100.00 m"), std::string::npos) << table;
}

TEST(Drift, PairedFramesNeedBothPosesAndTooFewGetANote) {
  GroundTruth gt = straightLine(5);
  gt[1].reset();
  std::vector<std::optional<Transform>> est(5, Transform::Identity());
  est[3].reset();
  EXPECT_EQ(pairedFrameCount(gt, est), 3u);  // frames 0, 2, 4
  EXPECT_EQ(pairedFrameCount(gt, std::vector<std::optional<Transform>>(1, Transform())), 1u);
  EXPECT_EQ(pairedFrameCount({}, est), 0u);
  EXPECT_EQ(formatTooFewFramesNote(1),
            "accuracy not evaluated: 1 frame with both an estimate and ground truth, drift "
            "needs at least 2\n");
  EXPECT_EQ(formatTooFewFramesNote(0).rfind("accuracy not evaluated: 0 frames with", 0), 0u);
}

TEST(Drift, RejectsMismatchedLengthsAndTooFewFrames) {
  const GroundTruth gt = straightLine(5);
  EXPECT_THROW(evaluateDrift(gt, std::vector<Transform>(4), false), std::invalid_argument);
  GroundTruth sparse(5);
  sparse[2] = Transform::Identity();
  EXPECT_THROW(evaluateDrift(sparse, std::vector<Transform>(5, Transform::Identity()), false),
               std::invalid_argument);
}

TEST(Drift, RejectsSegmentLengthsThatAreNotPositive) {
  const GroundTruth gt = straightLine(101);
  const std::vector<Transform> est(gt.size(), Transform::Identity());
  for (double bad : {-10.0, 0.0, std::numeric_limits<double>::quiet_NaN()}) {
    DriftConfig config;
    config.segment_lengths = {10.0, bad};
    try {
      evaluateDrift(gt, est, false, config);
      FAIL() << "segment length " << bad << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("segment lengths must be > 0 m"), std::string::npos);
    }
  }
}

}  // namespace
}  // namespace vtr::eval
