#pragma once
// Test helper: renders a calibration board (chessboard or ChArUco) as two
// ideal pinhole cameras see it, so calibration tests know the answer.
//
// The board texture is drawn flat; its homography from board metres to
// texture pixels is fitted to the board's own corners found in it. A view is
// the texture warped by K [r1 r2 t] H_tex_board^-1, rendered at twice the size
// and averaged down (INTER_AREA) against aliasing.
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "vtr/calibration/board.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::calibration::testing {

struct BoardTexture {
  cv::Mat image;            ///< CV_8UC1
  cv::Matx33d H_tex_board;  ///< board metres (x, y, 1) -> texture pixels
};

inline cv::Mat drawFlatBoard(const BoardConfig& board, int px_per_square) {
  const int margin = px_per_square;
  if (board.type == BoardType::kCharuco) {
    auto dictionary = cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
    auto charuco =
        cv::aruco::CharucoBoard::create(board.cols, board.rows, static_cast<float>(board.square),
                                        static_cast<float>(board.marker), dictionary);
    cv::Mat image;
    charuco->draw(
        {board.cols * px_per_square + 2 * margin, board.rows * px_per_square + 2 * margin}, image,
        margin);
    return image;
  }
  const int squares_x = board.cols + 1, squares_y = board.rows + 1;
  cv::Mat image(squares_y * px_per_square + 2 * margin, squares_x * px_per_square + 2 * margin,
                CV_8UC1, cv::Scalar(255));
  for (int r = 0; r < squares_y; ++r) {
    for (int c = 0; c < squares_x; ++c) {
      if ((r + c) % 2 == 0) {
        image(cv::Rect(margin + c * px_per_square, margin + r * px_per_square, px_per_square,
                       px_per_square))
            .setTo(0);
      }
    }
  }
  return image;
}

/// The texture and its exact homography: a square edge at k px lies at
/// k - 0.5 in pixel-centre coordinates; chessboard corner (0, 0) is one square
/// into the board, ChArUco's chessboardCorners already count that square.
/// Checked against the corners found in the texture.
inline BoardTexture makeTexture(const BoardConfig& board) {
  constexpr int kPx = 60;
  BoardTexture t;
  t.image = drawFlatBoard(board, kPx);
  const double scale = kPx / board.square;
  const double offset = (board.type == BoardType::kCharuco ? kPx : 2 * kPx) - 0.5;
  t.H_tex_board = cv::Matx33d(scale, 0, offset, 0, scale, offset, 0, 0, 1);
  const BoardDetector detector(board);
  const BoardDetection found = detector.detect(t.image);
  if (found.corners.size() < 4) throw std::runtime_error("synthetic board: texture not detected");
  for (std::size_t k = 0; k < found.corners.size(); ++k) {
    const cv::Point3f& p = detector.points()[static_cast<std::size_t>(found.ids[k])];
    const cv::Vec3d q = t.H_tex_board * cv::Vec3d(p.x, p.y, 1.0);
    if (cv::norm(cv::Point2d(q[0], q[1]) - cv::Point2d(found.corners[k])) > 0.25)
      throw std::runtime_error("synthetic board: texture homography does not fit its corners");
  }
  return t;
}

/// The board as a pinhole camera K (no distortion) at T_c_b sees it, on grey.
inline cv::Mat renderView(const BoardTexture& tex, const cv::Matx33d& K,
                          const geometry::Transform& T_c_b, cv::Size size) {
  // At twice the size: u2 = 2 u + 0.5, so that INTER_AREA maps pixel centres back.
  const cv::Matx33d K2(2 * K(0, 0), 0, 2 * K(0, 2) + 0.5, 0, 2 * K(1, 1), 2 * K(1, 2) + 0.5, 0, 0,
                       1);
  const Eigen::Matrix3d C = T_c_b.linear();
  const Eigen::Vector3d t = T_c_b.translation();
  const cv::Matx33d Rt(C(0, 0), C(0, 1), t.x(), C(1, 0), C(1, 1), t.y(), C(2, 0), C(2, 1), t.z());
  const cv::Matx33d H = K2 * Rt * tex.H_tex_board.inv();
  cv::Mat big, out;
  cv::warpPerspective(tex.image, big, H, {2 * size.width, 2 * size.height}, cv::INTER_LINEAR,
                      cv::BORDER_CONSTANT, cv::Scalar(128));
  cv::resize(big, out, size, 0, 0, cv::INTER_AREA);
  return out;
}

/// Board pose with its centre at p_c (camera frame), tilted about the camera's
/// x and y axes by the given angles (radians).
inline geometry::Transform boardPose(const BoardConfig& board, const geometry::Vec3& p_c,
                                     double tilt_x, double tilt_y) {
  const cv::Size inner = innerCorners(board);
  const geometry::Vec3 centre_b(0.5 * (inner.width - 1) * board.square,
                                0.5 * (inner.height - 1) * board.square, 0.0);
  const geometry::Mat3 C =
      geometry::expSO3({tilt_x, 0.0, 0.0}) * geometry::expSO3({0.0, tilt_y, 0.0});
  return geometry::makeTransform(C, p_c - C * centre_b);
}

struct BoardView {
  geometry::Vec3 centre;  ///< board centre in the left camera, m
  double tilt_x = 0.0, tilt_y = 0.0;
};

/// A stereo rig of two ideal cameras 12 cm apart and writers for pair folders.
struct SyntheticRig {
  cv::Size size{640, 480};
  cv::Matx33d K_left{500, 0, 320, 0, 500, 240, 0, 0, 1};
  cv::Matx33d K_right{505, 0, 316, 0, 505, 243, 0, 0, 1};
  geometry::Transform T_r_l =
      geometry::makeTransform(geometry::expSO3({0.004, -0.008, 0.002}), {-0.12, 0.001, 0.0});

  /// Writes leftNN.png / rightNN.png for every view into `dir`.
  void writePairs(const std::string& dir, const BoardConfig& board,
                  const std::vector<BoardView>& views) const {
    const BoardTexture tex = makeTexture(board);
    for (std::size_t i = 0; i < views.size(); ++i) {
      const geometry::Transform T_l_b =
          boardPose(board, views[i].centre, views[i].tilt_x, views[i].tilt_y);
      char name[32];
      std::snprintf(name, sizeof(name), "%02zu.png", i);
      cv::imwrite(dir + "/left" + name, renderView(tex, K_left, T_l_b, size));
      cv::imwrite(dir + "/right" + name, renderView(tex, K_right, T_r_l * T_l_b, size));
    }
  }
};

/// Ten views all over the image, 0.55 to 0.95 m away, tilted up to 30 degrees.
inline std::vector<BoardView> variedViews() {
  const double d = M_PI / 180.0;
  return {{{0.0, 0.0, 0.6}, 0.0, 0.0},
          {{-0.05, -0.08, 0.7}, 20 * d, -25 * d},
          {{0.10, -0.08, 0.65}, -20 * d, 25 * d},
          {{-0.10, 0.08, 0.75}, -15 * d, -20 * d},
          {{0.10, 0.09, 0.7}, 25 * d, 20 * d},
          {{0.0, 0.0, 0.95}, 10 * d, 30 * d},
          {{-0.15, 0.0, 0.9}, 0.0, -30 * d},
          {{0.12, 0.0, 0.55}, 0.0, 15 * d},
          {{0.0, -0.12, 0.85}, 30 * d, 0.0},
          {{0.0, 0.12, 0.8}, -30 * d, 5 * d}};
}

}  // namespace vtr::calibration::testing
