#include "vtr/io/kitti_raw_dataset.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "vtr/io/dataset_files.hpp"
#include "vtr/io/test_folder.hpp"

namespace vtr::io {
namespace {

const std::string kKitti = testing::sharedData("kitti-raw-2011_09_26_drive_0001");

double pathLength(const GroundTruth& gt) {
  double length = 0.0;
  for (std::size_t i = 1; i < gt.T_w_c.size(); ++i) {
    length += (gt.T_w_c[i]->translation() - gt.T_w_c[i - 1]->translation()).norm();
  }
  return length;
}

TEST(KittiRawDataset, OpensOuterFolderWithRigAndImages) {
  const auto ds = openDataset(kKitti);
  EXPECT_EQ(ds->layout(), "kitti-raw");
  EXPECT_EQ(ds->name(), "kitti-raw-2011_09_26_drive_0001");
  ASSERT_EQ(ds->size(), 108u);
  EXPECT_NEAR(ds->rig().fx, 721.5377, 1e-3);
  EXPECT_NEAR(ds->rig().fy, 721.5377, 1e-3);
  EXPECT_NEAR(ds->rig().cx, 609.5593, 1e-3);
  EXPECT_NEAR(ds->rig().cy, 172.854, 1e-3);
  EXPECT_NEAR(ds->rig().baseline, 0.5372, 1e-3);
  const camera::StereoPair images = ds->load(107);
  EXPECT_EQ(images.left.cols, 1242);
  EXPECT_EQ(images.left.rows, 375);
  EXPECT_EQ(images.right.size(), images.left.size());
  EXPECT_EQ(images.left.type(), CV_8UC1);
  // ~10 Hz: the 107 frame intervals of timestamps.txt span 11.04 s.
  EXPECT_NEAR(ds->timestamp(107) - ds->timestamp(0), 11.037, 0.01);
  EXPECT_DOUBLE_EQ(images.stamp, ds->timestamp(107));
}

TEST(KittiRawDataset, OpensSyncFolderToo) {
  const auto ds = openDataset(kKitti + "/2011_09_26_drive_0001_sync");
  EXPECT_EQ(ds->size(), 108u);
  EXPECT_NEAR(ds->rig().baseline, 0.5372, 1e-3);
  EXPECT_TRUE(ds->groundTruth().has_value());
}

TEST(KittiRawDataset, GroundTruthMovesForwardAlongCameraZ) {
  const auto ds = openDataset(kKitti);
  const auto gt = ds->groundTruth();
  ASSERT_TRUE(gt.has_value());
  EXPECT_FALSE(gt->translation_only);
  ASSERT_EQ(gt->T_w_c.size(), 108u);
  EXPECT_NEAR(pathLength(*gt), 107.0, 3.0);
  // Displacement over the sequence seen from the first camera: forward (+z).
  const geometry::Vec3 d = gt->T_w_c[0]->inverse() * gt->T_w_c[107]->translation();
  EXPECT_GT(d.z(), 0.95 * d.norm());
  // Each step is mostly +z in the camera of the step's start.
  for (std::size_t i = 0; i + 1 < 108; i += 10) {
    const geometry::Vec3 s = gt->T_w_c[i]->inverse() * gt->T_w_c[i + 1]->translation();
    EXPECT_GT(s.z(), 0.9 * s.norm()) << "frame " << i;
  }
}

TEST(KittiRawDataset, OxtsAndPoseFileAgree) {
  const auto ds = openDataset(kKitti);
  const auto lines = readLines(kKitti + "/gt_poses_imu_from_oxts_kitti_format.txt");
  const auto T_v_c = ds->T_v_c();
  ASSERT_TRUE(T_v_c.has_value());
  const auto gt = ds->groundTruth();
  for (std::size_t i : {0u, 50u, 107u}) {
    std::vector<double> v;
    ASSERT_TRUE(parseNumbers(lines[i], &v));
    const geometry::Transform T_w_c = transformFromRowMajor(v) * *T_v_c;
    EXPECT_LT((T_w_c.matrix() - gt->T_w_c[i]->matrix()).norm(), 1e-3) << "frame " << i;
  }
}

TEST(KittiRawDataset, MountLooksForwardFromVehicle) {
  const auto T_v_c = openDataset(kKitti)->T_v_c();
  ASSERT_TRUE(T_v_c.has_value());
  // Camera z (forward) is vehicle x, camera y (down) is vehicle -z.
  EXPECT_GT((T_v_c->linear() * geometry::Vec3::UnitZ()).x(), 0.99);
  EXPECT_LT((T_v_c->linear() * geometry::Vec3::UnitY()).z(), -0.99);
  // KITTI's camera 0 sits ~1.1 m forward of and ~0.7 m above the IMU.
  EXPECT_NEAR(T_v_c->translation().x(), 1.08, 0.1);
  EXPECT_NEAR(T_v_c->translation().z(), 0.73, 0.1);
}

TEST(KittiRawDataset, TimestampParsing) {
  EXPECT_NEAR(parseKittiTimestamp("1970-01-02 00:00:01.5", "x"), 86401.5, 1e-9);
  EXPECT_NEAR(parseKittiTimestamp("2012-02-29 23:59:60.5", "x"), 1330559999.0 + 1.5, 1e-6);
  EXPECT_THROW(parseKittiTimestamp("yesterday", "x"), DatasetError);
}

// Seen writing fuzz/calib_text.cpp: impossible dates and times were read as some other time.
TEST(KittiRawDataset, TimestampsMustBeRealDatesAndTimes) {
  for (const char* text : {"2011-13-26 13:02:25.9", "2011-02-29 13:02:25.9", "2011-09-31 13:02:25",
                           "2011-09-26 24:00:00", "2011-09-26 13:60:00", "2011-09-26 13:02:inf",
                           "2011-09-26 13:02:-1", "-2147483648-09-26 13:02:25"}) {
    try {
      parseKittiTimestamp(text, "timestamps.txt:3");
      ADD_FAILURE() << text << " was read";
    } catch (const DatasetError& e) {
      EXPECT_EQ(std::string(e.what()), std::string("timestamps.txt:3: timestamp '") + text +
                                           "' is not a valid date and time");
    }
  }
}

/// A two-frame KITTI raw copy: calibration files and the first two image pairs.
void makeTinyKitti(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  for (const char* f : {"calib_cam_to_cam.txt", "calib_velo_to_cam.txt", "calib_imu_to_velo.txt"}) {
    fs::copy_file(kKitti + "/" + f, dir / f);
  }
  const fs::path from = fs::path(kKitti) / "2011_09_26_drive_0001_sync";
  const fs::path to = dir / "2011_09_26_drive_0001_sync";
  for (const char* cam : {"image_00", "image_01"}) {
    fs::create_directories(to / cam / "data");
    for (const char* f : {"0000000000.png", "0000000001.png"}) {
      fs::copy_file(from / cam / "data" / f, to / cam / "data" / f);
    }
    const auto lines = readLines(from / cam / "timestamps.txt");
    testing::writeText(to / cam / "timestamps.txt", lines[0] + "\n" + lines[1] + "\n");
  }
}

std::string openError(const std::filesystem::path& dir) {
  try {
    openDataset(dir)->load(1);
  } catch (const DatasetError& e) {
    return e.what();
  }
  return "";
}

TEST(KittiRawDataset, TinyCopyOpensWithoutGroundTruth) {
  testing::TestFolder dir("kitti");
  makeTinyKitti(dir.path());
  const auto ds = openDataset(dir.path());
  EXPECT_EQ(ds->size(), 2u);
  EXPECT_FALSE(ds->groundTruth().has_value());  // no oxts/, no pose file
  EXPECT_TRUE(ds->T_v_c().has_value());
}

TEST(KittiRawDataset, BadCopiesAreNamed) {
  namespace fs = std::filesystem;
  testing::TestFolder dir("kitti");
  makeTinyKitti(dir.path());
  const fs::path sync = dir.path() / "2011_09_26_drive_0001_sync";
  fs::remove(sync / "image_01/data/0000000001.png");
  std::string error = openError(dir.path());
  EXPECT_NE(error.find("image_01/data/0000000001.png: right frame file not found"),
            std::string::npos)
      << error;
  fs::copy_file(sync / "image_01/data/0000000000.png", sync / "image_01/data/0000000001.png");
  testing::writeText(sync / "image_00/data/0000000001.png", "not a png at all");
  error = openError(dir.path());
  EXPECT_NE(error.find("image_00/data/0000000001.png: unreadable or corrupt"), std::string::npos)
      << error;
  testing::writeText(sync / "image_01/timestamps.txt", "2011-09-26 13:02:25.967790592\n");
  error = openError(dir.path());
  EXPECT_NE(error.find("image_01/timestamps.txt: has 1 timestamps, but there are more frames "
                       "(" +
                       (sync / "image_01/data/0000000001.png").string() + " has none)"),
            std::string::npos)
      << error;
  testing::writeText(sync / "image_01/timestamps.txt", "2011-09-26 13:02:25.9\nlater\n");
  error = openError(dir.path());
  EXPECT_NE(error.find("image_01/timestamps.txt:2: malformed timestamp"), std::string::npos)
      << error;
}

/// Replaces the value of `key` in the copy's calib_cam_to_cam.txt.
void setCalib(const std::filesystem::path& dir, const std::string& key, const std::string& value) {
  const std::filesystem::path file = dir / "calib_cam_to_cam.txt";
  std::string text;
  for (const std::string& line : readLines(file))
    text += (line.rfind(key + ":", 0) == 0 ? key + ": " + value : line) + "\n";
  testing::writeText(file, text);
}

TEST(KittiRawDataset, DamagedCalibrationNamesTheKeyAndTheProblem) {
  testing::TestFolder dir("kitti");
  makeTinyKitti(dir.path());
  setCalib(dir.path(), "R_rect_00", "nan 0 0 0 1 0 0 0 1");
  std::string error = openError(dir.path());
  EXPECT_NE(error.find("calib_cam_to_cam.txt: calibration key 'R_rect_00' does not hold finite "
                       "numbers ('nan 0 0 0 1 0 0 0 1')"),
            std::string::npos)
      << error;
  setCalib(dir.path(), "R_rect_00", "2 0 0 0 1 0 0 0 1");
  error = openError(dir.path());
  EXPECT_NE(error.find("calibration key 'R_rect_00' is not a rotation"), std::string::npos)
      << error;
  setCalib(dir.path(), "R_rect_00", "1 0 0 0 1 0 0 0 1");
  setCalib(dir.path(), "P_rect_00",
           "7.215377e+02 0.000000e+00 six0.9593e+02 0 0 7.215377e+02 1.72854e+02 0 0 0 1 0");
  error = openError(dir.path());
  EXPECT_NE(error.find("calibration key 'P_rect_00' does not hold finite numbers"),
            std::string::npos)
      << error;
  setCalib(dir.path(), "P_rect_00", "7.215377e+02 0 6.095593e+02 0 0 7.215377e+02 inf 0 0 0 1 0");
  EXPECT_NE(openError(dir.path()).find("'P_rect_00' does not hold finite numbers"),
            std::string::npos);
}

// Found by fuzz/karlsruhe_dataset.cpp in its roi: an image size beyond int was cast to int
// (undefined behaviour). S_rect_00 had the same cast.
TEST(KittiRawDataset, ImageSizeMustBeAWholeNumberOfPixels) {
  testing::TestFolder dir("kitti");
  makeTinyKitti(dir.path());
  setCalib(dir.path(), "S_rect_00", "1e300 3.750000e+02");
  std::string error = openError(dir.path());
  EXPECT_NE(error.find("calib_cam_to_cam.txt: calibration key 'S_rect_00' width must be a whole "
                       "number of pixels in [1, 100000], got 1e+300"),
            std::string::npos)
      << error;
  setCalib(dir.path(), "S_rect_00", "1.242000e+03 375.5");
  error = openError(dir.path());
  EXPECT_NE(error.find("calibration key 'S_rect_00' height must be a whole number of pixels in "
                       "[1, 100000], got 375.5"),
            std::string::npos)
      << error;
}

TEST(DatasetFiles, NumbersMustBeFinite) {
  std::vector<double> v;
  EXPECT_TRUE(parseNumbers("1, 2.5 -3e2", &v));
  EXPECT_EQ(v, (std::vector<double>{1.0, 2.5, -300.0}));
  EXPECT_FALSE(parseNumbers("1 nan 2", &v));
  EXPECT_FALSE(parseNumbers("inf", &v));
  EXPECT_FALSE(parseNumbers("-INF", &v));
  EXPECT_FALSE(parseNumbers("1e999", &v));
}

TEST(KittiRawDataset, TimestampsMustCoverEveryImageInOrder) {
  namespace fs = std::filesystem;
  testing::TestFolder dir("kitti");
  makeTinyKitti(dir.path());
  const fs::path sync = dir.path() / "2011_09_26_drive_0001_sync";
  const auto lines = readLines(sync / "image_00/timestamps.txt");
  testing::writeText(sync / "image_00/timestamps.txt", lines[0] + "\n");  // a line missing
  std::string error = openError(dir.path());
  EXPECT_NE(error.find("image_00/timestamps.txt: has 1 timestamps, but there are more frames"),
            std::string::npos)
      << error;
  testing::writeText(sync / "image_00/timestamps.txt", lines[1] + "\n" + lines[0] + "\n");
  error = openError(dir.path());
  EXPECT_NE(error.find("image_00/timestamps.txt:2: timestamp"), std::string::npos) << error;
  EXPECT_NE(error.find("is not after the one before"), std::string::npos) << error;
}

TEST(KittiRawDataset, MissingCalibrationNamesTheFile) {
  testing::TestFolder dir("kitti");
  std::filesystem::create_directories(dir.path() / "image_00" / "data");
  try {
    openDataset(dir.path());
    FAIL() << "expected DatasetError";
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("calib_cam_to_cam.txt"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vtr::io
