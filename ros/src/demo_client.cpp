#include "demo_client.hpp"

#include <actionlib/client/simple_action_client.h>
#include <ros/ros.h>
#include <unistd.h>
#include <vtr_msgs/Command.h>
#include <vtr_msgs/RepeatAction.h>
#include <vtr_msgs/SimMode.h>
#include <vtr_msgs/SimReset.h>
#include <vtr_msgs/TeachAction.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "demo_recorder.hpp"
#include "vtr/eval/repeat_summary_text.hpp"
#include "vtr/observers/truth_track.hpp"
#include "vtr/report/repeat_report.hpp"

namespace vtr::ros_edge {
namespace {

using TeachClient = actionlib::SimpleActionClient<vtr_msgs::TeachAction>;
using RepeatClient = actionlib::SimpleActionClient<vtr_msgs::RepeatAction>;

[[noreturn]] void fail(const std::string& what) { throw std::runtime_error("ros demo: " + what); }

template <class Srv>
typename Srv::Response call(const std::string& name, typename Srv::Request request) {
  Srv srv;
  srv.request = request;
  if (!ros::service::waitForService(name, ros::Duration(60.0))) fail("no service " + name);
  if (!ros::service::call(name, srv)) fail("the call of " + name + " failed");
  return srv.response;
}

void simMode(const DemoClientOptions& o, const std::string& mode) {
  vtr_msgs::SimMode::Request q;
  q.mode = mode;
  if (!call<vtr_msgs::SimMode>(o.sim_ns + "/set_mode", q).ok) fail("sim refused mode " + mode);
}

void simReset(const DemoClientOptions& o, bool at_end) {
  vtr_msgs::SimReset::Request q;
  q.at_end = at_end;
  const auto r = call<vtr_msgs::SimReset>(o.sim_ns + "/reset", q);
  if (!r.ok) fail("sim reset failed: " + r.error);
}

/// Waits until `done` or the timeout (wall), spinning nothing (an AsyncSpinner runs).
template <class Done>
void waitFor(Done done, double timeout_s, const std::string& what) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(timeout_s);
  while (!done()) {
    if (!ros::ok()) fail("interrupted while waiting for " + what);
    if (ros::WallTime::now() > end)
      fail("timed out after " + std::to_string(timeout_s) + " s waiting for " + what);
    ros::WallDuration(0.05).sleep();
  }
}

/// CPU seconds (user + system) the process has used; 0 when unknown.
double cpuSeconds(int pid) {
  if (pid <= 0) return 0.0;
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  const std::size_t close = text.rfind(')');
  if (close == std::string::npos) return 0.0;
  std::istringstream rest(text.substr(close + 2));
  std::string field;
  double utime = 0, stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) utime = std::stod(field);
    if (i == 15) stime = std::stod(field);
  }
  return (utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

/// The cost line of a repeat: latency image -> cmd_vel, and the node's CPU per frame
/// against the runtime's own work (the status' pipeline_ms).
void costLine(const std::string& name, std::vector<double> latency, double cpu_s,
              std::uint64_t frames, double pipeline_ms_sum) {
  if (latency.empty()) return;
  std::sort(latency.begin(), latency.end());
  const double median = latency[latency.size() / 2] * 1e3;
  const double p95 = latency[std::min(latency.size() - 1, latency.size() * 95 / 100)] * 1e3;
  std::printf(
      "ros demo: %s latency camera_info -> cmd_vel_stamped: median %.1f ms, p95 %.1f ms "
      "(%zu frames)\n",
      name.c_str(), median, p95, latency.size());
  if (frames > 0 && cpu_s > 0.0)
    std::printf(
        "ros demo: %s vtr_ros CPU %.1f ms/frame, the runtime's pipeline %.1f ms/frame "
        "(%llu frames)\n",
        name.c_str(), cpu_s * 1e3 / double(frames), pipeline_ms_sum / double(frames),
        static_cast<unsigned long long>(frames));
  std::fflush(stdout);
}

std::vector<io::StampedPose> teach(const DemoClientOptions& o, DemoRecorder& rec) {
  TeachClient client(o.vtr_ns + "/teach", true);
  if (!client.waitForServer(ros::Duration(60.0))) fail("no teach action server");
  simMode(o, "still");
  simReset(o, false);
  rec.clear();
  vtr_msgs::TeachGoal goal;
  goal.route = o.route;
  goal.replace = true;
  goal.source = "vtr_ros_demo";
  client.sendGoal(goal);
  waitFor([&] { return rec.status().mode == "teaching" || client.getState().isDone(); }, 60.0,
          "the teach to start");
  if (client.getState().isDone())
    fail("teach refused: " + client.getResult()->result.code + ": " +
         client.getResult()->result.reason);
  std::cout << "ros demo: teaching " << o.route << " (the pilot drives)" << std::endl;
  simMode(o, "pilot");
  waitFor(
      [&] {
        const vtr_msgs::SimStatus s = rec.simStatus();
        return s.pilot_done || (o.teach_length_m > 0.0 && s.route_s >= o.teach_length_m);
      },
      o.timeout_s, "the pilot to drive the route");
  simMode(o, "still");
  ros::WallDuration(0.5).sleep();  // a few frames standing still end the taught path
  const auto r = call<vtr_msgs::Command>(o.vtr_ns + "/end_teach", {});
  if (!r.accepted) fail("end_teach refused: " + r.code + ": " + r.reason);
  if (!client.waitForResult(ros::Duration(60.0))) fail("no teach result");
  const vtr_msgs::PassResult& res = client.getResult()->result;
  if (client.getState() != actionlib::SimpleClientGoalState::SUCCEEDED)
    fail("teach ended " + res.outcome + ": " + res.code + ": " + res.reason);
  std::cout << "ros demo: taught " << res.distance_m << " m, " << res.submaps << " submaps"
            << std::endl;
  return rec.truth();
}

eval::RepeatSummary repeat(const DemoClientOptions& o, DemoRecorder& rec, bool reverse,
                           const std::vector<io::StampedPose>& teach_gt,
                           report::RepeatReport& report) {
  RepeatClient client(o.vtr_ns + "/repeat", true);
  if (!client.waitForServer(ros::Duration(60.0))) fail("no repeat action server");
  const std::string name = reverse ? "reverse" : "forward";
  simMode(o, "cmd_vel");
  rec.clear();
  const auto start = std::chrono::steady_clock::now();
  vtr_msgs::RepeatGoal goal;
  goal.route = o.route;
  goal.reverse = reverse;
  goal.start_distance_m = -1.0;
  goal.record_experience = true;
  goal.label = "ros demo " + name;
  std::cout << "ros demo: repeat " << name << std::endl;
  const double cpu0 = cpuSeconds(o.vtr_pid);
  const std::uint64_t processed0 = rec.status().processed;
  client.sendGoal(goal);
  if (!client.waitForResult(ros::Duration(o.timeout_s))) {
    client.cancelGoal();
    fail("repeat " + name + " did not end in " + std::to_string(o.timeout_s) + " s");
  }
  ros::WallDuration(0.3).sleep();  // the last status and truth messages
  const double cpu_s = cpuSeconds(o.vtr_pid) - cpu0;
  const std::uint64_t processed = rec.status().processed - processed0;
  const vtr_msgs::PassResult& res = client.getResult()->result;
  if (res.outcome == "refused") fail("repeat refused: " + res.code + ": " + res.reason);
  eval::RepeatSummary s;
  s.name = name;
  s.completed = client.getState() == actionlib::SimpleClientGoalState::SUCCEEDED;
  s.outcome = s.completed ? "completed" : res.code + ": " + res.reason;
  s.handoffs = res.handoffs;
  const std::vector<eval::RepeatSample> samples = rec.samples(res.pass, teach_gt);
  eval::summarizeRepeat(samples, s);
  double pipeline_sum = 0.0;
  for (const eval::RepeatSample& x : samples) pipeline_sum += x.processing_ms;
  costLine(name, rec.latencies(), cpu_s, processed,
           samples.empty() ? 0.0 : pipeline_sum * double(processed) / double(samples.size()));
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  eval::PassTrack track = observers::passTrack(name, rec.truth());
  report.repeats.push_back(track);
  report.summaries.push_back(s);
  io::writeTrajectory(o.out / ("repeat_" + name + "_gt.tum"), rec.truth(),
                      io::TrajectoryFormat::kTum);
  std::cout << eval::summaryTable({s}) << std::flush;
  return s;
}

}  // namespace

int runDemoClient(const DemoClientOptions& o) {
  std::filesystem::create_directories(o.out);
  ros::NodeHandle nh;
  DemoRecorder rec(nh, o.vtr_ns);
  const auto start = std::chrono::steady_clock::now();
  const std::vector<io::StampedPose> teach_gt = teach(o, rec);
  if (teach_gt.size() < 2) fail("no ground truth received during the teach");
  io::writeTrajectory(o.out / "teach_gt.tum", teach_gt, io::TrajectoryFormat::kTum);
  report::RepeatReport report;
  report.title = "vtr ROS demo: " + o.route;
  report.world = o.route;
  report.teach = observers::passTrack("teach", teach_gt);
  simReset(o, false);
  int incomplete = !repeat(o, rec, false, teach_gt, report).completed;
  if (o.reverse) incomplete += !repeat(o, rec, true, teach_gt, report).completed;
  simMode(o, "still");
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  report.notes = "Everything through ROS topics, actions and services (vtr_ros_demo).\n";
  report::writeRepeatReport(o.out, report);
  std::cout << eval::summaryTable(report.summaries) << "report: " << (o.out / "index.html").string()
            << std::endl;
  return incomplete;
}

}  // namespace vtr::ros_edge
