#pragma once
// Spreads keypoints over the image: a grid of cells, the strongest few per cell.
#include <opencv2/core/types.hpp>
#include <vector>

namespace vtr::vision {

struct GridConfig {
  int cols = 16;
  int rows = 6;
  int per_cell = 20;
};

/// Indices of the kept keypoints (strongest response first within a cell).
std::vector<int> bucketKeypoints(const std::vector<cv::KeyPoint>& keypoints, int width, int height,
                                 const GridConfig& config);

}  // namespace vtr::vision
