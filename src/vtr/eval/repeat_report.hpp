#pragma once
// The repeat report of `vtr demo` (design.md section 5, the paper's Figs. 8-9): figures
// as PNG, the summary table as index.html and summary.json.
//
//   corridor.png   the teach track widened by +-2 m, every repeat track overlaid,
//                  localization dropouts in red (Fig. 9)
//   pitch_roll.png pitch and roll of the teach pass along the route (Fig. 8)
//   errors.png     ground-truth lateral and heading error against distance
//   cost.png       processing cost per frame by stage (mean ms), per repeat
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "vtr/eval/repeat_metrics.hpp"

namespace vtr::eval {

/// One pass as the figures see it (ground truth of the simulator).
struct PassTrack {
  std::string name;
  std::vector<double> x, y;         ///< vehicle position, world, m
  std::vector<double> distance;     ///< m driven
  std::vector<double> lateral;      ///< m, to the teach track (repeats)
  std::vector<double> heading_deg;  ///< deg (repeats)
  std::vector<bool> localized;      ///< repeats
  std::vector<double> pitch_deg, roll_deg;
  std::vector<std::pair<std::string, double>> stage_mean_ms;  ///< per stage
};

struct RepeatReport {
  std::string title = "vtr demo";
  std::string world;
  std::string notes;  ///< free text (teach summary, machine, wall time), shown preformatted
  PassTrack teach;
  std::vector<PassTrack> repeats;
  std::vector<RepeatSummary> summaries;  ///< one per repeat, same order
  double wall_s = 0.0;
};

/// Writes the figures, index.html and summary.json into `dir` (created). Throws
/// std::runtime_error naming the file that cannot be written.
void writeRepeatReport(const std::filesystem::path& dir, const RepeatReport& report);

/// The summary table as JSON (also used by `vtr repeat`).
std::string summaryJson(const std::vector<RepeatSummary>& summaries, double wall_s);
/// The summary table as fixed-width text lines.
std::string summaryTable(const std::vector<RepeatSummary>& summaries);

}  // namespace vtr::eval
