#include "vtr/passes/sim_passes.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "vtr/geometry/rotations.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/observers/progress_observer.hpp"
#include "vtr/passes/pass_script.hpp"
#include "vtr/runtime/route_name.hpp"
#include "vtr/session/session.hpp"
#include "vtr/sim/appearance.hpp"
#include "vtr/sources/sim_robot.hpp"

namespace vtr::passes {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDeg = 180.0 / std::numbers::pi;

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

/// The simulator is an offline source: every frame processed, in order, at its fixed period.
runtime::Config offline(runtime::Config config, double rate) {
  config.runtime.delivery = runtime::FrameDelivery::kEveryFrame;
  config.runtime.fixed_frame_dt_s = 1.0 / rate;
  // Time is simulated and frames come when rendered: only a hung renderer should trip it.
  config.runtime.watchdog_s = 30.0;
  config.runtime.command_timeout_s = 60.0;
  return config;
}

/// A session on `robot` for one scripted pass on the route file `map`, halted until the
/// pass has begun (no frame is rendered before it).
std::unique_ptr<session::Session> scriptedSession(std::shared_ptr<sources::SimRobot> robot,
                                                  const runtime::RouteLocation& route,
                                                  runtime::Config config, double rate) {
  session::SessionSetup setup;
  setup.maps = route.maps;
  setup.config = offline(std::move(config), rate);
  setup.start_running = false;
  return std::make_unique<session::Session>(std::move(robot), std::move(setup));
}

void addAll(runtime::Runtime& rt, const Observers& observers) {
  for (const auto& o : observers) rt.addObserver(o);
}

}  // namespace

SimTeachResult teachInSim(const sim::WorldSpec& world, const std::filesystem::path& map,
                          const SimTeachOptions& o, const Observers& observers) {
  const auto start = Clock::now();
  const runtime::RouteLocation route = runtime::locateRoute(map);
  const double route_length = sim::Route(world.route_waypoints).length();
  const double length = o.max_length_m > 0 ? std::min(o.max_length_m, route_length) : route_length;
  sources::SimRobotConfig robot_config;
  robot_config.rate = o.rate;
  robot_config.pilot.speed = o.speed;
  robot_config.end_when_pilot_done = true;
  robot_config.max_pilot_progress_m = length;
  robot_config.max_frames = o.max_frames;
  auto robot = std::make_shared<sources::SimRobot>(world, robot_config);
  const auto session = scriptedSession(robot, route, o.config, o.rate);
  runtime::Runtime& rt = session->runtime();
  auto truth = std::make_shared<observers::TruthRecorder>();
  rt.addObserver(truth);
  auto progress = std::make_shared<observers::ProgressObserver>(o.label, length);
  if (o.progress) rt.addObserver(progress);
  addAll(rt, observers);
  runtime::TeachRequest request;
  request.route = route.name;
  request.replace = o.replace;
  request.source = "sim world " + world.name;
  if (const runtime::CommandResult r = rt.startTeach(request); !r)
    throw std::runtime_error(r.reason);
  stopIfRequested(rt, o.stop);
  runPass(*session, o.stop,
          [](const runtime::Snapshot& s) { return s.mode == runtime::Mode::kTeaching; });
  if (rt.mode() != runtime::Mode::kTeaching)
    throw std::runtime_error("teach stopped: " + rt.latest()->stop_reason);
  const runtime::CommandResult ended = rt.endTeach();
  if (!ended || !ended.teach) throw std::runtime_error(ended.reason);
  if (o.progress) progress->done();
  SimTeachResult result;
  result.summary = *ended.teach;
  result.gt = truth->track();
  result.track = observers::passTrack("teach", result.gt);
  result.wall_s = secondsSince(start);
  return result;
}

