#pragma once
// The repeat report of `vtr demo` (design.md section 5, the paper's Figs. 8-9): figures
// as PNG, the summary table as index.html and summary.json.
//
//   corridor.png   the teach track widened by +-2 m, every repeat track overlaid,
//                  localization dropouts in red (Fig. 9)
//   pitch_roll.png pitch and roll of the teach pass along the route (Fig. 8)
//   errors.png     ground-truth lateral and heading error against distance, the stretches
//                  driven on a detour shaded, obstacle stops and turn backs as lines
//   cost.png       processing cost per frame by stage (mean ms), per repeat
// and, for the long run (vtr demo --long), the figures of long_run_figures.hpp.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vtr/eval/pass_profile.hpp"
#include "vtr/eval/pass_track.hpp"
#include "vtr/eval/reconstruction.hpp"
#include "vtr/eval/repeat_metrics.hpp"

namespace vtr::report {

/// Everything the report page shows: the teach and repeat tracks, the summary rows and
/// free-text notes; writeRepeatReport() draws it.
struct RepeatReport {
  std::string title = "vtr demo";
  std::string world;
  std::string notes;  ///< free text (teach summary, machine, wall time), shown preformatted
  eval::PassTrack teach;
  std::vector<eval::PassTrack> repeats;
  std::vector<eval::RepeatSummary> summaries;  ///< one per repeat, same order
  double wall_s = 0.0;
  /// The long run: memory, cost and submaps against distance, teach first (memory.png,
  /// profile.png), and the teach's chained reconstruction (reconstruction.png). Drawn when set.
  std::vector<eval::PassProfile> profiles;
  std::optional<eval::Reconstruction> reconstruction;
};

/// Writes the figures, index.html and summary.json into `dir` (created). Throws
/// std::runtime_error naming the file that cannot be written.
void writeRepeatReport(const std::filesystem::path& dir, const RepeatReport& report);

}  // namespace vtr::report
