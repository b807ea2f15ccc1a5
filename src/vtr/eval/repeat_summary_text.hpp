#pragma once
// The repeat summary table as fixed-width lines for the terminal. No drawing here; the
// figures and the HTML page are in vtr/report/repeat_report.hpp, summary.json is written by
// vtr/serialize/json.hpp.
#include <string>
#include <vector>

#include "vtr/eval/repeat_metrics.hpp"

namespace vtr::eval {

/// The summary table as fixed-width text lines.
std::string summaryTable(const std::vector<RepeatSummary>& summaries);

}  // namespace vtr::eval
