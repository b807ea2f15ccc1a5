// Two recordings of one route (KITTI drive 0001 split into its even and odd frames, each
// renumbered from 0): their ground truths put in one frame agree with the whole drive's.
#include "vtr/io/ground_truth_frame.hpp"

#include <gtest/gtest.h>

#include "vtr/io/test_folder.hpp"

namespace vtr::io {
namespace {

std::vector<std::size_t> framesFrom(std::size_t first, std::size_t step, std::size_t end) {
  std::vector<std::size_t> out;
  for (std::size_t i = first; i < end; i += step) out.push_back(i);
  return out;
}

TEST(GroundTruthFrame, TwoKittiDrivesShareTheFirstDrivesMercatorOrigin) {
  const GroundTruth whole =
      *openDataset(testing::sharedData("kitti-raw-2011_09_26_drive_0001"))->groundTruth();
  testing::TestFolder even("kitti_even"), odd("kitti_odd");
  testing::writeKittiSubset(even.path(), framesFrom(0, 2, 40));
  testing::writeKittiSubset(odd.path(), framesFrom(1, 2, 40));
  const GroundTruth a = *openDataset(even.path())->groundTruth();
  const GroundTruth b = *openDataset(odd.path())->groundTruth();
  ASSERT_EQ(a.frame, TruthFrame::kGeodetic);
  ASSERT_EQ(b.T_w_c.size(), 20u);
  // Each in its own frame: both start at the same pose (the camera mount in w) although
  // the odd drive starts ~1 m further along.
  EXPECT_LT((b.T_w_c[0]->matrix() - a.T_w_c[0]->matrix()).norm(), 1e-9);
  EXPECT_GT((whole.T_w_c[1]->translation() - whole.T_w_c[0]->translation()).norm(), 0.5);
  std::string why;
  const std::optional<GroundTruth> b_in_a = inFrameOf(b, a, &why);
  ASSERT_TRUE(b_in_a) << why;
  // In a's frame (the whole drive's: both start at frame 0's fix), odd frame k is frame 2k+1.
  for (std::size_t k = 0; k < 20; ++k) {
    const geometry::Transform& truth = *whole.T_w_c[2 * k + 1];
    EXPECT_LT((b_in_a->T_w_c[k]->matrix() - truth.matrix()).norm(), 1e-6) << "frame " << k;
  }
}

TEST(GroundTruthFrame, TruthsRelativeToTheirOwnStartCannotBeRelated) {
  GroundTruth own, shared;
  own.frame = TruthFrame::kOwnStart;
  own.source = "gt_poses_imu_from_oxts_kitti_format.txt";
  std::string why;
  EXPECT_FALSE(inFrameOf(own, own, &why));
  EXPECT_NE(why.find("relative to its own recording's start (gt_poses_imu"), std::string::npos)
      << why;
  shared.T_w_c = {geometry::Transform::Identity()};
  const std::optional<GroundTruth> same = inFrameOf(shared, shared, &why);
  ASSERT_TRUE(same);
  EXPECT_EQ(same->T_w_c.size(), 1u);
}

}  // namespace
}  // namespace vtr::io
