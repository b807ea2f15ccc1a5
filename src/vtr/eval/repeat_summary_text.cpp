// summaryTable() of repeat_summary_text.hpp.
#include "vtr/eval/repeat_summary_text.hpp"

#include <cmath>
#include <cstdio>

namespace vtr::eval {
std::string summaryTable(const std::vector<RepeatSummary>& summaries) {
  std::string out =
      "repeat                 outcome     dist m  lat RMS   p95    max  head RMS  loc %  drop m  "
      "ms/frame  waits\n";
  char row[512];
  for (const RepeatSummary& s : summaries) {
    std::snprintf(row, sizeof(row),
                  "%-22s %-10s %7.1f  %6.3f %6.3f %6.3f  %6.2f  %6.1f %6.2f  %7.1f  %5zu\n",
                  s.name.c_str(), s.completed ? "completed" : "STOPPED", s.distance_m,
                  s.lateral.rms, s.lateral.p95, s.lateral.max, s.heading_deg.rms,
                  s.localized_percent, s.longest_dropout_m, s.median_ms, s.handoff_waits);
    out += row;
    if (!s.completed) out += "    stop: " + s.outcome + "\n";
    if (s.vo_predicted > 0 || s.vo_lost > 0) {
      std::snprintf(row, sizeof(row),
                    "    odometry: %zu frames predicted by the command, %zu lost; heading within "
                    "%.1f deg of the truth while tracked\n",
                    s.vo_predicted, s.vo_lost, s.max_tracked_heading_error_deg);
      out += row;
    }
    if (s.collisions > 0 || s.obstacle_stops > 0 || s.detours > 0 || s.closest_approach_m) {
      std::snprintf(row, sizeof(row), "    obstacles: %zu stops, %zu detours, %zu collisions",
                    s.obstacle_stops, s.detours, s.collisions);
      out += row;
      if (s.closest_approach_m) {
        std::snprintf(row, sizeof(row), ", closest approach %.2f m", *s.closest_approach_m);
        out += row;
      }
      if (s.rejoin_m) {
        if (std::isfinite(*s.rejoin_m))
          std::snprintf(row, sizeof(row), ", back on the path %.1f m past it", *s.rejoin_m);
        else
          std::snprintf(row, sizeof(row), ", not back on the path after it");
        out += row;
      }
      out += "\n";
    }
  }
  return out;
}

}  // namespace vtr::eval
