// toJson() of json.hpp for the runtime's types.
#include <cmath>
#include <numbers>

#include "vtr/geometry/rotations.hpp"
#include "vtr/serialize/json.hpp"

namespace vtr::serialize {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

std::string str(std::string_view s) { return std::string(s); }

Json pose2d(double x, double y, double yaw) {
  return {{"x", rounded(x, 3)}, {"y", rounded(y, 3)}, {"yaw_deg", rounded(yaw * kDeg, 2)}};
}

Json times(const runtime::StageTimes& t) {
  return {{"extract", rounded(t.extract_ms, 2)},   {"odometry", rounded(t.odometry_ms, 2)},
          {"localize", rounded(t.localize_ms, 2)}, {"control", rounded(t.control_ms, 2)},
          {"teach", rounded(t.teach_ms, 2)},       {"pipeline", rounded(t.pipeline_ms, 2)},
          {"handover", rounded(t.handover_ms, 2)}, {"runtime", rounded(t.runtime_ms, 2)},
          {"source", rounded(t.source_ms, 2)}};
}

Json counters(const runtime::Counters& c) {
  return {{"received", c.received},
          {"processed", c.processed},
          {"dropped", c.dropped},
          {"rejected_stamps", c.rejected_stamps}};
}

Json faults(const runtime::SensorFaultCounts& f) {
  return {{"missing", f.missing},        {"black", f.black},   {"saturated", f.saturated},
          {"frozen", f.frozen},          {"stamps", f.stamps}, {"longest_run", f.longest_run},
          {"text", runtime::describe(f)}};
}

}  // namespace

Json rounded(double x, int decimals) {
  if (!std::isfinite(x)) return nullptr;
  const double scale = std::pow(10.0, decimals);
  const double r = std::round(x * scale) / scale;
  return r == 0.0 ? 0.0 : r;  // no -0
}

Json toJson(const navigation::ObstacleStatus& o) {
  return {{"state", str(navigation::toString(o.state))},
          {"distance_m", o.distance_m ? rounded(*o.distance_m, 3) : Json(nullptr)},
          {"points", o.points},
          {"speed_limit_mps", rounded(o.speed_limit, 3)},
          {"stopped_s", rounded(o.stopped_s, 2)},
          {"stops", o.stops},
          {"detour_offset_m", rounded(o.detour_offset, 3)},
          {"detour_peak_m", rounded(o.detour_peak, 3)},
          {"detours", o.detours},
          {"no_room", o.no_room},
          {"check_ms", rounded(o.check_ms, 2)}};
}

Json toJson(const navigation::RepeatFrame& r) {
  const double yaw = geometry::toYawPitchRoll(r.T_m_v.rotation()).yaw;
  return {{"route_distance_m", rounded(r.route_distance, 3)},
          {"route_to_go_m", rounded(r.route_to_go, 3)},
          {"route_length_m", rounded(r.route_distance + r.route_to_go, 3)},
          {"lateral_error_m", rounded(r.lateral_error, 4)},
          {"heading_error_deg", rounded(r.heading_error * kDeg, 2)},
          {"localized", r.localized},
          {"starting", r.starting},
          {"inliers", r.inliers},
          {"matches", r.matches},
          {"candidates", r.candidates},
          {"carried", r.carried},
          {"experience_inliers", r.experience_inliers},
          {"experiences_selected", r.experiences_selected},
          {"experiences_stored", r.experiences_stored},
          {"localization_reason", r.localization_reason},
          {"unlocalized_distance_m", rounded(r.unlocalized_distance, 3)},
          {"vo_state", navigation::toString(r.vo_state)},
          {"predicted_distance_m", rounded(r.predicted_distance, 3)},
          {"vo_reason", r.vo_reason},
          {"submap", r.route_index},
          {"submap_id", r.submap.value},
          {"submaps", r.route_submaps},
          {"reverse", r.reverse},
          {"handoff", r.handoff},
          {"handoffs", r.handoffs},
          {"state", str(navigation::toString(r.state))},
          {"obstacle", toJson(r.obstacle)},
          {"pose_p", pose2d(r.pose_p.x, r.pose_p.y, r.pose_p.theta)},
          {"T_m_v", pose2d(r.T_m_v.translation().x(), r.T_m_v.translation().y(), yaw)}};
}

