#pragma once
// The one serializer to JSON (on nlohmann-json, keys in the order written): what the console's
// API, the ROS node's status topic and the reports' summary.json say, from the library's own
// types. docs/console.md lists the fields. Numbers that are measurements are rounded to what
// they are good for (mm, 0.01 deg, 0.01 ms), so files compare and read well.
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vtr/eval/localization_metrics.hpp"
#include "vtr/eval/pass_profile.hpp"
#include "vtr/eval/reconstruction.hpp"
#include "vtr/eval/repeat_metrics.hpp"
#include "vtr/map/route_catalog.hpp"
#include "vtr/runtime/command.hpp"
#include "vtr/runtime/pass_outcome.hpp"
#include "vtr/runtime/snapshot.hpp"

namespace vtr::serialize {

using Json = nlohmann::ordered_json;

/// x rounded to `decimals` places (a non-finite x becomes null in JSON).
Json rounded(double x, int decimals);

// The runtime.
/// The snapshot without the image: mode, route, pass_id, command, teach or repeat block while
/// a pass runs, times, counters, faults, last_refusal, last_outcome, stop.
Json toJson(const runtime::Snapshot& snapshot);
Json toJson(const navigation::RepeatFrame& repeat);
Json toJson(const navigation::TeachFrame& teach);
Json toJson(const runtime::PassOutcome& outcome);
Json toJson(const runtime::PassSummary& summary);
Json toJson(const runtime::CommandResult& result);
Json toJson(const runtime::RefusalRecord& refusal);

// The route catalogue.
Json toJson(const map::RouteInfo& route);
Json toJson(const map::RoutePass& pass);

// Summaries of measured passes.
Json toJson(const eval::RepeatSummary& summary);
Json toJson(const eval::LocalizationSummary& summary);
/// {"pass": ..., "samples": [{"distance_m", "rss_mb", "ms_per_frame", "frames", "submaps",
/// "handoff_waits"}, ...]}
Json toJson(const eval::PassProfile& profile);
/// {"length_m", "final_error_m", "final_error_percent", "final_height_error_m", "poses"}
Json toJson(const eval::Reconstruction& reconstruction);
/// summary.json of a report: {"wall_s": ..., "repeats": [...]}, pretty-printed; the long run
/// (vtr demo --long) adds "memory" (one profile per pass, teach first) and "reconstruction"
/// (the teach's chained submaps against ground truth) after them.
std::string summaryJson(const std::vector<eval::RepeatSummary>& summaries, double wall_s,
                        const std::vector<eval::PassProfile>& profiles = {},
                        const std::optional<eval::Reconstruction>& reconstruction = {});

}  // namespace vtr::serialize
