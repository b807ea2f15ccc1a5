#pragma once
// The console's JSON API without the HTTP around it (console_server.hpp serves it): commands
// in, answers out as a status code and a JSON body, the state of the session, its routes and
// passes. docs/console.md is its reference.
//
//   POST /api/command {"command": "teach", "route": NAME}      200 accepted / 409 refused
//                     end_teach, cancel_teach, repeat (route, reverse), pause, resume, stop,
//                     reset (lateral_m, heading_deg, at, along_m), changes (list, seed),
//                     teleop (v, omega)                        400 for a malformed request,
//                                                              403 read-only
#include <filesystem>
#include <memory>
#include <string>

#include "console/pass_history.hpp"
#include "console/route_layout.hpp"
#include "vtr/serialize/json.hpp"
#include "vtr/session/session.hpp"
#include "vtr/sources/sim_robot.hpp"

namespace vtr::console {

struct ApiReply {
  int status = 200;
  serialize::Json body;
};

struct ConsoleContext {
  session::Session* session = nullptr;
  sources::SimRobot* robot = nullptr;  ///< the simulator robot, when the source is one
  std::string world;                   ///< of the simulator robot
  runtime::Config config;              ///< the session's (for the limits the page shows)
  bool read_only = false;
  bool token_required = false;
};

class ConsoleApi {
 public:
  ConsoleApi(ConsoleContext context, std::shared_ptr<PassHistory> history);

  /// POST /api/command with this body.
  ApiReply command(const std::string& body) const;
  /// GET /api/state: the snapshot, the robot, the limits, the true error, the map pose.
  serialize::Json state(const runtime::Snapshot& snapshot) const;
  /// GET /api/routes, /api/routes/NAME (with its layout), /api/passes, /api/passes/ID/track.
  ApiReply routes() const;
  ApiReply route(const std::string& name) const;
  ApiReply passes() const;
  ApiReply track(const std::string& id, std::size_t from) const;

  const ConsoleContext& context() const { return context_; }

 private:
  ApiReply runtimeCommand(const runtime::Command& command) const;
  ApiReply robotCommand(const std::string& name, const serialize::Json& request) const;
  serialize::Json routeJson(const map::RouteInfo& info) const;
  std::optional<geometry::Pose2D> mapPose(const runtime::Snapshot& s) const;

  ConsoleContext context_;
  std::shared_ptr<PassHistory> history_;
  mutable LayoutCache layouts_;
};

/// 400 with {"accepted": false, "code": code, "reason": reason}.
ApiReply badRequest(const std::string& code, const std::string& reason);

}  // namespace vtr::console
