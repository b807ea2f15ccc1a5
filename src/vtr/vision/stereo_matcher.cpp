#include "vtr/vision/stereo_matcher.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

#include "vtr/vision/hamming.hpp"

namespace vtr::vision {
namespace {

struct Candidate {
  int best = std::numeric_limits<int>::max();
  int second = std::numeric_limits<int>::max();
  int index = -1;
  void offer(int distance, int idx) {
    if (distance < best) {
      second = best;
      best = distance;
      index = idx;
    } else if (distance < second) {
      second = distance;
    }
  }
};

int sad(const cv::Mat& left, const cv::Mat& right, int u, int v, int d, int half) {
  int total = 0;
  for (int dy = -half; dy <= half; ++dy) {
    const std::uint8_t* l = left.ptr<std::uint8_t>(v + dy) + u - half;
    const std::uint8_t* r = right.ptr<std::uint8_t>(v + dy) + u - d - half;
    for (int dx = 0; dx <= 2 * half; ++dx) total += std::abs(int(l[dx]) - int(r[dx]));
  }
  return total;
}

}  // namespace

std::optional<double> StereoMatcher::refineDisparity(const cv::Mat& left, const cv::Mat& right,
                                                     int u, int v, int d, int search) const {
  const int half = config_.sad_half_window;
  if (search < 1 || search > 7) return std::nullopt;
  if (v - half < 0 || v + half >= left.rows || u + half >= left.cols) return std::nullopt;
  if (u - (d + search) - half < 0 || u - std::max(d - search, 0) + half >= right.cols)
    return std::nullopt;
  int best_d = -1, best_cost = std::numeric_limits<int>::max();
  std::array<int, 16> costs{};
  const int lo = std::max(d - search, 0);
  const int hi = d + search;
  for (int k = lo; k <= hi; ++k) {
    const int c = sad(left, right, u, v, k, half);
    costs[k - lo] = c;
    if (c < best_cost) {
      best_cost = c;
      best_d = k;
    }
  }
  if (best_d == lo || best_d == hi) return std::nullopt;
  const double c0 = costs[best_d - 1 - lo], c1 = costs[best_d - lo], c2 = costs[best_d + 1 - lo];
  const double denom = c0 - 2.0 * c1 + c2;
  const double offset = denom > 0.0 ? 0.5 * (c0 - c2) / denom : 0.0;
  return best_d + std::clamp(offset, -0.5, 0.5);
}

std::vector<StereoMatch> StereoMatcher::match(const std::vector<cv::KeyPoint>& lk,
                                              const cv::Mat& ld,
                                              const std::vector<cv::KeyPoint>& rk,
                                              const cv::Mat& rd, const cv::Mat& limg,
                                              const cv::Mat& rimg, double scale_factor) const {
  // Right keypoints sorted by row for a binary search of each left row band.
  std::vector<int> by_row(rk.size());
  std::iota(by_row.begin(), by_row.end(), 0);
  std::sort(by_row.begin(), by_row.end(), [&](int a, int b) { return rk[a].pt.y < rk[b].pt.y; });
  std::vector<float> rows(by_row.size());
  for (std::size_t i = 0; i < by_row.size(); ++i) rows[i] = rk[by_row[i]].pt.y;

  const int bytes = ld.cols;
  std::vector<Candidate> for_left(lk.size());
  std::vector<Candidate> for_right(rk.size());
  for (std::size_t i = 0; i < lk.size(); ++i) {
    const cv::KeyPoint& l = lk[i];
    const double tol = config_.row_tolerance_px * std::pow(scale_factor, l.octave);
    auto first = std::lower_bound(rows.begin(), rows.end(), l.pt.y - tol);
    auto last = std::upper_bound(rows.begin(), rows.end(), l.pt.y + tol);
    for (auto it = first; it != last; ++it) {
      const int j = by_row[it - rows.begin()];
      const double d = l.pt.x - rk[j].pt.x;
      if (d < config_.min_disparity || d > config_.max_disparity) continue;
      if (std::abs(rk[j].octave - l.octave) > 1) continue;
      const int dist = hammingDistance(ld.ptr<std::uint8_t>(i), rd.ptr<std::uint8_t>(j), bytes);
      for_left[i].offer(dist, j);
      for_right[j].offer(dist, static_cast<int>(i));
    }
  }

  std::vector<StereoMatch> matches;
  matches.reserve(lk.size());
  for (std::size_t i = 0; i < lk.size(); ++i) {
    const Candidate& c = for_left[i];
    if (c.index < 0 || c.best > config_.max_distance) continue;
    if (c.second != std::numeric_limits<int>::max() && c.best > config_.ratio * c.second) continue;
    if (config_.left_right_check && for_right[c.index].index != static_cast<int>(i)) continue;
    const int u = static_cast<int>(std::lround(lk[i].pt.x));
    const int v = static_cast<int>(std::lround(lk[i].pt.y));
    const int d0 = static_cast<int>(std::lround(lk[i].pt.x - rk[c.index].pt.x));
    const std::optional<double> d =
        refineDisparity(limg, rimg, u, v, d0, config_.refine_search_px + lk[i].octave);
    if (!d || *d < config_.min_disparity) continue;
    matches.push_back({static_cast<int>(i), c.index, float(u), float(v), *d});
  }
  return matches;
}

}  // namespace vtr::vision
