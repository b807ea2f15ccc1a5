#include "vtr/io/karlsruhe_dataset.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "vtr/io/dataset_files.hpp"
#include "vtr/io/test_folder.hpp"

namespace vtr::io {
namespace {

namespace fs = std::filesystem;
const std::string kKarlsruhe = testing::sharedData("karlsruhe-2010_03_09_drive_0023");

TEST(KarlsruheDataset, OpensWithRigImagesAndTimes) {
  const auto ds = openDataset(kKarlsruhe);
  EXPECT_EQ(ds->layout(), "karlsruhe");
  ASSERT_EQ(ds->size(), 112u);
  EXPECT_NEAR(ds->rig().fx, 645.2401, 1e-3);
  EXPECT_NEAR(ds->rig().cx, 635.9587, 1e-3);
  EXPECT_NEAR(ds->rig().cy, 194.1291, 1e-3);
  EXPECT_NEAR(ds->rig().baseline, 0.5707, 1e-3);
  EXPECT_EQ(ds->rig().width, 1344);
  EXPECT_EQ(ds->rig().height, 372);
  const camera::StereoPair images = ds->load(111);
  EXPECT_EQ(images.left.cols, 1344);
  EXPECT_EQ(images.left.rows, 372);
  EXPECT_EQ(images.right.size(), images.left.size());
  EXPECT_FALSE(ds->T_v_c().has_value());
  // insdata.txt times (ns) are usable: ~10 Hz.
  const double dt = (ds->timestamp(111) - ds->timestamp(0)) / 111.0;
  EXPECT_NEAR(dt, 0.1, 0.01);
}

TEST(KarlsruheDataset, GroundTruthIsTranslationOnlyEastNorthUp) {
  const auto gt = openDataset(kKarlsruhe)->groundTruth();
  ASSERT_TRUE(gt.has_value());
  EXPECT_TRUE(gt->translation_only);
  ASSERT_EQ(gt->T_w_c.size(), 112u);
  // First row of insdata.txt: x y z = -4913.8186204098 -1208.8158587134 115.8571701050.
  EXPECT_NEAR(gt->T_w_c[0]->translation().x(), -4913.8186204098, 1e-9);
  EXPECT_NEAR(gt->T_w_c[0]->translation().y(), -1208.8158587134, 1e-9);
  EXPECT_TRUE(gt->T_w_c[0]->linear().isIdentity());
  double length = 0.0;
  for (std::size_t i = 1; i < 112; ++i) {
    length += (gt->T_w_c[i]->translation() - gt->T_w_c[i - 1]->translation()).norm();
  }
  // Summed from insdata.txt x y z (rough GPS/INS: trust the shape, not the scale).
  EXPECT_NEAR(length, 93.65, 0.05);
}

TEST(KarlsruheDataset, LeftRightCountMismatchIsReported) {
  testing::TestFolder dir("karlsruhe");
  fs::copy_file(kKarlsruhe + "/calib.txt", dir.path() / "calib.txt");
  fs::create_directories(dir.path() / "images");
  fs::copy_file(kKarlsruhe + "/images/I1_000000.png", dir.path() / "images/I1_000000.png");
  fs::copy_file(kKarlsruhe + "/images/I1_000001.png", dir.path() / "images/I1_000001.png");
  fs::copy_file(kKarlsruhe + "/images/I2_000000.png", dir.path() / "images/I2_000000.png");
  try {
    openDataset(dir.path());
    FAIL() << "expected DatasetError";
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("left/right count mismatch"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("images"), std::string::npos) << e.what();
  }
}

// Found by fuzz/karlsruhe_dataset.cpp: a roi beyond int was cast to int (undefined behaviour).
TEST(KarlsruheDataset, RoiMustGiveAWholeNumberOfPixels) {
  testing::TestFolder dir("karlsruhe");
  fs::create_directories(dir.path() / "images");
  std::string calib;
  for (const std::string& line : readLines(kKarlsruhe + "/calib.txt"))
    calib += (line.starts_with("roi:") ? "roi: 0 4.41e+12 0 371" : line) + "\n";
  testing::writeText(dir.path() / "calib.txt", calib);
  try {
    openDataset(dir.path());
    FAIL() << "expected DatasetError";
  } catch (const DatasetError& e) {
    EXPECT_EQ(std::string(e.what()),
              (dir.path() / "calib.txt").string() +
                  ": calibration key 'roi' width must be a whole number of pixels in [1, 100000], "
                  "got 4.41e+12");
  }
}

TEST(KarlsruheDataset, NoTimestampsFallsBackToTenHertz) {
  testing::TestFolder dir("karlsruhe");
  fs::copy_file(kKarlsruhe + "/calib.txt", dir.path() / "calib.txt");
  fs::create_directories(dir.path() / "images");
  for (const char* name : {"I1_000000.png", "I1_000001.png", "I2_000000.png", "I2_000001.png"}) {
    fs::copy_file(kKarlsruhe + "/images/" + name, dir.path() / "images" / name);
  }
  const auto ds = openDataset(dir.path());
  ASSERT_EQ(ds->size(), 2u);
  EXPECT_DOUBLE_EQ(ds->timestamp(1) - ds->timestamp(0), 0.1);
  EXPECT_FALSE(ds->groundTruth().has_value());
}

TEST(KarlsruheDataset, InsDataMustHaveARowPerFrameInOrder) {
  testing::TestFolder dir("karlsruhe");
  fs::copy_file(kKarlsruhe + "/calib.txt", dir.path() / "calib.txt");
  fs::create_directories(dir.path() / "images");
  for (const char* name : {"I1_000000.png", "I1_000001.png", "I2_000000.png", "I2_000001.png"}) {
    fs::copy_file(kKarlsruhe + "/images/" + name, dir.path() / "images" / name);
  }
  const auto rows = readLines(kKarlsruhe + "/insdata.txt");
  const fs::path ins = dir.path() / "insdata.txt";
  const auto errorOf = [&] {
    try {
      openDataset(dir.path());
    } catch (const DatasetError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  testing::writeText(ins, rows[0] + "\n");  // shorter than the image list
  EXPECT_NE(errorOf().find("insdata.txt: has 1 rows for 2 frames"), std::string::npos) << errorOf();
  testing::writeText(ins, rows[1] + "\n" + rows[0] + "\n");
  EXPECT_NE(errorOf().find("insdata.txt:2: timestamp"), std::string::npos) << errorOf();
  testing::writeText(ins, rows[0] + "\n" + rows[1] + "\n");
  EXPECT_EQ(errorOf(), "");
}

}  // namespace
}  // namespace vtr::io
