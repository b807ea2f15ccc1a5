#pragma once
// Time per frame of one pipeline stage: count, mean, median, p95 and max, in
// constant memory (a log-spaced histogram from 1 us to 100 s, 40 bins per
// decade, so quantiles are within ~3% of the true value) so a route of any
// length can be summarised.
#include <array>
#include <cstddef>

namespace vtr::navigation {

class StageStats {
 public:
  void add(double ms);
  std::size_t count() const { return count_; }
  double meanMs() const { return count_ ? sum_ms_ / static_cast<double>(count_) : 0.0; }
  double maxMs() const { return max_ms_; }
  /// Quantile q in [0, 1] (bin centre), 0 when empty.
  double quantileMs(double q) const;

 private:
  static constexpr int kBinsPerDecade = 40;
  static constexpr int kDecades = 8;  // 1e-3 ms .. 1e5 ms
  std::array<std::size_t, kBinsPerDecade * kDecades + 2> bins_{};
  std::size_t count_ = 0;
  double sum_ms_ = 0.0;
  double max_ms_ = 0.0;
};

}  // namespace vtr::navigation
