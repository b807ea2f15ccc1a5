#include "vtr/calibration/stereo_calibrator.hpp"

#include <gtest/gtest.h>

#include <iostream>

#include "vtr/calibration/calibrate_folder.hpp"
#include "vtr/calibration/calibration_error.hpp"
#include "vtr/calibration/testing/synthetic_board.hpp"
#include "vtr/io/test_folder.hpp"

namespace vtr::calibration {
namespace {

constexpr double kDeg = M_PI / 180.0;

BoardConfig chessboard() {
  BoardConfig b;
  b.cols = 9;
  b.rows = 6;
  b.square = 0.04;
  return b;
}

BoardConfig charuco() {
  BoardConfig b;
  b.type = BoardType::kCharuco;
  b.cols = 8;
  b.rows = 6;
  b.square = 0.04;
  b.marker = 0.03;
  return b;
}

/// Calibrates synthetic views; the error message, or "" on success (run in *out).
std::string calibrateViews(const BoardConfig& board, const std::vector<testing::BoardView>& views,
                           CalibrationRun* out = nullptr) {
  io::testing::TestFolder dir("calib");
  testing::SyntheticRig().writePairs(dir.path().string(), board, views);
  try {
    CalibrationRun run = calibrateFolder(dir.path(), board, false);
    if (out) *out = std::move(run);
  } catch (const CalibrationError& e) {
    return e.what();
  }
  return "";
}

void expectRecoversTheRig(const CalibrationRun& run, const char* what, double row_offset) {
  const testing::SyntheticRig truth;
  const camera::RawStereo& raw = run.calibration.rectified.raw;
  EXPECT_LT(run.calibration.rms, 0.1) << what;
  EXPECT_NEAR(raw.left.K(0, 0), truth.K_left(0, 0), 2.0) << what;
  EXPECT_NEAR(raw.right.K(1, 2), truth.K_right(1, 2), 2.0) << what;
  EXPECT_NEAR(run.calibration.rectified.rig.baseline, truth.T_r_l.translation().norm(), 0.0006)
      << what;
  const Eigen::AngleAxisd error(raw.T_r_l.linear() * truth.T_r_l.linear().transpose());
  const geometry::Vec3 error_deg = error.angle() * error.axis() / kDeg;
  std::cout << what << ": RMS " << run.calibration.rms << " px, f " << raw.left.K(0, 0)
            << ", baseline " << run.calibration.rectified.rig.baseline << " m, rotation error "
            << error_deg.transpose() << " deg, rows " << run.check.median_row_offset << " px\n";
  // About the baseline (x) a rotation error tilts the rows; about y it is a
  // toe-in that the board distances only weakly pin down.
  EXPECT_LT(std::abs(error_deg.x()), 0.03) << what;
  EXPECT_LT(error.angle(), 0.1 * kDeg) << what;
  EXPECT_LT(run.check.median_row_offset, row_offset) << what;
}

TEST(StereoCalibrator, RecoversASyntheticRigFromAChessboard) {
  CalibrationRun run;
  ASSERT_EQ(calibrateViews(chessboard(), testing::variedViews(), &run), "");
  for (const PairDetection& d : run.detections)
    EXPECT_TRUE(d.used) << d.pair.name << ": " << d.problem;
  expectRecoversTheRig(run, "chessboard", 0.05);
}

TEST(StereoCalibrator, RecoversASyntheticRigFromACharucoBoard) {
  CalibrationRun run;
  ASSERT_EQ(calibrateViews(charuco(), testing::variedViews(), &run), "");
  EXPECT_GE(run.calibration.pairs.size(), 9u);
  expectRecoversTheRig(run, "charuco", 0.1);
}

TEST(StereoCalibrator, RefusesASingleView) {
  const auto views = testing::variedViews();
  const std::string error = calibrateViews(chessboard(), {views[0]});
  EXPECT_NE(error.find("only 1 pair with the board found in both images"), std::string::npos)
      << error;
}

TEST(StereoCalibrator, RefusesBoardsAlwaysAtOneDistance) {
  auto views = testing::variedViews();
  for (auto& v : views) v.centre.z() = 0.75;
  const std::string error = calibrateViews(chessboard(), views);
  EXPECT_NE(error.find("always at about the same distance"), std::string::npos) << error;
}

TEST(StereoCalibrator, RefusesBoardsAlwaysFacingTheCamera) {
  auto views = testing::variedViews();
  for (auto& v : views) v.tilt_x = v.tilt_y = 0.0;
  const std::string error = calibrateViews(chessboard(), views);
  EXPECT_NE(error.find("within"), std::string::npos) << error;
  EXPECT_NE(error.find("deg of parallel"), std::string::npos) << error;
}

TEST(StereoCalibrator, RefusesBoardsAlwaysOnOneSide) {
  BoardConfig small = chessboard();
  small.square = 0.02;
  auto views = testing::variedViews();
  for (auto& v : views) {
    v.centre.x() = 0.2 * v.centre.z();  // right part of the left image
    v.centre.y() *= 0.3;
  }
  const std::string error = calibrateViews(small, views);
  EXPECT_NE(error.find("always on one side"), std::string::npos) << error;
}

TEST(StereoCalibrator, SwappedCamerasAreNamed) {
  io::testing::TestFolder dir("calib");
  testing::SyntheticRig rig;
  std::swap(rig.K_left, rig.K_right);
  rig.T_r_l = rig.T_r_l.inverse();
  auto views = testing::variedViews();
  for (auto& v : views) v.centre.x() -= 0.12;  // the views as the other camera saw them
  rig.writePairs(dir.path().string(), chessboard(), views);
  try {
    calibrateFolder(dir.path(), chessboard(), false);
    FAIL();
  } catch (const CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("swapped"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace vtr::calibration
