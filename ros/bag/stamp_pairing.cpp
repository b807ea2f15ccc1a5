#include "bag/stamp_pairing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtr::rosbag_io {
namespace {

/// Index of the element of sorted `v` nearest to t (v non-empty; the earlier one on a tie).
std::size_t nearest(const std::vector<double>& v, double t) {
  const auto after = std::lower_bound(v.begin(), v.end(), t);
  if (after == v.begin()) return 0;
  if (after == v.end()) return v.size() - 1;
  const auto before = after - 1;
  return std::size_t((t - *before <= *after - t ? before : after) - v.begin());
}

}  // namespace

std::vector<StampPair> pairByStamp(const std::vector<double>& left,
                                   const std::vector<double>& right, double tolerance) {
  std::vector<StampPair> pairs;
  if (left.empty() || right.empty()) return pairs;
  for (std::size_t i = 0; i < left.size(); ++i) {
    const std::size_t j = nearest(right, left[i]);
    if (std::abs(right[j] - left[i]) > tolerance || nearest(left, right[j]) != i) continue;
    if (!pairs.empty() && left[i] <= pairs.back().stamp) continue;
    pairs.push_back({i, j, left[i]});
  }
  return pairs;
}

double closestGap(const std::vector<double>& left, const std::vector<double>& right) {
  double gap = std::numeric_limits<double>::infinity();
  if (right.empty()) return gap;
  for (const double t : left) gap = std::min(gap, std::abs(right[nearest(right, t)] - t));
  return gap;
}

}  // namespace vtr::rosbag_io
