// ConsoleApi::command (console_api.hpp): a JSON command to the runtime or the simulator robot.
#include "console/console_api.hpp"

#include <cmath>

#include "vtr/runtime/route_name.hpp"

namespace vtr::console {
namespace {

using serialize::Json;

/// The field `key` of `request` as T, or the fallback when absent; a field of the wrong type
/// is a bad request (thrown as its reply).
template <class T>
T field(const Json& request, const char* key, T fallback) {
  if (!request.contains(key) || request[key].is_null()) return fallback;
  const Json& v = request[key];
  if constexpr (std::is_same_v<T, bool>) {
    if (!v.is_boolean()) throw badRequest("bad_field", std::string(key) + " must be true or false");
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!v.is_string()) throw badRequest("bad_field", std::string(key) + " must be a string");
  } else {
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw badRequest("bad_field", std::string(key) + " must be a finite number");
  }
  return v.get<T>();
}

double bounded(const Json& request, const char* key, double fallback, double lo, double hi) {
  const double x = field(request, key, fallback);
  if (x < lo || x > hi)
    throw badRequest("bad_field", std::string(key) + " must be in [" + std::to_string(lo) + ", " +
                                      std::to_string(hi) + "], got " + std::to_string(x));
  return x;
}

/// A route name field that must be there and must be a plain name.
std::string routeField(const Json& request) {
  const std::string route = field<std::string>(request, "route", "");
  if (route.empty()) throw badRequest("bad_field", "route: give the route's name");
  if (const auto error = runtime::routeNameError(route)) throw badRequest("invalid_name", *error);
  return route;
}

/// changes: "lighting,gravel" or ["lighting", "gravel"].
std::string changesField(const Json& request) {
  if (!request.contains("list")) return "none";
  const Json& list = request["list"];
  if (list.is_string()) return list.get<std::string>();
  if (!list.is_array()) throw badRequest("bad_field", "list must be a string or an array");
  std::string joined;
  for (const Json& item : list) {
    if (!item.is_string()) throw badRequest("bad_field", "list must hold strings");
    joined += (joined.empty() ? "" : ",") + item.get<std::string>();
  }
  return joined.empty() ? "none" : joined;
}

runtime::Command parseRuntimeCommand(const std::string& name, const Json& request,
                                     const ConsoleContext& c) {
  if (name == "teach") {
    runtime::TeachRequest r;
    r.route = routeField(request);
    r.replace = field(request, "replace", false);
    r.source = "console" + (c.robot ? ", simulator world " + c.world : std::string());
    return r;
  }
  if (name == "repeat") {
    runtime::RepeatRequest r;
    r.route = routeField(request);
    r.reverse = field(request, "reverse", false);
    r.label = "console";
    if (c.robot) {
      const std::string changes = c.robot->status().changes;
      r.changes = changes == "none" ? "" : changes;
    }
    return r;
  }
  if (name == "end_teach") return runtime::EndTeach{};
  if (name == "cancel_teach") return runtime::CancelTeach{field(request, "discard", true)};
  if (name == "pause") return runtime::Pause{};
  if (name == "resume") return runtime::Resume{};
  if (name == "turn_back")
    return runtime::TurnBack{
        field<std::string>(request, "reason", "turn back pressed in the console")};
  runtime::Stop stop;
  stop.why = field<std::string>(request, "reason", "stop pressed in the console");
  return stop;
}

ApiReply refusal(int status, const std::string& code, const std::string& reason) {
  return {status, Json{{"accepted", false}, {"code", code}, {"reason", reason}}};
}

}  // namespace

ApiReply badRequest(const std::string& code, const std::string& reason) {
  return refusal(400, code, reason);
}

ConsoleApi::ConsoleApi(ConsoleContext context, std::shared_ptr<PassHistory> history)
    : context_(std::move(context)), history_(std::move(history)) {}

