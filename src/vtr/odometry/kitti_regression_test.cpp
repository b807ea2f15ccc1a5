// Regression on real images: stereo VO on the shared KITTI raw sequence
// 2011_09_26_drive_0001 (108 frames, 107 m) against its RTK ground truth.
// libviso2 (VISO2-S) reaches 1.04 % mean segment error here; we fail above 1.2 %.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "vtr/eval/drift.hpp"
#include "vtr/io/stereo_dataset.hpp"
#include "vtr/odometry/visual_odometry.hpp"
#include "vtr/vision/stereo_extractor.hpp"

namespace vtr::odometry {
namespace {

TEST(KittiRegression, SegmentErrorWithinBound) {
  const std::filesystem::path dir =
      std::filesystem::path(VTR_SHARED_DATA_DIR) / "kitti-raw-2011_09_26_drive_0001";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "shared data not found at " << dir;
  const auto dataset = io::openDataset(dir);
  vision::StereoExtractor extractor(dataset->rig());
  VisualOdometry vo(dataset->rig());
  std::vector<geometry::Transform> poses;
  int predicted = 0;
  for (std::size_t i = 0; i < dataset->size(); ++i) {
    const camera::StereoPair images = dataset->load(i);
    const FrameEstimate est =
        vo.process(extractor.extract(images.left, images.right, images.stamp));
    predicted += est.status == TrackingStatus::kPredicted;
    poses.push_back(est.T_o_c);
  }
  const auto gt = dataset->groundTruth();
  ASSERT_TRUE(gt.has_value());
  const eval::DriftReport report = eval::evaluateDrift(gt->T_w_c, poses, false);
  std::cout << eval::formatDriftReport(report);
  EXPECT_EQ(predicted, 0);
  ASSERT_TRUE(report.mean_translation_percent.has_value());
  EXPECT_LT(*report.mean_translation_percent, 1.2);
  for (const auto& segment : report.segments) EXPECT_LT(segment.translation_percent, 1.5);
  EXPECT_LT(report.final_error_percent, 1.5);
  ASSERT_TRUE(report.mean_rotation_deg_per_m.has_value());
  EXPECT_LT(*report.mean_rotation_deg_per_m, 0.02);
}

}  // namespace
}  // namespace vtr::odometry
