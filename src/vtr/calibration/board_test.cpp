#include "vtr/calibration/board.hpp"

#include <gtest/gtest.h>

#include "vtr/calibration/testing/synthetic_board.hpp"

namespace vtr::calibration {
namespace {

std::string errorOf(const BoardConfig& b) { return validationError(b).value_or(""); }

TEST(Board, ParsesSizesAndRefusesNonsense) {
  EXPECT_EQ(parseBoardSize("9x6"), std::make_pair(9, 6));
  EXPECT_EQ(parseBoardSize("12X8"), std::make_pair(12, 8));
  for (const char* bad : {"9by6", "9x", "x6", "9x6x2", "", "nine x six", "9x6.5"}) {
    EXPECT_THROW(parseBoardSize(bad), std::invalid_argument) << bad;
  }
  EXPECT_THROW(parseBoardType("circles"), std::invalid_argument);
  BoardConfig b;
  b.square = 0.025;
  EXPECT_EQ(errorOf(b), "");
  b.cols = 1;
  EXPECT_EQ(errorOf(b), "--board 1x6: each side needs 3 to 100 inner corners");
  b.cols = 9;
  b.rows = 1000;
  EXPECT_EQ(errorOf(b), "--board 9x1000: each side needs 3 to 100 inner corners");
  b.rows = 6;
  for (double square : {0.0, -0.02, 1e-300, 0.00099, 1.001, std::nan("")}) {
    b.square = square;
    EXPECT_NE(errorOf(b).find(": the side of a square must be 0.001 to 1 m (1 mm to 1 m)"),
              std::string::npos)
        << square << ": " << errorOf(b);
  }
  b.square = 1e-300;
  EXPECT_EQ(errorOf(b), "--square 1e-300: the side of a square must be 0.001 to 1 m (1 mm to 1 m)");
  b.square = 25.0;
  EXPECT_EQ(errorOf(b),
            "--square 25: the side of a square must be 0.001 to 1 m (1 mm to 1 m); 25 mm is 0.025");
  for (double square : {0.001, 0.025, 1.0}) {
    b.square = square;
    EXPECT_EQ(errorOf(b), "") << square;
  }
}

// cv::findChessboardCorners throws for fewer than 3 inner corners either way: refused before.
TEST(Board, ChessboardsNeedThreeInnerCornersEachWay) {
  BoardConfig b;
  b.square = 0.025;
  for (auto [cols, rows] : {std::pair{2, 2}, {2, 6}, {9, 2}}) {
    b.cols = cols;
    b.rows = rows;
    EXPECT_EQ(errorOf(b), "--board " + std::to_string(cols) + "x" + std::to_string(rows) +
                              ": each side needs 3 to 100 inner corners");
    EXPECT_THROW(BoardDetector{b}, std::invalid_argument);
  }
  b.cols = 3;
  b.rows = 3;
  EXPECT_EQ(errorOf(b), "");
  const BoardDetector detector(b);  // OpenCV's smallest pattern: searched for without throwing
  EXPECT_FALSE(detector.detect(cv::Mat(48, 64, CV_8UC1, cv::Scalar(128))).found());
}

TEST(Board, CharucoNeedsAMarkerAndAKnownDictionary) {
  BoardConfig b;
  b.type = BoardType::kCharuco;
  b.cols = 8;
  b.rows = 6;
  b.square = 0.04;
  EXPECT_EQ(errorOf(b),
            "--marker 0: the side of a marker must be at least 0.0005 m and smaller than the "
            "square (0.04 m)");
  b.marker = 1e-300;  // cv::aruco::CharucoBoard::create asserted on it
  EXPECT_NE(errorOf(b).find("--marker 1e-300: the side of a marker must be at least"),
            std::string::npos);
  b.marker = 0.05;
  EXPECT_NE(errorOf(b).find("smaller than the square"), std::string::npos);
  b.marker = 0.03;
  b.dictionary = "DICT_9X9";
  EXPECT_NE(errorOf(b).find("unknown ArUco dictionary 'DICT_9X9'"), std::string::npos);
  b.dictionary = "DICT_4X4_50";
  b.cols = 20;
  b.rows = 20;
  EXPECT_NE(errorOf(b).find("needs 200 markers, DICT_4X4_50 has 50"), std::string::npos)
      << errorOf(b);
}

TEST(Board, FindsEveryCornerOfADrawnBoardWhereItWasDrawn) {
  for (BoardType type : {BoardType::kChessboard, BoardType::kCharuco}) {
    BoardConfig b;
    b.type = type;
    b.cols = type == BoardType::kCharuco ? 8 : 9;
    b.rows = 6;
    b.square = 0.04;
    b.marker = 0.03;
    const testing::BoardTexture tex = testing::makeTexture(b);
    const BoardDetector detector(b);
    const cv::Mat view =
        testing::renderView(tex, {500, 0, 320, 0, 500, 240, 0, 0, 1},
                            testing::boardPose(b, {0.02, -0.01, 0.7}, 0.3, -0.2), {640, 480});
    const BoardDetection found = detector.detect(view);
    const char* name = type == BoardType::kCharuco ? "charuco" : "chessboard";
    ASSERT_EQ(found.corners.size(), static_cast<std::size_t>(innerCorners(b).area())) << name;
    // Reproject the board points with the pose used to draw: sub-pixel agreement.
    const geometry::Transform T = testing::boardPose(b, {0.02, -0.01, 0.7}, 0.3, -0.2);
    double worst = 0.0;
    for (std::size_t k = 0; k < found.corners.size(); ++k) {
      const cv::Point3f& p = detector.points()[static_cast<std::size_t>(found.ids[k])];
      const geometry::Vec3 p_c = T * geometry::Vec3(p.x, p.y, p.z);
      const cv::Point2d expected(500 * p_c.x() / p_c.z() + 320, 500 * p_c.y() / p_c.z() + 240);
      worst = std::max(worst, cv::norm(cv::Point2d(found.corners[k]) - expected));
    }
    // ChArUco's window must stay clear of the markers: smaller, less precise.
    EXPECT_LT(worst, type == BoardType::kCharuco ? 0.25 : 0.15) << name;
  }
}

}  // namespace
}  // namespace vtr::calibration
