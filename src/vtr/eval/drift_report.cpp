// formatDriftReport() of drift.hpp: the table every command prints, and the note printed
// instead when too few frames pair up.
#include <cstdio>
#include <string>

#include "vtr/eval/drift.hpp"

namespace vtr::eval {
namespace {

std::string format(const char* fmt, auto... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), fmt, args...);
  return buffer;
}

std::string rotationCell(const std::optional<double>& value) {
  return value ? format("%12.4f", *value) : format("%12s", "-");
}

}  // namespace

std::string formatDriftReport(const DriftReport& r) {
  std::string out;
  out += format("frames: %zu (%zu with estimate and ground truth)   path length: %.2f m%s\n",
                r.frames, r.frames_used, r.path_length_m,
                r.translation_only ? "   (ground truth is translation only)" : "");
  out += format("%-10s %8s %14s %12s\n", "segment", "count", "trans err %", "rot deg/m");
  for (const SegmentError& s : r.segments) {
    if (s.count == 0) {
      out += format("%7.0f m %8zu %14s %12s\n", s.length_m, s.count, "(too short)", "-");
      continue;
    }
    out += format("%7.0f m %8zu %14.3f ", s.length_m, s.count, s.translation_percent) +
           rotationCell(s.rotation_deg_per_m) + "\n";
  }
  if (r.mean_translation_percent) {
    out += format("%-10s %8s %14.3f ", "mean", "", *r.mean_translation_percent) +
           rotationCell(r.mean_rotation_deg_per_m) + "\n";
  }
  out += format("final position error: %.3f m (%.3f %% of path length)\n", r.final_error_m,
                r.final_error_percent);
  out += format("ATE RMSE (SE(3) aligned): %.3f m\n", r.ate_rmse_m);
  return out;
}

std::string formatTooFewFramesNote(std::size_t paired) {
  return format(
      "accuracy not evaluated: %zu frame%s with both an estimate and ground truth, "
      "drift needs at least %zu\n",
      paired, paired == 1 ? "" : "s", kMinDriftFrames);
}

}  // namespace vtr::eval
