#include "vtr/calibration/calibration_page.hpp"

#include <algorithm>
#include <cstdio>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vtr/calibration/calibration_error.hpp"

namespace vtr::calibration {
namespace {

const cv::Scalar kInk(40, 40, 40);
const cv::Scalar kRed(40, 40, 210);
const cv::Scalar kGreen(60, 170, 60);
constexpr int kColumns = 3;
constexpr int kLabel = 26;  ///< px of text under a thumbnail

void text(cv::Mat& page, const std::string& s, cv::Point at, double scale = 0.55,
          const cv::Scalar& colour = kInk) {
  cv::putText(page, s, at, cv::FONT_HERSHEY_SIMPLEX, scale, colour, 1, cv::LINE_AA);
}

cv::Mat bgr(const cv::Mat& gray) {
  cv::Mat out;
  cv::cvtColor(gray, out, cv::COLOR_GRAY2BGR);
  return out;
}

void drawCorners(cv::Mat& image, const BoardDetection& d, const BoardConfig& board) {
  if (!d.found()) {
    cv::line(image, {0, 0}, {image.cols, image.rows}, kRed, 3);
    cv::line(image, {image.cols, 0}, {0, image.rows}, kRed, 3);
    return;
  }
  if (board.type == BoardType::kChessboard) {
    cv::drawChessboardCorners(image, innerCorners(board), d.corners, true);
    return;
  }
  for (const cv::Point2f& p : d.corners) cv::circle(image, p, 4, kGreen, 2, cv::LINE_AA);
}

std::string pairLabel(const PairDetection& d, const StereoCalibration& c) {
  if (!d.used) return d.pair.name + ": " + d.problem;
  for (const PairResult& p : c.pairs) {
    if (p.name != d.pair.name) continue;
    char s[128];
    std::snprintf(s, sizeof(s), "%s: RMS L %.2f R %.2f px", d.pair.name.c_str(), p.rms_left,
                  p.rms_right);
    return s;
  }
  return d.pair.name;
}

/// Left|right thumbnails of every pair with their corners, in a grid.
cv::Mat thumbnailGrid(const CalibrationRun& run, const BoardConfig& board, int width) {
  const int cell_w = width / kColumns;
  const double scale = cell_w / (2.0 * run.image_size.width);
  const int thumb_h = static_cast<int>(run.image_size.height * scale);
  const int rows = static_cast<int>((run.detections.size() + kColumns - 1) / kColumns);
  cv::Mat grid(rows * (thumb_h + kLabel), width, CV_8UC3, cv::Scalar::all(255));
  for (std::size_t i = 0; i < run.detections.size(); ++i) {
    const PairDetection& d = run.detections[i];
    const PairImages images = loadPair(d.pair);
    cv::Mat left = bgr(images.left), right = bgr(images.right), both;
    drawCorners(left, d.left, board);
    drawCorners(right, d.right, board);
    cv::hconcat(left, right, both);
    const int x = static_cast<int>(i % kColumns) * cell_w;
    const int y = static_cast<int>(i / kColumns) * (thumb_h + kLabel);
    cv::Mat cell =
        grid(cv::Rect(x, y, 2 * static_cast<int>(run.image_size.width * scale), thumb_h));
    cv::resize(both, cell, cell.size(), 0, 0, cv::INTER_AREA);
    text(grid, pairLabel(d, run.calibration), {x + 4, y + thumb_h + 18}, 0.5, d.used ? kInk : kRed);
  }
  return grid;
}

/// The used pair with the median error, rectified, with horizontal lines.
cv::Mat rectifiedPair(const CalibrationRun& run, int width, std::string* caption) {
  std::vector<const PairResult*> by_error;
  for (const PairResult& p : run.calibration.pairs) by_error.push_back(&p);
  std::sort(by_error.begin(), by_error.end(), [](const PairResult* a, const PairResult* b) {
    return a->rms_left + a->rms_right < b->rms_left + b->rms_right;
  });
  const PairResult* chosen = by_error[by_error.size() / 2];
  const auto d = std::find_if(run.detections.begin(), run.detections.end(),
                              [&](const PairDetection& x) { return x.pair.name == chosen->name; });
  const PairImages raw = loadPair(d->pair);
  const camera::RectifiedStereo& r = run.calibration.rectified;
  cv::Mat left, right, both;
  camera::rectifyMaps(r.raw, r.rig).apply(raw.left, raw.right, &left, &right);
  cv::hconcat(bgr(left), bgr(right), both);
  cv::Mat out;
  cv::resize(both, out, {width, both.rows * width / both.cols}, 0, 0, cv::INTER_AREA);
  for (int y = 12; y < out.rows; y += 24) cv::line(out, {0, y}, {out.cols, y}, kGreen, 1);
  cv::line(out, {out.cols / 2, 0}, {out.cols / 2, out.rows}, kInk, 1);
  *caption = "rectified pair " + chosen->name +
             " (median error): every point must lie on the same row in both images";
  return out;
}

std::string summary(const CalibrationRun& run) {
  const StereoCalibration& c = run.calibration;
  char s[256];
  std::snprintf(s, sizeof(s),
                "vtr calibrate: %zu of %zu pairs used, RMS %.3f px, baseline %.1f mm, rectified "
                "f %.1f px, %dx%d",
                c.pairs.size(), run.detections.size(), c.rms, 1000.0 * c.rectified.rig.baseline,
                c.rectified.rig.fx, c.rectified.rig.width, c.rectified.rig.height);
  return s;
}

}  // namespace

cv::Mat drawCalibrationPage(const CalibrationRun& run, const BoardConfig& board) {
  const int width = std::max(1280, 2 * run.image_size.width);
  const cv::Mat grid = thumbnailGrid(run, board, width);
  std::string caption;
  const cv::Mat rectified = rectifiedPair(run, width, &caption);
  constexpr int kHeader = 40;
  cv::Mat page(kHeader + grid.rows + kLabel + rectified.rows, width, CV_8UC3, cv::Scalar::all(255));
  text(page, summary(run), {8, 26}, 0.7);
  grid.copyTo(page(cv::Rect(0, kHeader, width, grid.rows)));
  text(page, caption, {8, kHeader + grid.rows + 18});
  rectified.copyTo(page(cv::Rect(0, kHeader + grid.rows + kLabel, width, rectified.rows)));
  return page;
}

void writeCalibrationPage(const std::filesystem::path& file, const CalibrationRun& run,
                          const BoardConfig& board) {
  const bool written = orCalibrationError(
      file.string(), [&] { return cv::imwrite(file.string(), drawCalibrationPage(run, board)); });
  if (!written) throw CalibrationError(file.string() + ": cannot write the calibration page");
}

}  // namespace vtr::calibration
