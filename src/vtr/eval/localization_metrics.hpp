#pragma once
// Metrics of localization against a map without control (design.md section 7): fraction of
// frames localized, the longest run of frames without, cost per frame, and the pose error
// against ground truth where it exists.
#include <cstddef>
#include <optional>
#include <vector>

namespace vtr::eval {

struct LocalizationSample {
  bool localized = false;
  std::optional<double> error_m;  ///< |r estimated - r true| when localized with ground truth
  double processing_ms = 0.0;
};

struct LocalizationSummary {
  std::size_t frames = 0, localized = 0;
  double localized_percent = 0.0;
  std::size_t longest_dropout_frames = 0;
  double median_ms = 0.0;
  std::size_t errors = 0;  ///< frames with an error measured
  double error_median_m = 0.0, error_p95_m = 0.0, error_max_m = 0.0;
};

LocalizationSummary summarizeLocalization(const std::vector<LocalizationSample>& samples);

}  // namespace vtr::eval
