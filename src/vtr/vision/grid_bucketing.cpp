#include "vtr/vision/grid_bucketing.hpp"

#include <algorithm>
#include <numeric>

namespace vtr::vision {

int gridCell(const cv::Point2f& pt, int width, int height, const GridConfig& grid) {
  const int cx = std::clamp(static_cast<int>(pt.x * grid.cols / width), 0, grid.cols - 1);
  const int cy = std::clamp(static_cast<int>(pt.y * grid.rows / height), 0, grid.rows - 1);
  return cy * grid.cols + cx;
}

std::vector<int> bucketKeypoints(const std::vector<cv::KeyPoint>& keypoints, int width, int height,
                                 const GridConfig& config) {
  std::vector<int> order(keypoints.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return keypoints[a].response > keypoints[b].response; });
  const int cells = config.cols * config.rows;
  std::vector<int> count(cells, 0);
  std::vector<int> kept;
  kept.reserve(std::min<std::size_t>(keypoints.size(), cells * config.per_cell));
  for (int i : order) {
    int& n = count[gridCell(keypoints[i].pt, width, height, config)];
    if (n < config.per_cell) {
      ++n;
      kept.push_back(i);
    }
  }
  return kept;
}

}  // namespace vtr::vision
