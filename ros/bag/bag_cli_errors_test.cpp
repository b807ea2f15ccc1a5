// The CLI on bags it must refuse: each run is a process (VTR_BINARY) that exits non-zero with a
// message naming the file and the topics, never a crash (exit codes: 1 refused input,
// 2 bad flags; a crash would be 128 + signal).
#include <gtest/gtest.h>

#include <fstream>

#include "bag/testing/bag_writer.hpp"
#include "bag/testing/run_vtr.hpp"
#include "bag/testing/tiny_dataset.hpp"

namespace vtr::rosbag_io {
namespace {

using testing::BagWriteOptions;
using testing::RunResult;

class BagCliErrors : public ::testing::Test {
 protected:
  std::string bag(const std::string& name, const BagWriteOptions& w = {}) {
    const auto file = dir_ / name;
    testing::writeBag(*testing::tinyDataset(5), file, w);
    return file.string();
  }
  /// `vtr odometry` on `file` with the default topics.
  RunResult odometry(const std::string& file, const std::string& more = "") {
    return testing::runVtr("odometry --bag " + file +
                               " --left /cam/left/image_rect --right /cam/right/image_rect --out " +
                               (dir_ / "poses.txt").string() + " " + more,
                           dir_ / "out.txt", 60);
  }
  testing::TempFolder dir_;
};

#define EXPECT_HAS(run, text) \
  EXPECT_NE((run).output.find(text), std::string::npos) << "output:\n" << (run).output

TEST_F(BagCliErrors, MissingFile) {
  const RunResult r = odometry((dir_ / "missing.bag").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_HAS(r, "missing.bag: bag file not found");
}

TEST_F(BagCliErrors, GarbageBytes) {
  std::ofstream(dir_ / "garbage.bag") << std::string(4096, '\x7f') << "#ROSBAG V2.0\n";
  const RunResult r = odometry((dir_ / "garbage.bag").string());
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_HAS(r, "garbage.bag: not a readable rosbag");
}

TEST_F(BagCliErrors, TruncatedBag) {
  const std::string file = bag("cut.bag");
  std::filesystem::resize_file(file, std::filesystem::file_size(file) / 2);
  const RunResult r = odometry(file);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_HAS(r, "cut.bag: ");
}

TEST_F(BagCliErrors, ImageTopicsNotInTheBagAreNamedWithTheBagsTopics) {
  BagWriteOptions w;
  w.left = "/stereo/left/image_raw";
  w.right = "/stereo/right/image_raw";
  const RunResult r = odometry(bag("other.bag", w));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_HAS(r, "other.bag: no topic /cam/left/image_rect (left images)");
  EXPECT_HAS(r, "the bag has: ");
  EXPECT_HAS(r, "/stereo/left/image_raw (sensor_msgs/Image, 5 messages)");
  EXPECT_HAS(r, "/tf_static (tf2_msgs/TFMessage, 1 messages)");
}

TEST_F(BagCliErrors, StampsThatNeverPair) {
  BagWriteOptions w;
  w.right_delay = 0.03;
  const RunResult r = odometry(bag("late.bag", w));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_HAS(r, "late.bag: no left/right image pairs within 0.005 s (--sync-tolerance)");
  EXPECT_HAS(r, "/cam/left/image_rect has 5 images");
  EXPECT_HAS(r, "the closest left and right are 0.03 s apart");
  EXPECT_EQ(odometry(bag("late.bag", w), "--sync-tolerance 0.04").exit_code, 0);
}

TEST_F(BagCliErrors, UnsupportedEncoding) {
  BagWriteOptions w;
  w.encoding = "32FC1";
  const RunResult r = odometry(bag("float.bag", w));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_HAS(r, "float.bag: topic /cam/left/image_rect: image encoding '32FC1' is not supported");
}

TEST_F(BagCliErrors, ImageSizeDifferentFromCameraInfo) {
  BagWriteOptions w;
  w.info_width = 80;
  const RunResult r = odometry(bag("size.bag", w));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_HAS(r, "size.bag: topic /cam/left/image_rect: image 64x48 at stamp");
  EXPECT_HAS(r, "does not match camera_info /cam/left/camera_info (80x48)");
}

TEST_F(BagCliErrors, TruthTopicMissing) {
  const RunResult r = odometry(bag("a.bag"), "--truth /gps");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_HAS(r, "a.bag: no topic /gps (ground truth (--truth))");
  EXPECT_HAS(r, "/ground_truth (nav_msgs/Odometry, 5 messages)");
}

TEST_F(BagCliErrors, BadFlags) {
  const std::string file = bag("a.bag");
  const auto run = [&](const std::string& args) {
    return testing::runVtr(args, dir_ / "out.txt", 60);
  };
  RunResult r = run("odometry --bag " + file + " --out " + (dir_ / "p.txt").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_HAS(r, "--bag requires --left TOPIC and --right TOPIC");
  r = run("teach --bag " + file + " --sim paper-route --left /l --right /r --map " +
          (dir_ / "r.vtrmap").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_HAS(r, "excludes");
  r = run("odometry --left /l --right /r --out " + (dir_ / "p.txt").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_HAS(r, "--left requires --bag");
  r = run("repeat --map " + (dir_ / "r.vtrmap").string() + " --every 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_HAS(r, "--every requires --dataset or --bag");
}

TEST_F(BagCliErrors, OdometryOnAGoodBagRuns) {
  const RunResult r = odometry(bag("a.bag"), "--truth /ground_truth");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_HAS(r, "(rosbag): 5 frames");
}

}  // namespace
}  // namespace vtr::rosbag_io
