#include "vtr/calibration/calibrate_folder.hpp"

#include <algorithm>
#include <map>
#include <opencv2/calib3d.hpp>

#include "vtr/calibration/calibration_error.hpp"

namespace vtr::calibration {
namespace {

std::string sizeText(cv::Size s) {
  return std::to_string(s.width) + "x" + std::to_string(s.height);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

/// The corners both images saw, as board points and the two image points.
PairObservation commonCorners(const PairDetection& d, const std::vector<cv::Point3f>& board) {
  std::map<int, cv::Point2f> right;
  for (std::size_t k = 0; k < d.right.ids.size(); ++k) right[d.right.ids[k]] = d.right.corners[k];
  PairObservation o;
  o.name = d.pair.name;
  for (std::size_t k = 0; k < d.left.ids.size(); ++k) {
    const auto match = right.find(d.left.ids[k]);
    if (match == right.end()) continue;
    o.board.push_back(board[static_cast<std::size_t>(d.left.ids[k])]);
    o.left.push_back(d.left.corners[k]);
    o.right.push_back(match->second);
  }
  return o;
}

/// A chessboard may be found from either end (a 180 degree turn of the grid):
/// make the right image's order follow the left's.
void alignOrder(BoardDetection* left, BoardDetection* right) {
  if (left->corners.size() < 2 || left->corners.size() != right->corners.size()) return;
  const cv::Point2f dl = left->corners.back() - left->corners.front();
  const cv::Point2f dr = right->corners.back() - right->corners.front();
  if (dl.dot(dr) < 0) std::reverse(right->corners.begin(), right->corners.end());
}

PairDetection detectPair(const ImagePair& pair, const BoardDetector& detector, cv::Size* size) {
  const PairImages images = loadPair(pair);
  if (size->area() == 0) *size = images.left.size();
  if (images.left.size() != *size) {
    throw CalibrationError(pair.left.string() + ": is " + sizeText(images.left.size()) +
                           " but the first pair is " + sizeText(*size) +
                           ": all pairs must have the same size");
  }
  auto detect = [&](const std::filesystem::path& file, const cv::Mat& image) {
    return orCalibrationError(file.string(), [&] { return detector.detect(image); });
  };
  PairDetection d{pair, detect(pair.left, images.left), detect(pair.right, images.right), false,
                  ""};
  if (!d.left.found() && !d.right.found()) {
    d.problem = "board not found in either image";
  } else if (!d.left.found()) {
    d.problem = "board not found in the left image";
  } else if (!d.right.found()) {
    d.problem = "board not found in the right image";
  }
  if (detector.board().type == BoardType::kChessboard) alignOrder(&d.left, &d.right);
  return d;
}

}  // namespace

BoardCheck checkOnBoards(const camera::RectifiedStereo& r,
                         const std::vector<PairObservation>& pairs, double square) {
  const camera::StereoRig& rig = r.rig;
  const cv::Matx33d K(rig.fx, 0, rig.cx, 0, rig.fy, rig.cy, 0, 0, 1);
  auto toCv = [](const geometry::Mat3& C) {
    cv::Matx33d M;
    for (int i = 0; i < 9; ++i) M(i / 3, i % 3) = C(i / 3, i % 3);
    return cv::Mat(M);
  };
  std::vector<double> dy, ratio;
  BoardCheck check;
  for (const PairObservation& p : pairs) {
    std::vector<cv::Point2f> left, right;
    cv::undistortPoints(p.left, left, cv::Mat(r.raw.left.K), r.raw.left.distortion,
                        toCv(r.raw.C_lr_l), cv::Mat(K));
    cv::undistortPoints(p.right, right, cv::Mat(r.raw.right.K), r.raw.right.distortion,
                        toCv(r.raw.C_rr_r), cv::Mat(K));
    std::vector<geometry::Vec3> points;
    for (std::size_t k = 0; k < left.size(); ++k) {
      dy.push_back(std::abs(left[k].y - right[k].y));
      check.max_row_offset = std::max(check.max_row_offset, dy.back());
      points.push_back(camera::triangulate(rig, {left[k].x, left[k].y, left[k].x - right[k].x}));
    }
    for (std::size_t a = 0; a < points.size(); ++a) {
      for (std::size_t b = a + 1; b < points.size(); ++b) {
        const double board = cv::norm(p.board[a] - p.board[b]);
        if (std::abs(board - square) < 0.01 * square)
          ratio.push_back((points[a] - points[b]).norm() / board);
      }
    }
  }
  check.corners = dy.size();
  check.median_row_offset = median(dy);
  check.square = median(ratio) * square;
  return check;
}

CalibrationRun calibrateFolder(const std::filesystem::path& dir, const BoardConfig& board,
                               bool side_by_side, const CalibrationConfig& config) {
  const BoardDetector detector(board);
  CalibrationRun run;
  std::vector<PairObservation> used;
  for (const ImagePair& pair : listImagePairs(dir, side_by_side)) {
    PairDetection d = detectPair(pair, detector, &run.image_size);
    if (d.problem.empty()) {
      PairObservation o = commonCorners(d, detector.points());
      if (o.board.size() >= std::min(BoardDetector::kMinCharucoCorners, detector.points().size()))
        used.push_back(std::move(o));
      else
        d.problem = "too few corners seen by both cameras";
      d.used = d.problem.empty();
    }
    run.detections.push_back(std::move(d));
  }
  if (used.empty()) {
    const cv::Size inner = innerCorners(board);
    const std::size_t n = run.detections.size();
    throw CalibrationError(
        dir.string() + ": the " + std::to_string(inner.width) + "x" + std::to_string(inner.height) +
        " board's inner corners were not found in both images of " +
        (n == 1 ? "the one pair" : "any of the " + std::to_string(n) + " pairs") +
        "; check --board (it counts inner corners: a chessboard of 10x7 "
        "squares is 9x6) and --pattern");
  }
  const std::string what = dir.string() + " (" + std::to_string(used.size()) + " pairs)";
  run.calibration =
      orCalibrationError(what, [&] { return calibrateStereo(used, run.image_size, config); });
  run.check = orCalibrationError(
      what, [&] { return checkOnBoards(run.calibration.rectified, used, board.square); });
  return run;
}

}  // namespace vtr::calibration
