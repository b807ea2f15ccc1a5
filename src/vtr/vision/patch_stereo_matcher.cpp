#include "vtr/vision/patch_stereo_matcher.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace vtr::vision {
namespace {

constexpr int kMaxRange = 256;
using Costs = std::array<std::uint16_t, kMaxRange>;

// costs[j] = SAD between the patch of `a` at column xa and the patch of `b` at
// column xb0 + sign * j, for j in [0, n). Rows v-h..v+h.
void sadAlongRow(const cv::Mat& a, int xa, const cv::Mat& b, int xb_first, int n, int v, int h,
                 Costs& costs) {
  std::fill(costs.begin(), costs.begin() + n, std::uint16_t{0});
  for (int dy = -h; dy <= h; ++dy) {
    const std::uint8_t* ra = a.ptr<std::uint8_t>(v + dy);
    const std::uint8_t* rb = b.ptr<std::uint8_t>(v + dy);
    for (int dx = -h; dx <= h; ++dx) {
      const std::uint8_t l = ra[xa + dx];
      const std::uint8_t* r = rb + xb_first + dx;
      for (int j = 0; j < n; ++j) {
        const std::uint8_t hi = std::max(l, r[j]);
        const std::uint8_t lo = std::min(l, r[j]);
        costs[j] = static_cast<std::uint16_t>(costs[j] + (hi - lo));
      }
    }
  }
}

struct Minimum {
  int index = -1;
  int best = std::numeric_limits<int>::max();
  int runner_up = std::numeric_limits<int>::max();
};

Minimum findMinimum(const Costs& costs, int n) {
  Minimum m;
  for (int j = 0; j < n; ++j)
    if (costs[j] < m.best) {
      m.best = costs[j];
      m.index = j;
    }
  for (int j = 0; j < n; ++j)
    if (std::abs(j - m.index) > 1) m.runner_up = std::min<int>(m.runner_up, costs[j]);
  return m;
}

}  // namespace

PatchStereoMatcher::PatchStereoMatcher(const PatchStereoConfig& config) : config_(config) {
  if (config.max_disparity - config.min_disparity + 1 > kMaxRange || config.min_disparity < 0 ||
      config.max_disparity <= config.min_disparity || config.half_window < 1 ||
      config.half_window > 7)
    throw std::invalid_argument("patch stereo matcher: disparity range or window out of bounds");
}

std::optional<PatchMatch> PatchStereoMatcher::match(const cv::Mat& left, const cv::Mat& right,
                                                    int u, int v) const {
  const int h = config_.half_window;
  if (v - h < 0 || v + h >= left.rows || u - h < 0 || u + h >= left.cols) return std::nullopt;
  const int d_max = std::min(config_.max_disparity, u - h);
  const int d_min = config_.min_disparity;
  if (d_max - d_min < 3) return std::nullopt;
  // Right columns u - d_max .. u - d_min: index j <-> disparity d_max - j.
  const int n = d_max - d_min + 1;
  Costs costs;
  sadAlongRow(left, u, right, u - d_max, n, v, h, costs);
  const Minimum m = findMinimum(costs, n);
  if (m.index <= 0 || m.index >= n - 1) return std::nullopt;  // on the border of the range
  const int area = (2 * h + 1) * (2 * h + 1);
  if (m.best > config_.max_mean_sad * area) return std::nullopt;
  if (m.runner_up != std::numeric_limits<int>::max() && m.best > config_.uniqueness * m.runner_up)
    return std::nullopt;
  const int d = d_max - m.index;

  // Left-right check: the right patch at u - d searched along the left row.
  const int ur = u - d;
  const int back_max = std::min(config_.max_disparity, left.cols - 1 - h - ur);
  if (back_max - d_min < 3) return std::nullopt;
  Costs back;
  sadAlongRow(right, ur, left, ur + d_min, back_max - d_min + 1, v, h, back);
  const Minimum mb = findMinimum(back, back_max - d_min + 1);
  if (std::abs((mb.index + d_min) - d) > config_.left_right_tolerance) return std::nullopt;

  // Equiangular (V-shaped) fit: SAD grows linearly away from its minimum, and
  // a parabola through it locks the estimate towards whole pixels.
  const double c0 = costs[m.index + 1], c1 = costs[m.index], c2 = costs[m.index - 1];
  const double denom = 2.0 * (std::max(c0, c2) - c1);  // c0 at d-1, c2 at d+1
  const double offset = denom > 0.0 ? (c0 - c2) / denom : 0.0;
  return PatchMatch{d + std::clamp(offset, -0.5, 0.5), m.best};
}

}  // namespace vtr::vision
