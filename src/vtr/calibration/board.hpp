#pragma once
// Calibration targets and finding them in an image.
//
//   chessboard  COLSxROWS inner corners (OpenCV's convention: the 9x6 sample
//               board has 10x7 squares), found with cv::findChessboardCorners
//               (at 1x, then 2x scale, as OpenCV's stereo_calib sample) and
//               refined with cv::cornerSubPix.
//   charuco     COLSxROWS squares with ArUco markers in the white ones
//               (cv::aruco::CharucoBoard, Debian's opencv contrib): inner corners
//               are found even when part of the board is hidden.
//
// Corners carry an id, their index in BoardDetector::points() (the board
// frame: z = 0 on the board; for a chessboard the first inner corner is the
// origin and corner id sits at (id % cols, id / cols) * square).
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

namespace vtr::calibration {

enum class BoardType { kChessboard, kCharuco };

struct BoardConfig {
  BoardType type = BoardType::kChessboard;
  int cols = 9;         ///< inner corners per row (chessboard) or squares per row (charuco)
  int rows = 6;         ///< inner corners per column (chessboard) or squares per column
  double square = 0.0;  ///< side of a square, metres
  double marker = 0.0;  ///< charuco: side of a marker, metres (< square)
  std::string dictionary = "DICT_4X4_50";  ///< charuco: a cv::aruco predefined dictionary
};

/// "9x6" -> {9, 6}; throws std::invalid_argument with the reason.
std::pair<int, int> parseBoardSize(const std::string& text);

/// Board type from "chessboard" or "charuco"; throws std::invalid_argument.
BoardType parseBoardType(const std::string& text);

/// What is wrong with the board (sizes, square, marker, dictionary), or nothing.
std::optional<std::string> validationError(const BoardConfig& board);

/// Inner corners per row and column.
cv::Size innerCorners(const BoardConfig& board);

/// The inner corners found in one image.
struct BoardDetection {
  std::vector<cv::Point2f> corners;
  std::vector<int> ids;  ///< board corner id of each corner
  bool found() const { return !corners.empty(); }
};

/// Finds the board in 8-bit gray images. A chessboard is found whole or not
/// at all; a ChArUco board needs at least `kMinCharucoCorners` corners.
class BoardDetector {
 public:
  static constexpr std::size_t kMinCharucoCorners = 12;

  /// Throws std::invalid_argument when the board is invalid.
  explicit BoardDetector(const BoardConfig& board);
  ~BoardDetector();
  BoardDetector(const BoardDetector&) = delete;
  BoardDetector& operator=(const BoardDetector&) = delete;

  BoardDetection detect(const cv::Mat& gray) const;
  const BoardConfig& board() const { return board_; }
  /// All inner corners in the board frame (z = 0), indexed by id.
  const std::vector<cv::Point3f>& points() const { return points_; }

 private:
  BoardDetection detectChessboard(const cv::Mat& gray) const;
  BoardDetection detectCharuco(const cv::Mat& gray) const;

  struct Charuco;
  BoardConfig board_;
  std::vector<cv::Point3f> points_;
  std::unique_ptr<Charuco> charuco_;
};

}  // namespace vtr::calibration
