// vtr_ros and vtr_sim_ros on a private ROS graph (ros_graph.hpp): the commands through the
// real actions and services, refused with the runtime's codes; a teach preempted and one
// cancelled; the route list. (The closed loop over ROS: ros_closed_loop_test.sh.)
#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <ros/ros.h>
#include <vtr_msgs/Command.h>
#include <vtr_msgs/ListRoutes.h>
#include <vtr_msgs/RepeatAction.h>
#include <vtr_msgs/SimMode.h>
#include <vtr_msgs/Status.h>
#include <vtr_msgs/TeachAction.h>

#include <memory>

#include "ros_graph.hpp"

namespace vtr::ros_edge {
namespace {

using actionlib::SimpleClientGoalState;
using TeachClient = actionlib::SimpleActionClient<vtr_msgs::TeachAction>;
using RepeatClient = actionlib::SimpleActionClient<vtr_msgs::RepeatAction>;

class RosNodeTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = std::filesystem::temp_directory_path() / ("vtr_ros_test_" + std::to_string(::getpid()));
    std::filesystem::remove_all(root_);
    graph_ = std::make_unique<testing::RosGraph>(root_ / "logs");
    const std::string pkg = VTR_ROS_PKG_DIR;
    graph_->start("vtr_sim", {pkg + "/vtr_sim_ros", "__name:=vtr_sim", "_pace:=1.0"});
    graph_->start("vtr", {pkg + "/vtr_ros", "__name:=vtr", "_maps:=" + (root_ / "maps").string(),
                          "_watchdog_s:=2.0", "_console_port:=0"});
    ros::M_string remap{{"__master", graph_->masterUri()}};
    ros::init(remap, "vtr_ros_test",
              ros::init_options::AnonymousName | ros::init_options::NoSigintHandler);
    nh_ = std::make_unique<ros::NodeHandle>();
    spinner_ = std::make_unique<ros::AsyncSpinner>(2);
    spinner_->start();
    ASSERT_TRUE(ros::service::waitForService("/vtr/stop", ros::Duration(60.0)))
        << "vtr_ros did not come up; see " << (root_ / "logs").string();
  }
  static void TearDownTestSuite() {
    spinner_->stop();
    nh_.reset();
    ros::shutdown();
    graph_.reset();  // stops the nodes and the master by pid
    std::filesystem::remove_all(root_ / "maps");
  }

  static vtr_msgs::Command::Response command(const std::string& name) {
    vtr_msgs::Command srv;
    EXPECT_TRUE(ros::service::call("/vtr/" + name, srv)) << name;
    return srv.response;
  }

  static std::filesystem::path root_;
  static std::unique_ptr<testing::RosGraph> graph_;
  static std::unique_ptr<ros::NodeHandle> nh_;
  static std::unique_ptr<ros::AsyncSpinner> spinner_;
};

std::filesystem::path RosNodeTest::root_;
std::unique_ptr<testing::RosGraph> RosNodeTest::graph_;
std::unique_ptr<ros::NodeHandle> RosNodeTest::nh_;
std::unique_ptr<ros::AsyncSpinner> RosNodeTest::spinner_;

TEST_F(RosNodeTest, ShortCommandsWithoutAPassAreRefusedWithTheirCodes) {
  const auto stop = command("stop");
  EXPECT_FALSE(stop.accepted);
  EXPECT_EQ(stop.code, "nothing_to_stop");
  EXPECT_EQ(command("end_teach").code, "not_teaching");
  EXPECT_EQ(command("pause").code, "nothing_to_pause");
  EXPECT_EQ(command("resume").code, "not_paused");
}

TEST_F(RosNodeTest, RepeatOfAMissingRouteAndABadNameAreAbortedAsRefused) {
  RepeatClient repeat("/vtr/repeat", true);
  ASSERT_TRUE(repeat.waitForServer(ros::Duration(30.0)));
  vtr_msgs::RepeatGoal goal;
  goal.route = "no-such-route";
  goal.start_distance_m = -1.0;
  ASSERT_TRUE(repeat.sendGoalAndWait(goal, ros::Duration(30.0)).isDone());
  EXPECT_EQ(repeat.getState(), SimpleClientGoalState::ABORTED);
  EXPECT_EQ(repeat.getResult()->result.outcome, "refused");
  EXPECT_EQ(repeat.getResult()->result.code, "no_such_route");

  TeachClient teach("/vtr/teach", true);
  ASSERT_TRUE(teach.waitForServer(ros::Duration(30.0)));
  vtr_msgs::TeachGoal bad;
  bad.route = "../outside";
  ASSERT_TRUE(teach.sendGoalAndWait(bad, ros::Duration(30.0)).isDone());
  EXPECT_EQ(teach.getState(), SimpleClientGoalState::ABORTED);
  EXPECT_EQ(teach.getResult()->result.code, "invalid_name");
  EXPECT_FALSE(std::filesystem::exists(root_ / "outside.vtrmap"));
}