namespace {

/// Turns back once the repeat is `fraction` of `length` along its route; true while the turn
/// is under way (asked, the repeat back not yet driving).
class TurnBackScript {
 public:
  TurnBackScript(runtime::Runtime& rt, std::optional<double> fraction, double length)
      : rt_(rt), at_m_(fraction ? std::optional<double>(*fraction * length) : std::nullopt) {}
  bool step(const runtime::Snapshot& s) {
    if (!at_m_) return false;
    if (!asked_ && s.mode == runtime::Mode::kRepeating && s.repeat && !s.repeat->starting &&
        s.repeat->route_distance >= *at_m_) {
      asked_ = true;
      first_ = s.pass;
      rt_.submit(runtime::TurnBack{"turn back (scripted)"}, [](const runtime::CommandResult&) {});
    }
    if (!asked_ || done_) return false;
    done_ = s.pass.value != 0 && s.pass != first_;  // the repeat back has begun
    return !done_;
  }

 private:
  runtime::Runtime& rt_;
  std::optional<double> at_m_;
  bool asked_ = false, done_ = false;
  runtime::PassId first_;
};

}  // namespace

observers::RepeatResult repeatInSim(const sim::WorldSpec& world,
                                    const std::vector<io::StampedPose>& teach_gt,
                                    const SimRepeatOptions& o, const Observers& observers) {
  const auto start = Clock::now();
  const runtime::RouteLocation route = runtime::locateRoute(o.map);
  sources::SimRobotConfig robot_config;
  robot_config.sim.appearance = o.appearance ? *o.appearance : sim::parseChanges(o.changes, o.seed);
  robot_config.sim.seed = o.seed;
  robot_config.rate = o.rate;
  robot_config.filter = o.filter;
  auto robot = std::make_shared<sources::SimRobot>(world, robot_config);
  {
    const geometry::Transform& T = o.reverse ? teach_gt.back().T : teach_gt.front().T;
    const double yaw = geometry::toYawPitchRoll(T.rotation()).yaw;
    const double lat = o.start_lateral, head = o.start_heading_deg / kDeg;
    robot->place(T.translation().x() - std::sin(yaw) * lat,
                 T.translation().y() + std::cos(yaw) * lat, yaw + head);
  }
  const auto session = scriptedSession(robot, route, o.config, robot_config.rate);
  runtime::Runtime& rt = session->runtime();
  auto metrics = std::make_shared<observers::RepeatMetricsObserver>(o.name, teach_gt);
  rt.addObserver(metrics);
  if (!o.log_csv.empty())
    rt.addObserver(std::make_shared<observers::RepeatLogObserver>(o.log_csv, teach_gt));
  const double length = observers::groundTrack(teach_gt).length();
  auto progress = std::make_shared<observers::ProgressObserver>(o.name, length);
  if (o.progress) rt.addObserver(progress);
  addAll(rt, observers);
  const std::shared_ptr<void> attached = o.attach ? o.attach(*session, *robot) : nullptr;
  runtime::RepeatRequest request;
  request.route = route.name;
  request.reverse = o.reverse;
  request.label = o.name;
  request.changes = o.appearance ? o.changes : (o.changes == "none" ? "" : o.changes);
  if (const runtime::CommandResult r = rt.startRepeat(request); !r)
    throw navigation::RepeatRefused(r.reason);
  const auto max_frames = static_cast<std::size_t>(3.0 * length / 0.05 + 200);
  std::size_t frames = 0;
  TurnBackScript turn(rt, o.turn_back_at, length);
  runPass(*session, o.stop, [&](const runtime::Snapshot& s) {
    return ++frames < max_frames && (turn.step(s) || s.mode == runtime::Mode::kRepeating);
  });
  if (o.progress) progress->done("end");
  observers::RepeatResult result = metrics->result();
  result.summary.wall_s = secondsSince(start);
  if (const runtime::SnapshotPtr last = rt.latest(); last->last_outcome)
    result.store_errors = last->last_outcome->summary.store_errors;
  return result;
}

}  // namespace vtr::passes
