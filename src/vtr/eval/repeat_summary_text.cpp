// summaryJson() and summaryTable() of repeat_summary_text.hpp.
#include "vtr/eval/repeat_summary_text.hpp"

#include <cstdio>

namespace vtr::eval {
namespace {

std::string escapeJson(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (c == '\n') {
      out += "\\n";
      continue;
    }
    out += c;
  }
  return out;
}

}  // namespace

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
  }
  return out;
}

std::string summaryJson(const std::vector<RepeatSummary>& summaries, double wall_s) {
  std::string j = "{\n  \"wall_s\": " + std::to_string(wall_s) + ",\n  \"repeats\": [\n";
  char buf[1536];
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    const RepeatSummary& s = summaries[i];
    std::snprintf(
        buf, sizeof(buf),
        "    {\"name\": \"%s\", \"completed\": %s, \"outcome\": \"%s\", \"frames\": %zu, "
        "\"distance_m\": %.3f, \"lateral_rms_m\": %.4f, \"lateral_p95_m\": %.4f, "
        "\"lateral_max_m\": %.4f, "
        "\"heading_rms_deg\": %.3f, \"heading_max_deg\": %.3f, \"localized_percent\": %.2f, "
        "\"longest_dropout_m\": %.3f, \"median_ms_per_frame\": %.2f, \"p95_ms_per_frame\": %.2f, "
        "\"handoffs\": %zu, \"handoff_waits\": %zu, \"wall_s\": %.1f}%s\n",
        escapeJson(s.name).c_str(), s.completed ? "true" : "false", escapeJson(s.outcome).c_str(),
        s.frames, s.distance_m, s.lateral.rms, s.lateral.p95, s.lateral.max, s.heading_deg.rms,
        s.heading_deg.max, s.localized_percent, s.longest_dropout_m, s.median_ms, s.p95_ms,
        s.handoffs, s.handoff_waits, s.wall_s, i + 1 < summaries.size() ? "," : "");
    j += buf;
  }
  return j + "  ]\n}\n";
}

}  // namespace vtr::eval
