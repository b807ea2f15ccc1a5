#include "messages.hpp"

namespace vtr::ros_edge {

vtr_msgs::Status statusOf(const runtime::Snapshot& s, const std::string& vehicle_frame) {
  vtr_msgs::Status m;
  if (s.stamp > 0.0) m.header.stamp.fromSec(s.stamp);
  m.header.frame_id = vehicle_frame;
  m.sequence = s.sequence;
  m.frame = s.frame;
  m.mode = std::string(runtime::toString(s.mode));
  m.paused_from = s.mode == runtime::Mode::kPaused ? std::string(runtime::toString(s.paused_from))
                                                   : std::string();
  m.route = s.route;
  m.pass = static_cast<std::uint32_t>(s.pass.value);
  m.v = s.command.v;
  m.omega = s.command.omega;
  m.submap = -1;
  if (const auto& r = s.repeat) {
    m.submap = r->submap.value;
    m.route_index = static_cast<std::uint32_t>(r->route_index);
    m.route_submaps = static_cast<std::uint32_t>(r->route_submaps);
    m.reverse = r->reverse;
    m.starting = r->starting;
    m.localized = r->localized;
    m.inliers = r->inliers;
    m.matches = r->matches;
    m.lateral_error_m = r->lateral_error;
    m.heading_error_rad = r->heading_error;
    m.route_distance_m = r->route_distance;
    m.route_to_go_m = r->route_to_go;
    m.unlocalized_distance_m = r->unlocalized_distance;
    m.route_state = std::string(navigation::toString(r->state));
    m.obstacle_state = std::string(navigation::toString(r->obstacle.state));
    m.obstacle_distance_m = r->obstacle.distance_m.value_or(-1.0);
    m.obstacle_stops = static_cast<std::uint32_t>(r->obstacle.stops);
    m.detour_offset_m = r->obstacle.detour_offset;
    m.detours = static_cast<std::uint32_t>(r->obstacle.detours);
  }
  if (const auto& t = s.teach) {
    m.taught_length_m = t->length_m;
    m.submaps_written = static_cast<std::uint32_t>(t->submaps_written);
    m.tracked = t->tracked;
  }
  m.pipeline_ms = s.times.pipeline_ms;
  m.handover_ms = s.times.handover_ms;
  m.received = s.counters.received;
  m.processed = s.counters.processed;
  m.dropped = s.counters.dropped;
  m.rejected_stamps = s.counters.rejected_stamps;
  m.frame_fault = s.frame_fault;
  m.stop_code = std::string(runtime::toString(s.stop_code));
  m.stop_reason = s.stop_reason;
  if (s.last_refusal) {
    m.refusal_command = s.last_refusal->command;
    m.refusal_code = std::string(runtime::toString(s.last_refusal->code));
    m.refusal_reason = s.last_refusal->reason;
  }
  m.last_event = s.last_event;
  if (s.last_outcome) m.last_outcome = resultOf(*s.last_outcome);
  return m;
}

vtr_msgs::PassResult resultOf(const runtime::PassOutcome& o) {
  vtr_msgs::PassResult m;
  m.pass = static_cast<std::uint32_t>(o.pass.value);
  m.kind = std::string(runtime::toString(o.kind));
  m.route = o.route;
  m.outcome = std::string(runtime::toString(o.outcome));
  m.code = std::string(runtime::toString(o.code));
  m.reason = o.reason;
  const runtime::PassSummary& p = o.summary;
  m.frames = static_cast<std::uint32_t>(p.frames);
  m.wall_s = p.wall_s;
  m.distance_m = p.distance_m;
  m.localized_fraction = p.localized_fraction;
  m.longest_dropout_m = p.longest_dropout_m;
  m.max_lateral_error_m = p.max_lateral_error_m;
  m.route_distance_m = p.route_distance_m;
  m.route_length_m = p.route_length_m;
  m.handoffs = static_cast<std::uint32_t>(p.handoffs);
  m.experiences_stored = static_cast<std::uint32_t>(p.experiences_stored);
  m.submaps = static_cast<std::uint32_t>(p.submaps);
  return m;
}

vtr_msgs::PassResult refusedResult(const runtime::CommandResult& refused, std::string kind,
                                   std::string route) {
  vtr_msgs::PassResult m;
  m.kind = std::move(kind);
  m.route = std::move(route);
  m.outcome = "refused";
  m.code = std::string(runtime::toString(refused.code));
  m.reason = refused.reason;
  return m;
}

vtr_msgs::RouteInfo routeOf(const map::RouteInfo& info) {
  vtr_msgs::RouteInfo m;
  m.name = info.name;
  m.file = info.file.string();
  m.usable = info.error.empty();
  m.error = info.error;
  m.complete = info.complete;
  m.length_m = info.length_m;
  m.submaps = static_cast<std::uint32_t>(info.submaps);
  m.passes = static_cast<std::uint32_t>(info.passes.empty() ? 0 : info.passes.size() - 1);
  m.experiences = static_cast<std::uint32_t>(info.experiences);
  return m;
}

}  // namespace vtr::ros_edge
