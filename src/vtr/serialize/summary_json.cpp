// toJson() of json.hpp for the route catalogue and the measured summaries.
#include <cmath>

#include "vtr/serialize/json.hpp"

namespace vtr::serialize {

Json toJson(const map::RoutePass& p) {
  const map::PassInfo& i = p.info;
  return {{"id", i.id.value},
          {"kind", map::toString(i.kind)},
          {"state", map::toString(i.state)},
          {"outcome", map::outcomeText(i)},
          {"label", i.label},
          {"changes", i.changes},
          {"direction", map::toString(i.direction)},
          {"started_utc", i.started_utc},
          {"finished_utc", i.finished_utc},
          {"length_m", rounded(i.length_m, 2)},
          {"localized_fraction", rounded(i.localized_fraction, 4)},
          {"experiences", p.experiences}};
}

Json toJson(const map::RouteInfo& r) {
  Json j = {{"name", r.name}, {"file", r.file.string()}};
  if (!r.error.empty()) {
    j["error"] = r.error;
    j["bytes"] = r.bytes;
    return j;
  }
  j["state"] = r.state;
  j["complete"] = r.complete;
  j["length_m"] = rounded(r.length_m, 2);
  j["submaps"] = r.submaps;
  j["landmarks"] = r.landmarks;
  j["experiences"] = r.experiences;
  j["bytes"] = r.bytes;
  j["format_version"] = r.format_version;
  j["created_utc"] = r.created_utc;
  j["completed_utc"] = r.completed_utc;
  j["source"] = r.source;
  Json passes = Json::array();
  for (const map::RoutePass& p : r.passes) passes.push_back(toJson(p));
  j["passes"] = std::move(passes);
  return j;
}

Json toJson(const eval::RepeatSummary& s) {
  return {{"name", s.name},
          {"completed", s.completed},
          {"outcome", s.outcome},
          {"frames", s.frames},
          {"distance_m", rounded(s.distance_m, 3)},
          {"lateral_rms_m", rounded(s.lateral.rms, 4)},
          {"lateral_p95_m", rounded(s.lateral.p95, 4)},
          {"lateral_max_m", rounded(s.lateral.max, 4)},
          {"heading_rms_deg", rounded(s.heading_deg.rms, 3)},
          {"heading_max_deg", rounded(s.heading_deg.max, 3)},
          {"localized_percent", rounded(s.localized_percent, 2)},
          {"longest_dropout_m", rounded(s.longest_dropout_m, 3)},
          {"median_ms_per_frame", rounded(s.median_ms, 2)},
          {"p95_ms_per_frame", rounded(s.p95_ms, 2)},
          {"handoffs", s.handoffs},
          {"handoff_waits", s.handoff_waits},
          {"wall_s", rounded(s.wall_s, 1)},
          {"collisions", s.collisions},
          {"obstacle_stops", s.obstacle_stops},
          {"closest_approach_m",
           s.closest_approach_m ? rounded(*s.closest_approach_m, 3) : Json(nullptr)},
          {"detours", s.detours},
          {"rejoin_m", s.rejoin_m && std::isfinite(*s.rejoin_m) ? Json(rounded(*s.rejoin_m, 2))
                                                                : Json(nullptr)},
          {"vo_predicted_frames", s.vo_predicted},
          {"vo_lost_frames", s.vo_lost},
          {"vo_tracked_heading_error_max_deg", rounded(s.max_tracked_heading_error_deg, 2)}};
}

Json toJson(const eval::LocalizationSummary& s) {
  Json j = {{"frames", s.frames},
            {"localized_pct", rounded(s.localized_percent, 2)},
            {"longest_dropout_frames", s.longest_dropout_frames},
            {"median_ms", rounded(s.median_ms, 2)}};
  if (s.errors > 0) {
    j["error_median_m"] = rounded(s.error_median_m, 4);
    j["error_p95_m"] = rounded(s.error_p95_m, 4);
    j["error_max_m"] = rounded(s.error_max_m, 4);
  }
  return j;
}

Json toJson(const eval::PassProfile& p) {
  Json samples = Json::array();
  for (const eval::ProfileSample& s : p.samples)
    samples.push_back({{"distance_m", rounded(s.distance_m, 2)},
                       {"rss_mb", rounded(s.rss_mb, 2)},
                       {"ms_per_frame", rounded(s.ms_per_frame, 2)},
                       {"frames", s.frames},
                       {"submaps", s.submaps},
                       {"handoff_waits", s.handoff_waits}});
  return {{"pass", p.name}, {"samples", std::move(samples)}};
}

Json toJson(const eval::Reconstruction& r) {
  return {{"length_m", rounded(r.length_m, 2)},
          {"final_error_m", rounded(r.final_error_m, 3)},
          {"final_error_percent", rounded(r.final_error_percent, 3)},
          {"final_height_error_m", rounded(r.final_height_error_m, 3)},
          {"poses", r.p_w_est.size()}};
}

std::string summaryJson(const std::vector<eval::RepeatSummary>& summaries, double wall_s,
                        const std::vector<eval::PassProfile>& profiles,
                        const std::optional<eval::Reconstruction>& reconstruction) {
  Json repeats = Json::array();
  for (const eval::RepeatSummary& s : summaries) repeats.push_back(toJson(s));
  Json j = {{"wall_s", rounded(wall_s, 1)}, {"repeats", std::move(repeats)}};
  if (!profiles.empty()) {
    Json memory = Json::array();
    for (const eval::PassProfile& p : profiles) memory.push_back(toJson(p));
    j["memory"] = std::move(memory);
  }
  if (reconstruction) j["reconstruction"] = toJson(*reconstruction);
  return j.dump(2) + "\n";
}

}  // namespace vtr::serialize
