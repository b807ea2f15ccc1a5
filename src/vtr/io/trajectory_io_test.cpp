#include "vtr/io/trajectory_io.hpp"

#include <gtest/gtest.h>

#include <random>

#include "vtr/io/test_folder.hpp"

namespace vtr::io {
namespace {

std::vector<StampedPose> randomPoses(int n) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  std::vector<StampedPose> poses;
  for (int i = 0; i < n; ++i) {
    geometry::Vec6 xi;
    for (int k = 0; k < 6; ++k) xi(k) = u(rng) * (k < 3 ? 30.0 : 1.0);
    poses.push_back({1403715273.262143 + 0.05 * i, geometry::expSE3(xi)});
  }
  return poses;
}

std::string errorOf(const std::filesystem::path& file, TrajectoryFormat format) {
  try {
    readTrajectory(file, format);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(TrajectoryIo, KittiAndTumRoundTripExactly) {
  testing::TestFolder dir("traj");
  const auto poses = randomPoses(50);
  for (TrajectoryFormat format : {TrajectoryFormat::kKitti, TrajectoryFormat::kTum}) {
    const auto file = dir.path() / (std::string(toString(format)) + ".txt");
    writeTrajectory(file, poses, format);
    EXPECT_EQ(detectTrajectoryFormat(file), format);
    const auto back = readTrajectory(file, format);
    ASSERT_EQ(back.size(), poses.size());
    for (std::size_t i = 0; i < poses.size(); ++i) {
      EXPECT_LT((back[i].T.matrix() - poses[i].T.matrix()).cwiseAbs().maxCoeff(), 1e-9) << i;
      if (format == TrajectoryFormat::kTum) {
        EXPECT_NEAR(back[i].t, poses[i].t, 1e-9);
      }
    }
  }
}

TEST(TrajectoryIo, CommentsAndBlankLinesAreSkipped) {
  testing::TestFolder dir("traj");
  testing::writeText(dir.path() / "t.tum", "# t tx ty tz qx qy qz qw\n\n1.5 1 2 3 0 0 0 1\n");
  const auto poses = readTrajectory(dir.path() / "t.tum", TrajectoryFormat::kTum);
  ASSERT_EQ(poses.size(), 1u);
  EXPECT_DOUBLE_EQ(poses[0].t, 1.5);
  EXPECT_DOUBLE_EQ(poses[0].T.translation().z(), 3.0);
}

TEST(TrajectoryIo, MalformedLinesAreRejectedWithTheirLineNumber) {
  testing::TestFolder dir("traj");
  const auto file = dir.path() / "bad.txt";
  const std::string good_kitti = "1 0 0 0 0 1 0 0 0 0 1 0\n";
  testing::writeText(file, good_kitti + good_kitti + "1 0 0 0 0 1 0 0 0 0 1\n");
  EXPECT_NE(errorOf(file, TrajectoryFormat::kKitti).find(file.string() + ":3: expected 12"),
            std::string::npos)
      << errorOf(file, TrajectoryFormat::kKitti);
  testing::writeText(file, good_kitti + "1 0 0 0 0 1 0 0 0 0 x 0\n");
  EXPECT_NE(errorOf(file, TrajectoryFormat::kKitti).find(":2: not a list of numbers"),
            std::string::npos);
  testing::writeText(file, good_kitti + "2 0 0 0 0 1 0 0 0 0 1 0\n");
  EXPECT_NE(errorOf(file, TrajectoryFormat::kKitti).find(":2: rotation part"), std::string::npos);
  testing::writeText(file, "0 0 0 0 0 0 0 1\n0 0 0 0 0 0 0 2\n");
  EXPECT_NE(errorOf(file, TrajectoryFormat::kTum).find(":2: quaternion is not unit"),
            std::string::npos);
  EXPECT_NE(errorOf(dir.path() / "missing.txt", TrajectoryFormat::kTum).find("not found"),
            std::string::npos);
}

TEST(TrajectoryIo, FormatNames) {
  EXPECT_EQ(parseTrajectoryFormat("kitti"), TrajectoryFormat::kKitti);
  EXPECT_EQ(parseTrajectoryFormat("tum"), TrajectoryFormat::kTum);
  EXPECT_THROW(parseTrajectoryFormat("csv"), std::invalid_argument);
}

}  // namespace
}  // namespace vtr::io
