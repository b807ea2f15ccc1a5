#include "vtr/calibration/image_pairs.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace vtr::calibration