Json toJson(const navigation::TeachFrame& t) {
  const double yaw = geometry::toYawPitchRoll(t.T_v0_v.rotation()).yaw;
  return {{"length_m", rounded(t.length_m, 3)},
          {"submaps", t.submaps_written},
          {"tracked", t.tracked},
          {"vo_matches", t.vo_matches},
          {"vo_inliers", t.vo_inliers},
          {"frames", t.index + 1},
          {"pose", pose2d(t.T_v0_v.translation().x(), t.T_v0_v.translation().y(), yaw)}};
}

Json toJson(const runtime::PassSummary& s) {
  return {{"frames", s.frames},
          {"wall_s", rounded(s.wall_s, 2)},
          {"distance_m", rounded(s.distance_m, 3)},
          {"localized_fraction", rounded(s.localized_fraction, 4)},
          {"longest_dropout_m", rounded(s.longest_dropout_m, 3)},
          {"max_lateral_error_m", rounded(s.max_lateral_error_m, 4)},
          {"route_distance_m", rounded(s.route_distance_m, 3)},
          {"route_length_m", rounded(s.route_length_m, 3)},
          {"handoffs", s.handoffs},
          {"experiences_stored", s.experiences_stored},
          {"submaps", s.submaps}};
}

Json toJson(const runtime::PassOutcome& o) {
  return {{"pass_id", o.pass.value},
          {"pass_kind", str(runtime::toString(o.kind))},
          {"route", o.route},
          {"kind", str(runtime::toString(o.outcome))},
          {"code", str(runtime::toString(o.code))},
          {"reason", o.reason},
          {"summary", toJson(o.summary)}};
}

Json toJson(const runtime::RefusalRecord& r) {
  return {{"command", r.command}, {"code", str(runtime::toString(r.code))}, {"reason", r.reason}};
}

Json toJson(const runtime::CommandResult& r) {
  Json j = {
      {"accepted", r.accepted}, {"code", str(runtime::toString(r.code))}, {"reason", r.reason}};
  if (r.pass.value != 0) j["pass_id"] = r.pass.value;
  if (r.pending) j["pending"] = true;
  return j;
}

Json toJson(const runtime::Snapshot& s) {
  Json j = {{"sequence", s.sequence},
            {"stamp", rounded(s.stamp, 4)},
            {"frame", s.frame},
            {"mode", str(runtime::toString(s.mode))}};
  j["paused_from"] =
      s.mode == runtime::Mode::kPaused ? Json(str(runtime::toString(s.paused_from))) : Json();
  j["route"] = s.route;
  j["pass_id"] = s.pass.value;
  j["command"] = {{"v", rounded(s.command.v, 4)}, {"omega", rounded(s.command.omega, 4)}};
  j["teach"] = s.teach ? toJson(*s.teach) : Json();
  j["repeat"] = s.repeat ? toJson(*s.repeat) : Json();
  j["times_ms"] = times(s.times);
  j["counters"] = counters(s.counters);
  j["faults"] = faults(s.faults);
  j["frame_fault"] = s.frame_fault;
  j["last_refusal"] = s.last_refusal ? toJson(*s.last_refusal) : Json();
  j["last_outcome"] = s.last_outcome ? toJson(*s.last_outcome) : Json();
  j["stop_code"] = str(runtime::toString(s.stop_code));
  j["stop_reason"] = s.stop_reason;
  j["last_event"] = s.last_event;
  return j;
}

}  // namespace vtr::serialize
