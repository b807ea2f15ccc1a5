#pragma once
// The repeat summary table as text: JSON (summary.json of `vtr demo`, `vtr repeat
// --summary`) and fixed-width lines for the terminal. No drawing here; the figures and
// the HTML page are in vtr/report/repeat_report.hpp.
#include <string>
#include <vector>

#include "vtr/eval/repeat_metrics.hpp"

namespace vtr::eval {

/// The summary table as JSON (also used by `vtr repeat`).
std::string summaryJson(const std::vector<RepeatSummary>& summaries, double wall_s);
/// The summary table as fixed-width text lines.
std::string summaryTable(const std::vector<RepeatSummary>& summaries);

}  // namespace vtr::eval
