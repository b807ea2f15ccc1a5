#include "vtr/vision/cell_fill.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/features2d.hpp>

namespace vtr::vision {
namespace {

// The strongest FAST corners inside `cell` (clipped to the usable area), at most `want`.
std::vector<cv::KeyPoint> cornersIn(const cv::Mat& image, const cv::Rect& cell, int threshold,
                                    int want) {
  constexpr int kFastReach = 3;  // FAST's circle radius
  const cv::Rect area =
      (cell + cv::Size(2 * kFastReach, 2 * kFastReach)) - cv::Point(kFastReach, kFastReach);
  const cv::Rect roi = area & cv::Rect(0, 0, image.cols, image.rows);
  std::vector<cv::KeyPoint> found;
  cv::FAST(image(roi), found, threshold, true);
  std::vector<cv::KeyPoint> inside;
  for (cv::KeyPoint k : found) {
    k.pt += cv::Point2f(static_cast<float>(roi.x), static_cast<float>(roi.y));
    if (cell.contains(cv::Point(static_cast<int>(k.pt.x), static_cast<int>(k.pt.y))))
      inside.push_back(k);
  }
  const auto stronger = [](const cv::KeyPoint& a, const cv::KeyPoint& b) {
    return a.response > b.response;
  };
  if (static_cast<int>(inside.size()) > want) {
    std::partial_sort(inside.begin(), inside.begin() + want, inside.end(), stronger);
    inside.resize(static_cast<std::size_t>(want));
  }
  return inside;
}

}  // namespace

float intensityCentroidAngle(const cv::Mat& image, cv::Point2f pt, int radius) {
  const int cx = static_cast<int>(std::lround(pt.x)), cy = static_cast<int>(std::lround(pt.y));
  double m10 = 0.0, m01 = 0.0;
  for (int dy = -radius; dy <= radius; ++dy) {
    const int reach = static_cast<int>(std::sqrt(static_cast<double>(radius * radius - dy * dy)));
    const std::uint8_t* row = image.ptr<std::uint8_t>(cy + dy);
    for (int dx = -reach; dx <= reach; ++dx) {
      const double v = row[cx + dx];
      m10 += dx * v;
      m01 += dy * v;
    }
  }
  float angle = static_cast<float>(std::atan2(m01, m10) * 180.0 / CV_PI);
  if (angle < 0.0f) angle += 360.0f;
  return angle;
}

std::vector<cv::KeyPoint> fillSparseCells(const cv::Mat& image,
                                          const std::vector<cv::KeyPoint>& kept,
                                          const GridConfig& grid, const CellFillOptions& options) {
  std::vector<cv::KeyPoint> added;
  if (grid.fill_per_cell <= 0 || image.empty()) return added;
  const int width = image.cols, height = image.rows;
  std::vector<int> count(static_cast<std::size_t>(grid.cols * grid.rows), 0);
  for (const cv::KeyPoint& k : kept)
    ++count[static_cast<std::size_t>(gridCell(k.pt, width, height, grid))];
  const int border = std::max(options.border, 3);
  const cv::Rect usable(border, border, width - 2 * border, height - 2 * border);
  if (usable.width <= 0 || usable.height <= 0) return added;
  const int radius = static_cast<int>(options.size / 2.0f);
  for (int cy = 0; cy < grid.rows; ++cy) {
    for (int cx = 0; cx < grid.cols; ++cx) {
      const int want = grid.fill_per_cell - count[static_cast<std::size_t>(cy * grid.cols + cx)];
      if (want <= 0) continue;
      // The same integer cell bounds gridCell() assigns points by.
      const int x0 = (cx * width + grid.cols - 1) / grid.cols;
      const int x1 = ((cx + 1) * width + grid.cols - 1) / grid.cols;
      const int y0 = (cy * height + grid.rows - 1) / grid.rows;
      const int y1 = ((cy + 1) * height + grid.rows - 1) / grid.rows;
      const cv::Rect cell = cv::Rect(x0, y0, x1 - x0, y1 - y0) & usable;
      if (cell.width <= 0 || cell.height <= 0) continue;
      for (cv::KeyPoint k : cornersIn(image, cell, grid.fill_threshold, want)) {
        k.octave = 0;
        k.class_id = kFillClassId;
        k.size = options.size;
        k.angle = options.oriented && radius > 0 && radius <= border
                      ? intensityCentroidAngle(image, k.pt, radius)
                      : 0.0f;
        added.push_back(k);
      }
    }
  }
  return added;
}

}  // namespace vtr::vision
