#include "vtr/calibration/calibrate_folder.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "vtr/calibration/calibration_error.hpp"
#include "vtr/calibration/calibration_page.hpp"
#include "vtr/calibration/row_offset.hpp"
#include "vtr/io/test_folder.hpp"

namespace vtr::calibration {
namespace {

namespace fs = std::filesystem;

const fs::path kChessboard = fs::path(VTR_SHARED_DATA_DIR) / "opencv-stereo-calib" / "chessboard";

BoardConfig sampleBoard() {
  BoardConfig board;
  board.cols = 9;
  board.rows = 6;
  board.square = 0.025;
  return board;
}

const CalibrationRun& sampleRun() {
  static const CalibrationRun run = calibrateFolder(kChessboard, sampleBoard(), false);
  return run;
}

// OpenCV's samples/cpp/stereo_calib.cpp on the same pairs (its own 13-pair
// list / all 14): RMS 0.634 / 0.660 px, |T| 83.58 / 83.48 mm (measured with
// the sample's calibration code built against Debian's OpenCV 4.6). Ours is
// lower for two reasons, each measured on the same 14 pairs: the sample's
// cornerSubPix window of 23x23 px pulls the corners of pair 02 up to 6 px
// off (0.660 -> 0.535 with our window), and its restricted model (same focal
// length, no tangential distortion, k1 k2 k6) fits less well (0.436 with
// its corners and our model, 0.217 with both).
TEST(CalibrateFolder, OpenCvSampleGivesALowErrorAndAConsistentBaseline) {
  const CalibrationRun& run = sampleRun();
  const StereoCalibration& c = run.calibration;
  ASSERT_EQ(run.detections.size(), 14u);
  EXPECT_EQ(c.pairs.size(), 14u);
  EXPECT_EQ(run.image_size, cv::Size(640, 480));
  EXPECT_LT(c.rms, 0.30);
  EXPECT_GT(c.rms, 0.10);
  for (const PairResult& p : c.pairs) {
    EXPECT_LT(p.rms_left, 0.5) << p.name;
    EXPECT_LT(p.rms_right, 0.5) << p.name;
  }
  // Baseline: the joint fit, every pair's own board poses and OpenCV's sample agree.
  const double b = c.rectified.rig.baseline;
  EXPECT_NEAR(b, 0.0835, 0.0010);
  for (const PairResult& p : c.pairs) EXPECT_NEAR(p.baseline, b, 0.0015) << p.name;
  // The rig measures the board: adjacent corners triangulate 25 mm apart.
  EXPECT_NEAR(run.check.square, 0.025, 0.0001);
  EXPECT_LT(run.check.median_row_offset, 0.2);
  std::cout << "RMS " << c.rms << " px, baseline " << 1000.0 * b << " mm, square "
            << 1000.0 * run.check.square << " mm, corner rows " << run.check.median_row_offset
            << " px\n";
}

TEST(CalibrateFolder, RectifiedPairsHaveMatchedFeaturesOnTheSameRow) {
  const CalibrationRun& run = sampleRun();
  const camera::RectifiedStereo& r = run.calibration.rectified;
  const camera::StereoRemap maps = camera::rectifyMaps(r.raw, r.rig);
  std::vector<RowMatch> all;
  for (const PairDetection& d : run.detections) {
    const PairImages raw = loadPair(d.pair);
    cv::Mat left, right;
    maps.apply(raw.left, raw.right, &left, &right);
    const auto matches = matchAcrossRows(left, right);
    all.insert(all.end(), matches.begin(), matches.end());
  }
  const double dy = medianAbsRowOffset(all);
  std::cout << all.size() << " matches in 14 rectified pairs, median |dy| " << dy << " px\n";
  EXPECT_GT(all.size(), 500u);
  EXPECT_LE(dy, 0.5);
}

TEST(CalibrateFolder, SideBySideImagesGiveTheSameCalibration) {
  io::testing::TestFolder dir("sbs");
  for (const PairDetection& d : sampleRun().detections) {
    const PairImages images = loadPair(d.pair);
    cv::Mat both;
    cv::hconcat(images.left, images.right, both);
    cv::imwrite((dir.path() / ("frame" + d.pair.name + ".png")).string(), both);
  }
  const CalibrationRun run = calibrateFolder(dir.path(), sampleBoard(), true);
  EXPECT_EQ(run.image_size, cv::Size(640, 480));
  EXPECT_NEAR(run.calibration.rms, sampleRun().calibration.rms, 1e-9);
  EXPECT_NEAR(run.calibration.rectified.rig.baseline,
              sampleRun().calibration.rectified.rig.baseline, 1e-9);
}

TEST(CalibrateFolder, PageShowsEveryPairAndARectifiedPair) {
  const cv::Mat page = drawCalibrationPage(sampleRun(), sampleBoard());
  EXPECT_EQ(page.cols, 1280);
  EXPECT_GT(page.rows, 5 * 160 + 640 / 2);
  EXPECT_EQ(page.type(), CV_8UC3);
}

}  // namespace
}  // namespace vtr::calibration
