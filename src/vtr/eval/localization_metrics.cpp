#include "vtr/eval/localization_metrics.hpp"

#include <algorithm>

#include "vtr/eval/repeat_metrics.hpp"

namespace vtr::eval {

LocalizationSummary summarizeLocalization(const std::vector<LocalizationSample>& samples) {
  LocalizationSummary s;
  std::vector<double> ms, errors;
  std::size_t dropout = 0;
  for (const LocalizationSample& x : samples) {
    ++s.frames;
    s.localized += x.localized ? 1 : 0;
    dropout = x.localized ? 0 : dropout + 1;
    s.longest_dropout_frames = std::max(s.longest_dropout_frames, dropout);
    ms.push_back(x.processing_ms);
    if (x.error_m) errors.push_back(*x.error_m);
  }
  s.localized_percent = s.frames ? 100.0 * double(s.localized) / double(s.frames) : 0.0;
  s.median_ms = quantile(ms, 0.5);
  s.errors = errors.size();
  s.error_median_m = quantile(errors, 0.5);
  s.error_p95_m = quantile(errors, 0.95);
  s.error_max_m = quantile(errors, 1.0);
  return s;
}

}  // namespace vtr::eval
