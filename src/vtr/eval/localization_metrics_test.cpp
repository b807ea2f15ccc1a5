#include "vtr/eval/localization_metrics.hpp"

#include <gtest/gtest.h>

namespace vtr::eval {
namespace {

TEST(LocalizationMetrics, CountsDropoutsAndErrorQuantiles) {
  std::vector<LocalizationSample> samples;
  for (int i = 0; i < 10; ++i) {
    const bool localized = !(i >= 3 && i <= 5);  // one dropout of 3 frames
    samples.push_back(
        {localized, localized ? std::optional<double>(0.01 * i) : std::nullopt, double(i)});
  }
  const LocalizationSummary s = summarizeLocalization(samples);
  EXPECT_EQ(s.frames, 10u);
  EXPECT_EQ(s.localized, 7u);
  EXPECT_DOUBLE_EQ(s.localized_percent, 70.0);
  EXPECT_EQ(s.longest_dropout_frames, 3u);
  EXPECT_DOUBLE_EQ(s.median_ms, 4.5);
  EXPECT_EQ(s.errors, 7u);
  EXPECT_DOUBLE_EQ(s.error_max_m, 0.09);
  EXPECT_DOUBLE_EQ(s.error_median_m, 0.06);  // of 0, .01, .02, .06, .07, .08, .09
  EXPECT_EQ(summarizeLocalization({}).frames, 0u);
}

}  // namespace
}  // namespace vtr::eval
