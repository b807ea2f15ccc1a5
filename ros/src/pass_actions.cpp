#include "pass_actions.hpp"

#include <chrono>

#include "messages.hpp"
#include "vtr/map/route_catalog.hpp"

namespace vtr::ros_edge {

void OutcomeBoard::onOutcome(const runtime::PassOutcome& outcome) {
  std::lock_guard lock(mutex_);
  outcomes_[outcome.pass.value] = outcome;
  changed_.notify_all();
}

std::optional<runtime::PassOutcome> OutcomeBoard::wait(runtime::PassId pass, double timeout_s) {
  std::unique_lock lock(mutex_);
  const auto found = [&] { return outcomes_.count(pass.value) > 0; };
  if (!changed_.wait_for(lock, std::chrono::duration<double>(timeout_s), found))
    return std::nullopt;
  return outcomes_.at(pass.value);
}

namespace {

vtr_msgs::TeachFeedback teachFeedback(const runtime::Snapshot& s) {
  vtr_msgs::TeachFeedback f;
  f.pass = static_cast<std::uint32_t>(s.pass.value);
  if (s.teach) {
    f.taught_length_m = s.teach->length_m;
    f.submaps_written = static_cast<std::uint32_t>(s.teach->submaps_written);
    f.tracked = s.teach->tracked;
  }
  return f;
}

vtr_msgs::RepeatFeedback repeatFeedback(const runtime::Snapshot& s) {
  vtr_msgs::RepeatFeedback f;
  f.pass = static_cast<std::uint32_t>(s.pass.value);
  f.submap = -1;
  if (s.repeat) {
    f.route_distance_m = s.repeat->route_distance;
    f.route_to_go_m = s.repeat->route_to_go;
    f.localized = s.repeat->localized;
    f.lateral_error_m = s.repeat->lateral_error;
    f.heading_error_rad = s.repeat->heading_error;
    f.submap = s.repeat->submap.value;
  }
  return f;
}

}  // namespace

PassActions::PassActions(ros::NodeHandle& nh, runtime::Runtime& runtime,
                         std::shared_ptr<OutcomeBoard> board)
    : runtime_(runtime),
      board_(std::move(board)),
      teach_(
          nh, "teach", [this](const auto& goal) { teach(goal); }, false),
      repeat_(
          nh, "repeat", [this](const auto& goal) { repeat(goal); }, false) {
  teach_.start();
  repeat_.start();
  services(nh);
}

PassActions::~PassActions() {
  teach_.shutdown();
  repeat_.shutdown();
}

template <class Server, class Feedback>
std::optional<runtime::PassOutcome> PassActions::follow(
    Server& server, runtime::PassId pass, Feedback (*feedback)(const runtime::Snapshot&)) {
  bool stop_sent = false;
  std::uint64_t last_sequence = 0;
  while (true) {
    if (std::optional<runtime::PassOutcome> o = board_->wait(pass, 0.1)) return o;
    if (!ros::ok()) return std::nullopt;
    if (server.isPreemptRequested() && !stop_sent) {
      runtime_.stop("preempted by the action client");
      stop_sent = true;
    }
    const runtime::SnapshotPtr s = runtime_.latest();
    if (s->pass == pass && s->sequence != last_sequence) {
      last_sequence = s->sequence;
      server.publishFeedback(feedback(*s));
    }
  }
}

template <class Result, class Server>
void PassActions::finish(Server& server, const runtime::PassOutcome& o) {
  Result result;
  result.result = resultOf(o);
  if (o.outcome == runtime::OutcomeKind::kCompleted) {
    server.setSucceeded(result, o.reason);
  } else if (server.isPreemptRequested() && o.code == runtime::StopCode::kOperator) {
    server.setPreempted(result, o.reason);
  } else {
    server.setAborted(result, o.reason);
  }
}

void PassActions::teach(const vtr_msgs::TeachGoalConstPtr& goal) {
  runtime::TeachRequest request{goal->route, goal->replace != 0, goal->source};
  if (request.source.empty()) request.source = "ROS teach action";
  const runtime::CommandResult r = runtime_.execute(request);
  if (!r) {
    vtr_msgs::TeachResult result;
    result.result = refusedResult(r, "teach", goal->route);
    teach_.setAborted(result, r.reason);
    return;
  }
  if (std::optional<runtime::PassOutcome> o = follow(teach_, r.pass, &teachFeedback))
    finish<vtr_msgs::TeachResult>(teach_, *o);
  else
    teach_.setAborted(vtr_msgs::TeachResult(), "the node is shutting down");
}

void PassActions::repeat(const vtr_msgs::RepeatGoalConstPtr& goal) {
  runtime::RepeatRequest request;
  request.route = goal->route;
  request.reverse = goal->reverse;
  if (goal->start_distance_m >= 0.0) request.start.distance_m = goal->start_distance_m;
  request.record_experience = goal->record_experience;
  request.label = goal->label;
  const runtime::CommandResult r = runtime_.execute(request);
  if (!r) {
    vtr_msgs::RepeatResult result;
    result.result = refusedResult(r, "repeat", goal->route);
    repeat_.setAborted(result, r.reason);
    return;
  }
  if (std::optional<runtime::PassOutcome> o = follow(repeat_, r.pass, &repeatFeedback))
    finish<vtr_msgs::RepeatResult>(repeat_, *o);
  else
    repeat_.setAborted(vtr_msgs::RepeatResult(), "the node is shutting down");
}

bool PassActions::command(const runtime::Command& command, vtr_msgs::Command::Response& res) {
  const runtime::CommandResult r = runtime_.execute(command);
  res.accepted = r.accepted;
  res.code = std::string(runtime::toString(r.code));
  res.reason = r.reason;
  res.pass = static_cast<std::uint32_t>(r.pass.value);
  return true;  // a refusal is an answer, not a failed call
}

void PassActions::services(ros::NodeHandle& nh) {
  using Req = vtr_msgs::Command::Request;
  using Res = vtr_msgs::Command::Response;
  auto add = [&](const char* name, std::function<runtime::Command(const Req&)> make) {
    services_.push_back(nh.advertiseService<Req, Res>(
        name, [this, make](Req& req, Res& res) { return command(make(req), res); }));
  };
  add("end_teach", [](const Req&) { return runtime::Command(runtime::EndTeach{}); });
  add("cancel_teach", [](const Req& q) { return runtime::Command(runtime::CancelTeach{!q.keep}); });
  add("pause", [](const Req&) { return runtime::Command(runtime::Pause{}); });
  add("resume", [](const Req&) { return runtime::Command(runtime::Resume{}); });
  add("turn_back", [](const Req& q) {
    runtime::TurnBack turn;
    if (!q.why.empty()) turn.why = q.why;
    return runtime::Command(turn);
  });
  add("stop", [](const Req& q) {
    runtime::Stop stop;
    if (!q.why.empty()) stop.why = q.why;
    return runtime::Command(stop);
  });
  services_.push_back(
      nh.advertiseService<vtr_msgs::ListRoutes::Request, vtr_msgs::ListRoutes::Response>(
          "list_routes",
          [this](vtr_msgs::ListRoutes::Request&, vtr_msgs::ListRoutes::Response& res) {
            for (const map::RouteInfo& info : map::listRoutes(runtime_.maps()))
              res.routes.push_back(routeOf(info));
            return true;
          }));
}

}  // namespace vtr::ros_edge