TEST_F(RosNodeTest, ATeachIsBusyForARepeatThenCancelledOrPreempted) {
  TeachClient teach("/vtr/teach", true);
  RepeatClient repeat("/vtr/repeat", true);
  ASSERT_TRUE(teach.waitForServer(ros::Duration(30.0)));
  ASSERT_TRUE(repeat.waitForServer(ros::Duration(30.0)));
  vtr_msgs::TeachGoal goal;
  goal.route = "r1";
  std::uint32_t feedback_pass = 0;
  teach.sendGoal(goal, TeachClient::SimpleDoneCallback(), TeachClient::SimpleActiveCallback(),
                 [&](const vtr_msgs::TeachFeedbackConstPtr& f) { feedback_pass = f->pass; });
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(30.0);
  while (feedback_pass == 0 && ros::WallTime::now() < end) ros::WallDuration(0.05).sleep();
  ASSERT_GT(feedback_pass, 0u) << "no teach feedback";

  vtr_msgs::RepeatGoal busy;
  busy.route = "r1";
  busy.start_distance_m = -1.0;
  ASSERT_TRUE(repeat.sendGoalAndWait(busy, ros::Duration(30.0)).isDone());
  EXPECT_EQ(repeat.getResult()->result.code, "busy");

  const auto cancel = command("cancel_teach");
  EXPECT_TRUE(cancel.accepted) << cancel.reason;
  ASSERT_TRUE(teach.waitForResult(ros::Duration(30.0)));
  EXPECT_EQ(teach.getState(), SimpleClientGoalState::ABORTED);
  EXPECT_EQ(teach.getResult()->result.outcome, "cancelled");
  EXPECT_EQ(teach.getResult()->result.pass, feedback_pass);

  // A second teach, preempted by the client: the pass is stopped by the operator.
  goal.route = "r2";
  teach.sendGoal(goal);
  ros::WallDuration(1.5).sleep();
  teach.cancelGoal();
  ASSERT_TRUE(teach.waitForResult(ros::Duration(30.0)));
  EXPECT_EQ(teach.getState(), SimpleClientGoalState::PREEMPTED);
  EXPECT_EQ(teach.getResult()->result.outcome, "stopped");
  EXPECT_EQ(teach.getResult()->result.code, "operator");
  EXPECT_GT(teach.getResult()->result.pass, feedback_pass);
}

TEST_F(RosNodeTest, StatusFlowsAndTheRouteListAnswers) {
  const auto status =
      ros::topic::waitForMessage<vtr_msgs::Status>("/vtr/status", *nh_, ros::Duration(30.0));
  ASSERT_TRUE(status != nullptr);
  EXPECT_FALSE(status->mode.empty());
  EXPECT_GT(status->received, 0u);
  vtr_msgs::ListRoutes routes;
  ASSERT_TRUE(ros::service::call("/vtr/list_routes", routes));
  for (const vtr_msgs::RouteInfo& r : routes.response.routes) EXPECT_NE(r.name, "outside");
}

// ~console_port: the browser console's API on the robot's session.
TEST_F(RosNodeTest, TheConsoleServesTheRobotsSession) {
  std::string url;
  ASSERT_TRUE(ros::param::get("/vtr/console_url", url));
  ASSERT_EQ(url.rfind("http://127.0.0.1:", 0), 0u) << url;
  const int port = std::stoi(url.substr(17));
  httplib::Client client("127.0.0.1", port);
  client.set_read_timeout(5, 0);
  const auto state = client.Get("/api/state");
  ASSERT_TRUE(state) << "no answer from " << url;
  EXPECT_EQ(state->status, 200);
  EXPECT_NE(state->body.find("\"mode\""), std::string::npos);
  // A robot command needs the simulator source: this session's source is the ROS topics.
  const auto teleop = client.Post("/api/command", R"({"command": "teleop", "v": 0.1, "omega": 0})",
                                  "application/json");
  ASSERT_TRUE(teleop);
  EXPECT_EQ(teleop->status, 409);
  EXPECT_NE(teleop->body.find("no_simulator"), std::string::npos) << teleop->body;
}

}  // namespace
}  // namespace vtr::ros_edge
