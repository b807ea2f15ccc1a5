// ConsoleApi's read side (console_api.hpp): the state, the routes with their layouts and
// reports, the session's passes and their tracks.
#include <cmath>
#include <numbers>

#include "console/console_api.hpp"
#include "vtr/runtime/route_name.hpp"

namespace vtr::console {
namespace {

using serialize::Json;
using serialize::rounded;
constexpr double kDeg = 180.0 / std::numbers::pi;

Json pose(const geometry::Pose2D& p) {
  return {{"x", rounded(p.x, 3)}, {"y", rounded(p.y, 3)}, {"yaw_deg", rounded(p.theta * kDeg, 2)}};
}

Json robotJson(const sources::SimRobotStatus& r) {
  return {{"world", r.world},
          {"t", rounded(r.t, 2)},
          {"frames", r.frames},
          {"pose",
           {{"x", rounded(r.x, 3)}, {"y", rounded(r.y, 3)}, {"yaw_deg", rounded(r.yaw * kDeg, 2)}}},
          {"v", rounded(r.v, 3)},
          {"route_s_m", rounded(r.route_s, 2)},
          {"route_lateral_m", rounded(r.route_lateral, 3)},
          {"route_length_m", rounded(r.route_length, 2)},
          {"pilot_done", r.pilot_done},
          {"driver", r.driver},
          {"changes", r.changes},
          {"pending_changes", r.pending_changes},
          {"render_ms", rounded(r.render_ms, 1)},
          {"sim_speed", rounded(r.sim_speed, 2)}};
}

Json pointJson(const TrackPoint& p, const std::optional<geometry::Pose2D>& in_route) {
  Json j = {{"d", rounded(p.distance, 3)},
            {"lat", rounded(p.lateral, 4)},
            {"head", rounded(p.heading_deg, 2)},
            {"inl", p.inliers},
            {"ms", rounded(p.ms, 1)},
            {"loc", p.localized}};
  j["true_lat"] = p.true_lateral ? rounded(*p.true_lateral, 4) : Json();
  if (p.handoff) j["handoff"] = true;
  if (p.starting) j["starting"] = true;
  if (in_route) j["x"] = rounded(in_route->x, 3), j["y"] = rounded(in_route->y, 3);
  return j;
}

Json passJson(const PassRecord& r) {
  Json j = {{"pass_id", r.id}, {"route", r.route}, {"kind", r.kind}, {"reverse", r.reverse}};
  j["outcome"] = r.outcome ? serialize::toJson(*r.outcome) : Json();
  j["report"] = r.report.empty() ? Json() : Json(r.report);
  return j;
}

}  // namespace

std::optional<geometry::Pose2D> ConsoleApi::mapPose(const runtime::Snapshot& s) const {
  if (s.teach) {
    if (const auto p = history_->latest()) return p->pose;
    return std::nullopt;
  }
  if (!s.repeat || s.route.empty()) return std::nullopt;
  try {
    const auto layout = layouts_.get(context_.session->runtime().routeFile(s.route));
    if (layout) return layout->inRoute(s.repeat->submap.value, s.repeat->pose_p);
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

Json ConsoleApi::state(const runtime::Snapshot& s) const {
  Json j = serialize::toJson(s);
  const navigation::RouteManagerConfig& limits = context_.config.repeat.route;
  j["limits"] = {{"max_unlocalized_distance_m", limits.max_unlocalized_distance},
                 {"max_lateral_error_m", limits.max_lateral_error},
                 {"max_heading_error_deg", rounded(limits.max_heading_error * kDeg, 1)}};
  const std::optional<geometry::Pose2D> map = mapPose(s);
  j["map_pose"] = map ? pose(*map) : Json();
  const std::optional<TrackPoint> latest = history_->latest();
  j["truth"] = {{"lateral_error_m",
                 latest && latest->true_lateral ? rounded(*latest->true_lateral, 4) : Json()}};
  j["point"] = latest ? pointJson(*latest, map) : Json();
  j["robot"] = context_.robot ? robotJson(context_.robot->status()) : Json();
  j["console"] = {{"read_only", context_.read_only},
                  {"token_required", context_.token_required},
                  {"world", context_.world},
                  {"maps", context_.session->runtime().maps().string()}};
  return j;
}

Json ConsoleApi::routeJson(const map::RouteInfo& info) const {
  Json j = serialize::toJson(info);
  if (!j.contains("passes")) return j;
  const std::filesystem::path reports = context_.session->runtime().maps() / "reports" / info.name;
  for (Json& pass : j["passes"]) {
    const std::string folder = "pass-" + std::to_string(pass["id"].get<std::int64_t>());
    const bool written = std::filesystem::exists(reports / folder / "index.html");
    pass["report"] =
        written ? Json("/reports/" + info.name + "/" + folder + "/index.html") : Json();
  }
  return j;
}

ApiReply ConsoleApi::routes() const {
  Json list = Json::array();
  for (const map::RouteInfo& r : map::listRoutes(context_.session->runtime().maps()))
    if (!runtime::routeNameError(r.name)) list.push_back(routeJson(r));
  return {200, Json{{"routes", std::move(list)}}};
}

ApiReply ConsoleApi::route(const std::string& name) const {
  if (const auto error = runtime::routeNameError(name)) return badRequest("invalid_name", *error);
  const std::filesystem::path file = context_.session->runtime().routeFile(name);
  if (!std::filesystem::exists(file))
    return {404, Json{{"code", "no_such_route"}, {"reason", "no route '" + name + "'"}}};
  Json j = routeJson(map::describeRoute(file));
  try {
    const auto layout = layouts_.get(file);
    Json submaps = Json::array();
    for (const SubmapLayout& s : layout->submaps) {
      Json path = Json::array();
      for (const geometry::Pose2D& p : s.path) path.push_back({rounded(p.x, 3), rounded(p.y, 3)});
      submaps.push_back({{"id", s.id}, {"index", s.index}, {"path", std::move(path)}});
    }
    j["layout"] = {{"submaps", std::move(submaps)}};
  } catch (const std::exception& e) {
    j["layout"] = {{"error", e.what()}};
  }
  return {200, j};
}

ApiReply ConsoleApi::passes() const {
  Json list = Json::array();
  for (const PassRecord& r : history_->passes()) list.push_back(passJson(r));
  return {200, Json{{"passes", std::move(list)}}};
}

ApiReply ConsoleApi::track(const std::string& id_text, std::size_t from) const {
  std::uint64_t id = 0;
  try {
    std::size_t used = 0;
    id = std::stoull(id_text, &used);
    if (used != id_text.size()) throw std::invalid_argument(id_text);
  } catch (const std::exception&) {
    return badRequest("bad_request", "a pass id is a whole number");
  }
  const std::optional<PassRecord> record = history_->pass(id, from);
  if (!record) return {404, Json{{"code", "no_such_pass"}, {"reason", "no pass " + id_text}}};
  std::shared_ptr<const RouteLayout> layout;
  if (record->kind == "repeat") try {
      layout = layouts_.get(context_.session->runtime().routeFile(record->route));
    } catch (const std::exception&) {
    }
  Json points = Json::array();
  for (const TrackPoint& p : record->points) {
    std::optional<geometry::Pose2D> in_route;
    if (record->kind == "teach") in_route = p.pose;
    if (layout) in_route = layout->inRoute(p.submap, p.pose);
    points.push_back(pointJson(p, in_route));
  }
  Json j = passJson(*record);
  j["from"] = from;
  j["points"] = std::move(points);
  return {200, j};
}

}  // namespace vtr::console
