#include "vtr/navigation/stage_stats.hpp"

#include <algorithm>
#include <cmath>

namespace vtr::navigation {

void StageStats::add(double ms) {
  if (!std::isfinite(ms) || ms < 0.0) ms = 0.0;
  int bin = 0;  // bin 0: below 1 us; the last bin: above 100 s
  if (ms >= 1e-3) {
    const double position = (std::log10(ms) + 3.0) * kBinsPerDecade;
    bin = std::min(static_cast<int>(position) + 1, static_cast<int>(bins_.size()) - 1);
  }
  ++bins_[static_cast<std::size_t>(bin)];
  ++count_;
  sum_ms_ += ms;
  max_ms_ = std::max(max_ms_, ms);
}

double StageStats::quantileMs(double q) const {
  if (count_ == 0) return 0.0;
  const auto rank =
      static_cast<std::size_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  std::size_t seen = 0;
  for (std::size_t bin = 0; bin < bins_.size(); ++bin) {
    seen += bins_[bin];
    if (seen >= std::max<std::size_t>(rank, 1)) {
      if (bin == 0) return 0.0;
      const double centre = (static_cast<double>(bin) - 0.5) / kBinsPerDecade - 3.0;
      return std::min(std::pow(10.0, centre), max_ms_);
    }
  }
  return max_ms_;
}

}  // namespace vtr::navigation
