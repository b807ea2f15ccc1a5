#include "vtr/calibration/image_pairs.hpp"

#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include "vtr/calibration/calibrate_folder.hpp"
#include "vtr/calibration/calibration_error.hpp"
#include "vtr/io/test_folder.hpp"

namespace vtr::calibration {
namespace {

namespace fs = std::filesystem;

const fs::path kData = fs::path(VTR_SHARED_DATA_DIR) / "opencv-stereo-calib";

void writeImage(const fs::path& file, cv::Size size) {
  cv::imwrite(file.string(), cv::Mat(size, CV_8UC1, cv::Scalar(100)));
}

/// The CalibrationError message of f(), or "".
template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const CalibrationError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_CONTAINS(text, part)                          \
  EXPECT_NE(std::string(text).find(part), std::string::npos) \
      << "want '" << (part) << "' in: " << (text)

BoardConfig nineBySix() {
  BoardConfig b;
  b.square = 0.025;
  return b;
}

TEST(ImagePairs, PairsTheOpenCvSampleByNumber) {
  const auto pairs = listImagePairs(kData / "chessboard", false);
  ASSERT_EQ(pairs.size(), 14u);
  EXPECT_EQ(pairs[0].name, "01");
  EXPECT_EQ(pairs[0].left.filename(), "left01.jpg");
  EXPECT_EQ(pairs[13].right.filename(), "right14.jpg");
}

// MRPT writes 0_left.jpg / 0_right.jpg, ROS camera_calibration left-0000.png / right-0000.png.
TEST(ImagePairs, PairsMrptAndRosNames) {
  for (const auto& [left, right, first] : {std::tuple{"%d_left.png", "%d_right.png", "0"},
                                           {"left-%04d.png", "right-%04d.png", "0000"},
                                           {"Cam_Left_%d.png", "Cam_Right_%d.png", "Cam_0"}}) {
    io::testing::TestFolder dir("pairs");
    char name[64];
    for (int i = 0; i < 3; ++i) {
      std::snprintf(name, sizeof name, left, i);
      writeImage(dir.path() / name, {64, 48});
      std::snprintf(name, sizeof name, right, i);
      writeImage(dir.path() / name, {64, 48});
    }
    writeImage(dir.path() / "board.png", {64, 48});  // neither side: not a calibration image
    io::testing::writeText(dir.path() / "ost.yaml", "camera_name: narrow_stereo\n");
    const auto pairs = listImagePairs(dir.path(), false);
    ASSERT_EQ(pairs.size(), 3u) << left;
    EXPECT_EQ(pairs[0].name, first) << left;
    std::snprintf(name, sizeof name, right, 2);
    EXPECT_EQ(pairs[2].right.filename(), name);
    EXPECT_EQ(loadPair(pairs[2]).left.size(), cv::Size(64, 48));
  }
}

TEST(ImagePairs, UnpairedAndDoubledImagesAreNamedWithThePartnerLookedFor) {
  io::testing::TestFolder dir("pairs");
  writeImage(dir.path() / "0_left.png", {64, 48});
  writeImage(dir.path() / "0_right.png", {64, 48});
  writeImage(dir.path() / "1_left.png", {64, 48});
  EXPECT_EQ(errorOf([&] { listImagePairs(dir.path(), false); }),
            (dir.path() / "1_left.png").string() +
                ": no right image to pair it with (no 1_right.png; 2 left images, 1 right)");
  fs::rename(dir.path() / "1_left.png", dir.path() / "right-7.png");
  EXPECT_EQ(errorOf([&] { listImagePairs(dir.path(), false); }),
            (dir.path() / "right-7.png").string() +
                ": no left image to pair it with (no left-7.png; 1 left images, 2 right)");
  fs::remove(dir.path() / "right-7.png");
  writeImage(dir.path() / "0_Left.png", {64, 48});
  EXPECT_EQ(
      errorOf([&] { listImagePairs(dir.path(), false); }),
      (dir.path() / "0_Left.png").string() + " and 0_left.png are both the left image of pair 0");
}

TEST(ImagePairs, FoldersAndSideBySide) {
  io::testing::TestFolder dir("pairs");
  fs::create_directories(dir.path() / "left");
  fs::create_directories(dir.path() / "right");
  writeImage(dir.path() / "left/a.png", {64, 48});
  writeImage(dir.path() / "right/a.png", {64, 48});
  const auto pairs = listImagePairs(dir.path(), false);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].name, "a.png");
  io::testing::TestFolder sbs("pairs");
  writeImage(sbs.path() / "f0.png", {128, 48});
  const auto split = loadPair(listImagePairs(sbs.path(), true).at(0));
  EXPECT_EQ(split.left.size(), cv::Size(64, 48));
  EXPECT_EQ(split.right.size(), cv::Size(64, 48));
  writeImage(sbs.path() / "f0.png", {127, 48});
  EXPECT_CONTAINS(errorOf([&] { loadPair(listImagePairs(sbs.path(), true).at(0)); }), "odd width");
}

