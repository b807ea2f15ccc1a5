#pragma once
// The node's commands (docs/ros.md): the long ones as actionlib actions, the short ones as
// services, all answered with the runtime's codes.
//   teach   (vtr_msgs/TeachAction)   goal: route; runs as long as the teach pass; feedback:
//           taught length, submaps; result: the PassResult; succeeded only when end_teach
//           saved the route; preempt = stop
//   repeat  (vtr_msgs/RepeatAction)  goal: route, direction, start; feedback: distance along
//           the route, localized, lateral error; succeeded only on a completed route;
//           preempt = stop (zero command)
//   end_teach, cancel_teach, pause, resume, stop   (vtr_msgs/Command)
//   list_routes                                    (vtr_msgs/ListRoutes, the catalogue)
// A goal the runtime refuses is aborted at once with outcome "refused" and the refusal's
// code (busy, no_such_route, route_exists, invalid_name, ...).
#include <actionlib/server/simple_action_server.h>
#include <ros/ros.h>
#include <vtr_msgs/Command.h>
#include <vtr_msgs/ListRoutes.h>
#include <vtr_msgs/RepeatAction.h>
#include <vtr_msgs/TeachAction.h>

#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>

#include "vtr/runtime/runtime.hpp"

namespace vtr::ros_edge {

/// Keeps every pass's outcome for the action that waits on it (an inline observer).
class OutcomeBoard final : public runtime::Observer {
 public:
  void onSnapshot(const runtime::SnapshotPtr&) override {}
  void onOutcome(const runtime::PassOutcome& outcome) override;
  /// The outcome of `pass` once it ended, waiting at most timeout_s.
  std::optional<runtime::PassOutcome> wait(runtime::PassId pass, double timeout_s);

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::uint64_t, runtime::PassOutcome> outcomes_;
};

class PassActions {
 public:
  PassActions(ros::NodeHandle& nh, runtime::Runtime& runtime, std::shared_ptr<OutcomeBoard> board);
  ~PassActions();

 private:
  void teach(const vtr_msgs::TeachGoalConstPtr& goal);
  void repeat(const vtr_msgs::RepeatGoalConstPtr& goal);
  /// Waits for the pass's outcome, sending feedback and turning a preempt into a stop.
  template <class Server, class Feedback>
  std::optional<runtime::PassOutcome> follow(Server& server, runtime::PassId pass,
                                             Feedback (*feedback)(const runtime::Snapshot&));
  template <class Result, class Server>
  void finish(Server& server, const runtime::PassOutcome& outcome);
  bool command(const runtime::Command& command, vtr_msgs::Command::Response& response);
  void services(ros::NodeHandle& nh);

  runtime::Runtime& runtime_;
  std::shared_ptr<OutcomeBoard> board_;
  actionlib::SimpleActionServer<vtr_msgs::TeachAction> teach_;
  actionlib::SimpleActionServer<vtr_msgs::RepeatAction> repeat_;
  std::vector<ros::ServiceServer> services_;
};

}  // namespace vtr::ros_edge
