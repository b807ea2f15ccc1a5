#include "bag/bag_dataset.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "bag/bag_reading.hpp"
#include "bag/testing/bag_writer.hpp"
#include "bag/testing/run_vtr.hpp"
#include "bag/testing/tiny_dataset.hpp"
#include "vtr/io/rig_file.hpp"

namespace vtr::rosbag_io {
namespace {

using testing::BagWriteOptions;
using testing::TempFolder;

BagDatasetOptions topics(const std::filesystem::path& file) {
  BagDatasetOptions o;
  o.file = file;
  o.left = "/cam/left/image_rect";
  o.right = "/cam/right/image_rect";
  return o;
}

/// The message of the DatasetError that opening `o` throws ("" when it opens).
std::string openError(const BagDatasetOptions& o) {
  try {
    openBagDataset(o);
  } catch (const io::DatasetError& e) {
    return e.what();
  }
  return {};
}

class BagDatasetTest : public ::testing::Test {
 protected:
  std::filesystem::path write(const std::string& name, const BagWriteOptions& w = {}) {
    const auto file = dir_ / name;
    testing::writeBag(*tiny_, file, w);
    return file;
  }
  TempFolder dir_;
  std::unique_ptr<io::StereoDataset> tiny_ = testing::tinyDataset(5);
};

TEST_F(BagDatasetTest, ReadsFramesRigMountAndTruthBack) {
  const auto data = openBagDataset([&] {
    auto o = topics(write("a.bag"));
    o.truth = "/ground_truth";
    return o;
  }());
  EXPECT_EQ(data->layout(), "rosbag");
  EXPECT_EQ(data->name(), "a.bag");
  ASSERT_EQ(data->size(), 5u);
  EXPECT_NEAR(data->timestamp(3) - data->timestamp(0), 0.3, 1e-6);
  EXPECT_TRUE(camera::sameRig(data->rig(), tiny_->rig(), 1e-9));
  ASSERT_TRUE(data->T_v_c());
  EXPECT_TRUE(data->T_v_c()->isApprox(*tiny_->T_v_c(), 1e-9));  // through the two tf links
  const auto truth = data->groundTruth();
  ASSERT_TRUE(truth);
  ASSERT_EQ(truth->T_w_c.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    ASSERT_TRUE(truth->T_w_c[i]);
    EXPECT_TRUE(truth->T_w_c[i]->isApprox(*tiny_->groundTruth()->T_w_c[i], 1e-6));
  }
  const camera::StereoPair got = data->load(2), want = tiny_->load(2);
  EXPECT_EQ(got.left.type(), CV_8UC1);
  EXPECT_EQ(cv::norm(got.left, want.left, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(got.right, want.right, cv::NORM_INF), 0.0);
}

TEST_F(BagDatasetTest, ConvertsColourAnd16BitToTheSameGray) {
  const camera::StereoPair want = tiny_->load(1);
  for (const char* encoding : {"bgr8", "rgb8", "mono16"}) {
    BagWriteOptions w;
    w.encoding = encoding;
    const auto data = openBagDataset(topics(write(std::string(encoding) + ".bag", w)));
    const camera::StereoPair got = data->load(1);
    ASSERT_EQ(got.left.type(), CV_8UC1) << encoding;
    EXPECT_EQ(cv::norm(got.left, want.left, cv::NORM_INF), 0.0) << encoding;
  }
}

TEST_F(BagDatasetTest, WithoutTfStaticThereIsNoMountAndTruthNeedsOne) {
  BagWriteOptions w;
  w.tf_static = false;
  auto o = topics(write("notf.bag", w));
  EXPECT_FALSE(openBagDataset(o)->T_v_c());
  o.truth = "/ground_truth";
  EXPECT_NE(openError(o).find("camera mount is not known"), std::string::npos) << openError(o);
}

TEST_F(BagDatasetTest, RigFileReplacesCameraInfoAndGivesTheMount) {
  BagWriteOptions w;
  w.camera_info = false;
  w.tf_static = false;
  auto o = topics(write("norig.bag", w));
  EXPECT_NE(openError(o).find("no topic /cam/left/camera_info"), std::string::npos);
  o.rig = dir_ / "rig.yaml";
  io::saveRigFile(o.rig, tiny_->rig(), tiny_->T_v_c());
  o.truth = "/ground_truth";
  const auto data = openBagDataset(o);
  EXPECT_EQ(data->size(), 5u);
  ASSERT_TRUE(data->T_v_c());
  EXPECT_TRUE(data->T_v_c()->isApprox(*tiny_->T_v_c(), 1e-9));
  EXPECT_TRUE(data->groundTruth());
}

TEST_F(BagDatasetTest, NamedInfoTopicsAndTheOnesBeside) {
  EXPECT_EQ(infoTopicBeside("/cam/left/image_rect"), "/cam/left/camera_info");
  EXPECT_EQ(infoTopicBeside("image"), "camera_info");
  auto o = topics(write("info.bag"));
  o.left_info = "/elsewhere/camera_info";
  const std::string e = openError(o);
  EXPECT_NE(e.find("no topic /elsewhere/camera_info"), std::string::npos) << e;
  EXPECT_NE(e.find("/cam/left/camera_info (sensor_msgs/CameraInfo, 5 messages)"), std::string::npos)
      << e;
}

TEST_F(BagDatasetTest, RefusesWhatItCannotRead) {
  EXPECT_NE(openError(topics(dir_ / "none.bag")).find("none.bag: bag file not found"),
            std::string::npos);
  std::ofstream(dir_ / "junk.bag") << "not a bag at all, just some bytes\n";
  EXPECT_NE(openError(topics(dir_ / "junk.bag")).find("junk.bag: not a readable rosbag"),
            std::string::npos);
  BagWriteOptions w;
  w.encoding = "32FC1";
  std::string e = openError(topics(write("float.bag", w)));
  EXPECT_NE(e.find("topic /cam/left/image_rect: image encoding '32FC1' is not supported"),
            std::string::npos)
      << e;
  w = {};
  w.info_width = 80;
  e = openError(topics(write("size.bag", w)));
  EXPECT_NE(e.find("image 64x48"), std::string::npos) << e;
  EXPECT_NE(e.find("does not match camera_info /cam/left/camera_info (80x48)"), std::string::npos)
      << e;
  w = {};
  w.right_delay = 0.03;
  e = openError(topics(write("late.bag", w)));
  EXPECT_NE(e.find("no left/right image pairs within 0.005"), std::string::npos) << e;
  EXPECT_NE(e.find("the closest left and right are 0.03"), std::string::npos) << e;
  auto o = topics(dir_ / "late.bag");
  o.sync_tolerance = 0.04;
  EXPECT_EQ(openBagDataset(o)->size(), 5u);
}

}  // namespace
}  // namespace vtr::rosbag_io
