#include "vtr/calibration/board.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <opencv2/aruco/charuco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <stdexcept>

namespace vtr::calibration {
namespace {

constexpr int kMaxBoardSide = 100;
constexpr double kMinSquare = 0.001;  ///< metres
constexpr double kMaxSquare = 1.0;
constexpr double kMinMarker = 0.0005;

const std::vector<std::pair<const char*, cv::aruco::PREDEFINED_DICTIONARY_NAME>>& dictionaries() {
  using namespace cv::aruco;
  static const std::vector<std::pair<const char*, PREDEFINED_DICTIONARY_NAME>> names{
      {"DICT_4X4_50", DICT_4X4_50},
      {"DICT_4X4_100", DICT_4X4_100},
      {"DICT_4X4_250", DICT_4X4_250},
      {"DICT_4X4_1000", DICT_4X4_1000},
      {"DICT_5X5_50", DICT_5X5_50},
      {"DICT_5X5_100", DICT_5X5_100},
      {"DICT_5X5_250", DICT_5X5_250},
      {"DICT_5X5_1000", DICT_5X5_1000},
      {"DICT_6X6_50", DICT_6X6_50},
      {"DICT_6X6_100", DICT_6X6_100},
      {"DICT_6X6_250", DICT_6X6_250},
      {"DICT_6X6_1000", DICT_6X6_1000},
      {"DICT_7X7_50", DICT_7X7_50},
      {"DICT_7X7_100", DICT_7X7_100},
      {"DICT_7X7_250", DICT_7X7_250},
      {"DICT_7X7_1000", DICT_7X7_1000},
      {"DICT_ARUCO_ORIGINAL", DICT_ARUCO_ORIGINAL},
      {"DICT_APRILTAG_36h11", DICT_APRILTAG_36h11}};
  return names;
}

std::optional<cv::aruco::PREDEFINED_DICTIONARY_NAME> dictionary(const std::string& name) {
  for (const auto& [n, d] : dictionaries()) {
    if (name == n) return d;
  }
  return std::nullopt;
}

/// Sub-pixel window: half-size at most 5 px (an 11x11 window) and at most
/// `share` of the smallest spacing of neighbouring corners, so that it never
/// reaches the next corner or a ChArUco marker. (OpenCV's stereo_calib sample
/// passes winSize 11x11, a 23x23 window: on the small board of its pair 02 that
/// pulls corners up to 6 px off.)
cv::Size subPixWindow(const BoardDetection& d, cv::Size inner, double share) {
  std::map<int, cv::Point2f> by_id;
  for (std::size_t k = 0; k < d.ids.size(); ++k) by_id[d.ids[k]] = d.corners[k];
  double spacing = 1e9;
  for (const auto& [id, p] : by_id) {
    for (int next : {id + 1, id + inner.width}) {
      const auto q = by_id.find(next);
      const bool same_row = next != id + 1 || next % inner.width != 0;
      if (q != by_id.end() && same_row) spacing = std::min(spacing, cv::norm(p - q->second));
    }
  }
  const int half = std::clamp(static_cast<int>(spacing * share), 1, 5);
  return {half, half};
}

/// A third of a square for a chessboard; for ChArUco no further than the gap
/// between a corner and the markers of the white squares next to it.
double windowShare(const BoardConfig& b) {
  if (b.type == BoardType::kChessboard) return 1.0 / 3.0;
  return std::min(1.0 / 3.0, 0.5 * (b.square - b.marker) / b.square);
}

void refineCorners(const cv::Mat& gray, const BoardConfig& board, BoardDetection* d) {
  const cv::TermCriteria stop(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01);
  const cv::Size window = subPixWindow(*d, innerCorners(board), windowShare(board));
  cv::cornerSubPix(gray, d->corners, window, {-1, -1}, stop);
}

}  // namespace

struct BoardDetector::Charuco {
  cv::Ptr<cv::aruco::Dictionary> dictionary;
  cv::Ptr<cv::aruco::CharucoBoard> board;
};

std::pair<int, int> parseBoardSize(const std::string& text) {
  const auto x = text.find_first_of("xX");
  int cols = 0, rows = 0;
  std::size_t used_cols = 0, used_rows = 0;
  try {
    if (x == std::string::npos) throw std::invalid_argument("no x");
    cols = std::stoi(text.substr(0, x), &used_cols);
    rows = std::stoi(text.substr(x + 1), &used_rows);
  } catch (const std::exception&) {
    throw std::invalid_argument("--board '" + text + "': expected COLSxROWS, e.g. 9x6");
  }
  if (used_cols != x || used_rows != text.size() - x - 1)
    throw std::invalid_argument("--board '" + text + "': expected COLSxROWS, e.g. 9x6");
  return {cols, rows};
}

BoardType parseBoardType(const std::string& text) {
  if (text == "chessboard") return BoardType::kChessboard;
  if (text == "charuco") return BoardType::kCharuco;
  throw std::invalid_argument("--pattern '" + text + "': expected chessboard or charuco");
}

std::optional<std::string> validationError(const BoardConfig& b) {
  std::ostringstream os;
  const bool charuco = b.type == BoardType::kCharuco;
  // cv::findChessboardCorners refuses a pattern of fewer than 3 inner corners either way
  // ("Both width and height of the pattern should have bigger than 2"); a ChArUco board of
  // 3x3 squares has 2x2 inner corners.
  const int min_side = 3;
  if (b.cols < min_side || b.rows < min_side || b.cols > kMaxBoardSide || b.rows > kMaxBoardSide) {
    os << "--board " << b.cols << "x" << b.rows << ": each side needs " << min_side << " to "
       << kMaxBoardSide << (charuco ? " squares" : " inner corners");
    return os.str();
  }
  if (!(std::isfinite(b.square) && b.square >= kMinSquare && b.square <= kMaxSquare)) {
    os << "--square " << b.square << ": the side of a square must be " << kMinSquare << " to "
       << kMaxSquare << " m (1 mm to 1 m)" << (b.square > kMaxSquare ? "; 25 mm is 0.025" : "");
    return os.str();
  }
  if (!charuco) return std::nullopt;
  if (!(std::isfinite(b.marker) && b.marker >= kMinMarker && b.marker < b.square)) {
    os << "--marker " << b.marker << ": the side of a marker must be at least " << kMinMarker
       << " m and smaller than the square (" << b.square << " m)";
    return os.str();
  }
  const auto d = dictionary(b.dictionary);
  if (!d) return "unknown ArUco dictionary '" + b.dictionary + "' (e.g. DICT_4X4_50, DICT_5X5_100)";
  const int markers = (b.cols * b.rows) / 2;
  if (markers > cv::aruco::getPredefinedDictionary(*d)->bytesList.rows) {
    os << "board " << b.cols << "x" << b.rows << " needs " << markers << " markers, "
       << b.dictionary << " has " << cv::aruco::getPredefinedDictionary(*d)->bytesList.rows;
    return os.str();
  }
  return std::nullopt;
}

cv::Size innerCorners(const BoardConfig& b) {
  return b.type == BoardType::kCharuco ? cv::Size(b.cols - 1, b.rows - 1)
                                       : cv::Size(b.cols, b.rows);
}

BoardDetector::BoardDetector(const BoardConfig& board) : board_(board) {
  if (auto err = validationError(board_)) throw std::invalid_argument(*err);
  if (board_.type == BoardType::kChessboard) {
    for (int r = 0; r < board_.rows; ++r) {
      for (int c = 0; c < board_.cols; ++c) {
        points_.emplace_back(static_cast<float>(c * board_.square),
                             static_cast<float>(r * board_.square), 0.0f);
      }
    }
    return;
  }
  charuco_ = std::make_unique<Charuco>();
  charuco_->dictionary = cv::aruco::getPredefinedDictionary(*dictionary(board_.dictionary));
  charuco_->board =
      cv::aruco::CharucoBoard::create(board_.cols, board_.rows, static_cast<float>(board_.square),
                                      static_cast<float>(board_.marker), charuco_->dictionary);
  points_ = charuco_->board->chessboardCorners;
}

BoardDetector::~BoardDetector() = default;

BoardDetection BoardDetector::detect(const cv::Mat& gray) const {
  if (gray.empty() || gray.type() != CV_8UC1)
    throw std::invalid_argument("board detection needs an 8-bit gray image");
  return board_.type == BoardType::kChessboard ? detectChessboard(gray) : detectCharuco(gray);
}

BoardDetection BoardDetector::detectChessboard(const cv::Mat& gray) const {
  const cv::Size inner = innerCorners(board_);
  std::vector<cv::Point2f> corners;
  constexpr int kMaxScale = 2;
  for (int scale = 1; scale <= kMaxScale; ++scale) {
    cv::Mat scaled = gray;
    if (scale > 1) cv::resize(gray, scaled, {}, scale, scale, cv::INTER_LINEAR_EXACT);
    if (cv::findChessboardCorners(scaled, inner, corners,
                                  cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE)) {
      for (auto& p : corners) p *= 1.0f / static_cast<float>(scale);
      break;
    }
    corners.clear();
  }
  BoardDetection out;
  if (corners.empty()) return out;
  out.corners = corners;
  for (std::size_t i = 0; i < corners.size(); ++i) out.ids.push_back(static_cast<int>(i));
  refineCorners(gray, board_, &out);
  return out;
}

BoardDetection BoardDetector::detectCharuco(const cv::Mat& gray) const {
  std::vector<std::vector<cv::Point2f>> marker_corners;
  std::vector<int> marker_ids;
  cv::aruco::detectMarkers(gray, charuco_->dictionary, marker_corners, marker_ids);
  BoardDetection out;
  if (marker_ids.size() < 2) return out;
  cv::aruco::interpolateCornersCharuco(marker_corners, marker_ids, gray, charuco_->board,
                                       out.corners, out.ids);
  if (out.corners.size() < kMinCharucoCorners) return {};
  // interpolateCornersCharuco's own refinement is off by up to 0.7 px on a
  // sharp image (measured on a drawn board); refine as for a chessboard.
  refineCorners(gray, board_, &out);
  return out;
}

}  // namespace vtr::calibration
