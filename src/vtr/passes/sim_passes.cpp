#include "vtr/passes/sim_passes.hpp"

#include <chrono>
#include <cmath>
#include <numbers>

#include "vtr/geometry/rotations.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/observers/progress_observer.hpp"
#include "vtr/runtime/runtime.hpp"
#include "vtr/sim/appearance.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/teach_pilot.hpp"
#include "vtr/sources/latest_command.hpp"
#include "vtr/sources/pilot_drive.hpp"

namespace vtr::passes {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kSubsteps = 5;  // physics steps per frame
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

runtime::RuntimeSetup simSetup(const sim::Simulator& sim, const std::filesystem::path& map,
                               runtime::Config config) {
  runtime::RuntimeSetup setup;
  setup.maps = map.has_parent_path() ? map.parent_path() : std::filesystem::path(".");
  setup.rig = sim.camera().rig;
  setup.T_v_c = sim.camera().T_v_c;
  setup.config = std::move(config);
  return setup;
}

runtime::StereoInput frameOf(const sim::StepResult& r, double render_ms) {
  runtime::StereoInput in;
  in.pair.left = r.pair.left;
  in.pair.right = r.pair.right;
  in.pair.stamp = r.pair.stamp;
  in.truth = runtime::GroundTruth{r.T_w_v, r.T_w_c};
  in.source_ms = render_ms;
  return in;
}

/// Pushes one frame and waits for it; throws if the runtime does not take it. A frame refused
/// for its stamp is counted by the runtime, which stops after too many in a row.
void pushAndWait(runtime::Runtime& rt, runtime::StereoInput input) {
  const runtime::PushResult pushed = rt.push(std::move(input));
  if (pushed != runtime::PushResult::kAccepted && pushed != runtime::PushResult::kRejectedStamp)
    throw std::runtime_error("the runtime did not take a simulator frame");
  if (!rt.flush(120.0)) throw std::runtime_error("the runtime did not process a frame in 120 s");
}

void addAll(runtime::Runtime& rt, const Observers& observers) {
  for (const auto& o : observers) rt.addObserver(o);
}

}  // namespace

SimTeachResult teachInSim(const sim::WorldSpec& world, const std::filesystem::path& map,
                          const SimTeachOptions& o, const Observers& observers) {
  const auto start = Clock::now();
  sim::Simulator sim(world, sim::SimulatorConfig{});
  sim::TeachPilotConfig pilot_config;
  pilot_config.speed = o.speed;
  sim::TeachPilot pilot(sim.route(), pilot_config);
  runtime::Runtime rt(simSetup(sim, map, offline(o.config, o.rate)));
  auto truth = std::make_shared<observers::TruthRecorder>();
  rt.addObserver(truth);
  const double length =
      o.max_length_m > 0 ? std::min(o.max_length_m, sim.route().length()) : sim.route().length();
  auto progress = std::make_shared<observers::ProgressObserver>(o.label, length);
  if (o.progress) rt.addObserver(progress);
  addAll(rt, observers);
  runtime::TeachRequest request;
  request.route = map.string();
  request.replace = o.replace;
  request.source = "sim world " + world.name;
  if (const runtime::CommandResult r = rt.startTeach(request); !r)
    throw std::runtime_error(r.reason);
  stopIfRequested(rt, o.stop);
  sources::PilotDriveLimits limits;
  limits.rate = o.rate;
  limits.substeps = kSubsteps;
  limits.max_progress_m = length;
  limits.max_frames = o.max_frames;
  sources::driveTeachPilot(sim, pilot, limits, [&rt, &o](sim::StepResult& r, double render_ms) {
    stopIfRequested(rt, o.stop);
    pushAndWait(rt, frameOf(r, render_ms));
    if (rt.mode() != runtime::Mode::kTeaching)
      throw std::runtime_error("teach stopped: " + rt.latest()->stop_reason);
  });
  stopIfRequested(rt, o.stop);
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

observers::RepeatResult repeatInSim(const sim::WorldSpec& world,
                                    const std::vector<io::StampedPose>& teach_gt,
                                    const SimRepeatOptions& o, const Observers& observers) {
  const auto start = Clock::now();
  sim::SimulatorConfig sim_config;
  sim_config.appearance = o.appearance ? *o.appearance : sim::parseChanges(o.changes, o.seed);
  sim_config.seed = o.seed;
  sim::Simulator sim(world, sim_config);
  {
    const geometry::Transform& T = o.reverse ? teach_gt.back().T : teach_gt.front().T;
    const double yaw = geometry::toYawPitchRoll(T.rotation()).yaw;
    const double lat = o.start_lateral, head = o.start_heading_deg / kDeg;
    sim.place(T.translation().x() - std::sin(yaw) * lat, T.translation().y() + std::cos(yaw) * lat,
              yaw + head);
  }
  runtime::RuntimeSetup setup = simSetup(sim, o.map, offline(o.config, 10.0));
  auto sink = std::make_shared<sources::LatestCommand>();
  setup.sink = sink;
  runtime::Runtime rt(std::move(setup));
  auto metrics = std::make_shared<observers::RepeatMetricsObserver>(o.name, teach_gt);
  rt.addObserver(metrics);
  if (!o.log_csv.empty())
    rt.addObserver(std::make_shared<observers::RepeatLogObserver>(o.log_csv, teach_gt));
  const double length = observers::groundTrack(teach_gt).length();
  auto progress = std::make_shared<observers::ProgressObserver>(o.name, length);
  if (o.progress) rt.addObserver(progress);
  addAll(rt, observers);
  runtime::RepeatRequest request;
  request.route = o.map.string();
  request.reverse = o.reverse;
  request.label = o.name;
  request.changes = o.appearance ? o.changes : (o.changes == "none" ? "" : o.changes);
  if (const runtime::CommandResult r = rt.startRepeat(request); !r)
    throw navigation::RepeatRefused(r.reason);
  const auto max_frames = static_cast<std::size_t>(3.0 * length / 0.05 + 200);
  for (std::size_t frame = 0; frame < max_frames; ++frame) {
    stopIfRequested(rt, o.stop);
    const auto render_start = Clock::now();
    const sim::StepResult r = sim.render();
    runtime::StereoInput input = frameOf(r, 1e3 * secondsSince(render_start));
    if (o.filter) input = o.filter(std::move(input), frame);
    pushAndWait(rt, std::move(input));
    if (rt.mode() != runtime::Mode::kRepeating) break;
    const control::VelocityCommand command = sink->get();
    for (int k = 0; k < kSubsteps; ++k) sim.advance(command.v, command.omega, 0.1 / kSubsteps);
  }
  if (o.progress) progress->done("end");
  stopIfRequested(rt, o.stop);
  observers::RepeatResult result = metrics->result();
  result.summary.wall_s = secondsSince(start);
  return result;
}

}  // namespace vtr::passes