ApiReply ConsoleApi::command(const std::string& body) const {
  const Json request = Json::parse(body, nullptr, false);
  if (request.is_discarded()) return badRequest("bad_json", "the body is not JSON");
  if (!request.is_object() || !request.contains("command") || !request["command"].is_string())
    return badRequest("bad_request", "give an object with \"command\": NAME");
  const std::string name = request["command"].get<std::string>();
  static const std::vector<std::string> kRuntime = {
      "teach", "end_teach", "cancel_teach", "repeat", "pause", "resume", "stop", "turn_back"};
  static const std::vector<std::string> kRobot = {"reset", "changes", "teleop"};
  const bool runtime_command = std::find(kRuntime.begin(), kRuntime.end(), name) != kRuntime.end();
  const bool robot_command = std::find(kRobot.begin(), kRobot.end(), name) != kRobot.end();
  if (!runtime_command && !robot_command)
    return badRequest("unknown_command", "unknown command '" + name.substr(0, 40) +
                                             "'; the commands: teach, end_teach, cancel_teach, "
                                             "repeat, pause, resume, stop, turn_back, reset, "
                                             "changes, teleop");
  try {
    if (context_.read_only)
      return refusal(403, "read_only", "the console is read-only (--read-only): no commands");
    if (runtime_command) return runtimeCommand(parseRuntimeCommand(name, request, context_));
    return robotCommand(name, request);
  } catch (const ApiReply& bad) {
    return bad;
  }
}

ApiReply ConsoleApi::runtimeCommand(const runtime::Command& command) const {
  const runtime::CommandResult r = context_.session->runtime().execute(command);
  return {r.accepted ? 200 : 409, serialize::toJson(r)};
}

ApiReply ConsoleApi::robotCommand(const std::string& name, const Json& request) const {
  sources::SimRobot* robot = context_.robot;
  if (!robot) return refusal(409, "no_simulator", name + ": the frame source is not the simulator");
  if (name == "teleop") {
    const double v = bounded(request, "v", 0.0, -1.0, 1.0);
    const double omega = bounded(request, "omega", 0.0, -1.5, 1.5);
    robot->teleop({v, omega});
    return {200, Json{{"accepted", true}, {"code", "none"}, {"reason", "teleop"}}};
  }
  if (name == "changes") {
    const std::string list = changesField(request);
    const double seed = bounded(request, "seed", 1.0, 0.0, 1e9);
    try {
      robot->setChanges(list, static_cast<std::uint64_t>(seed));
    } catch (const std::invalid_argument& e) {
      return badRequest("bad_field", e.what());
    }
    return {200, Json{{"accepted", true},
                      {"code", "none"},
                      {"reason", "changes '" + list + "' at the next reset"}}};
  }
  const runtime::Mode mode = context_.session->runtime().mode();
  if (mode == runtime::Mode::kTeaching || mode == runtime::Mode::kRepeating ||
      mode == runtime::Mode::kPaused)
    return refusal(409, "busy",
                   "reset: a pass is running (mode " + std::string(runtime::toString(mode)) +
                       "): stop it first");
  sources::SimReset where;
  const std::string at = field<std::string>(request, "at", "start");
  if (at != "start" && at != "end")
    return badRequest("bad_field", "at must be \"start\" or \"end\"");
  where.at_end = at == "end";
  where.lateral_m = bounded(request, "lateral_m", 0.0, -2.0, 2.0);
  where.heading_deg = bounded(request, "heading_deg", 0.0, -45.0, 45.0);
  where.along_m = bounded(request, "along_m", 0.0, 0.0, 1e6);
  std::future<void> applied = robot->reset(where);
  if (applied.wait_for(std::chrono::seconds(60)) != std::future_status::ready)
    return refusal(503, "timed_out", "reset: the simulator did not reach a frame within 60 s");
  try {
    applied.get();
  } catch (const std::exception& e) {
    return refusal(500, "error", std::string("reset failed: ") + e.what());
  }
  return {200, Json{{"accepted", true}, {"code", "none"}, {"reason", "reset to the " + at}}};
}

}  // namespace vtr::console