TEST(ImagePairs, BadFoldersAreNamed) {
  io::testing::TestFolder dir("pairs");
  EXPECT_CONTAINS(errorOf([&] { listImagePairs(dir.path(), false); }), "no calibration images");
  EXPECT_CONTAINS(errorOf([&] { listImagePairs(dir.path() / "nope", false); }), "folder not found");
  writeImage(dir.path() / "left01.png", {64, 48});
  writeImage(dir.path() / "left02.png", {64, 48});
  writeImage(dir.path() / "right01.png", {64, 48});
  const std::string unpaired = errorOf([&] { listImagePairs(dir.path(), false); });
  EXPECT_CONTAINS(unpaired, "left02.png: no right image");
  EXPECT_CONTAINS(unpaired, "2 left images, 1 right");
  writeImage(dir.path() / "right02.png", {32, 48});
  EXPECT_CONTAINS(errorOf([&] { loadPair(listImagePairs(dir.path(), false).at(1)); }),
                  "right02.png: is 32x48 but left02.png is 64x48");
}

TEST(ImagePairs, PairsOfDifferentSizesAreNamed) {
  io::testing::TestFolder dir("pairs");
  for (const char* name : {"left01.jpg", "right01.jpg"})
    fs::copy_file(kData / "chessboard" / name, dir.path() / name);
  writeImage(dir.path() / "left02.png", {320, 240});
  writeImage(dir.path() / "right02.png", {320, 240});
  EXPECT_CONTAINS(errorOf([&] { calibrateFolder(dir.path(), nineBySix(), false); }),
                  "left02.png: is 320x240 but the first pair is 640x480");
}

TEST(ImagePairs, NoBoardAnywhereIsExplained) {
  io::testing::TestFolder dir("pairs");
  fs::copy_file(kData / "left_right_pair/left.jpg", dir.path() / "left1.jpg");
  fs::copy_file(kData / "left_right_pair/right.jpg", dir.path() / "right1.jpg");
  const std::string error = errorOf([&] { calibrateFolder(dir.path(), nineBySix(), false); });
  EXPECT_CONTAINS(error, "9x6 board's inner corners were not found");
  EXPECT_CONTAINS(error, "check --board");
}

TEST(ImagePairs, WrongBoardSizeFindsNothing) {
  io::testing::TestFolder dir("pairs");
  for (const char* name : {"left01.jpg", "right01.jpg", "left02.jpg", "right02.jpg"})
    fs::copy_file(kData / "chessboard" / name, dir.path() / name);
  BoardConfig board = nineBySix();
  board.cols = 10;
  board.rows = 7;  // squares instead of inner corners
  EXPECT_CONTAINS(errorOf([&] { calibrateFolder(dir.path(), board, false); }),
                  "not found in both images of any of the 2 pairs");
}

TEST(ImagePairs, UnreadableImageIsNamed) {
  io::testing::TestFolder dir("pairs");
  io::testing::writeText(dir.path() / "left1.png", "not a png");
  io::testing::writeText(dir.path() / "right1.png", "not a png");
  EXPECT_CONTAINS(errorOf([&] { loadPair(listImagePairs(dir.path(), false).at(0)); }),
                  "left1.png: unreadable or corrupt image");
}

// cv::imread throws (validateInputImageSize) for a header claiming more pixels than
// CV_IO_MAX_IMAGE_PIXELS; that escaped as OpenCV's own text, naming no file. The header is
// now read first (io/image_header.hpp) and the image refused before OpenCV sees it.
TEST(ImagePairs, AnImageOpenCvThrowsOnIsNamed) {
  io::testing::TestFolder dir("pairs");
  io::testing::writeText(dir.path() / "left1.pgm", std::string("P5\n100000 100000\n255\n") + '\0');
  writeImage(dir.path() / "right1.pgm", {64, 48});
  EXPECT_EQ(errorOf([&] { loadPair(listImagePairs(dir.path(), false).at(0)); }),
            (dir.path() / "left1.pgm").string() +
                ": image is 100000x100000 (10000000000 pixels), more than the cap of 50000000");
}

// Any cv::Exception becomes a CalibrationError naming what was being worked on.
TEST(ImagePairs, OpenCvExceptionsBecomeCalibrationErrors) {
  const std::string error = errorOf([] {
    orCalibrationError("board.png", [] {
      std::vector<cv::Point2f> corners;  // a 2x2 pattern: OpenCV refuses it
      return cv::findChessboardCorners(cv::Mat(48, 64, CV_8UC1, cv::Scalar(0)), {2, 2}, corners);
    });
  });
  EXPECT_EQ(error,
            "board.png: OpenCV failed in findChessboardCorners: Both width and height of the "
            "pattern should have bigger than 2");
  EXPECT_EQ(orCalibrationError("x", [] { return 42; }), 42);
}

}  // namespace
}  // namespace vtr::calibration
