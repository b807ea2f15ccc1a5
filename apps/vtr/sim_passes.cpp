#include "sim_passes.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>

#include "progress.hpp"
#include "vtr/geometry/rotations.hpp"
#include "vtr/odometry/visual_odometry.hpp"
#include "vtr/sim/appearance.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/teach_pilot.hpp"
#include "vtr/vision/stereo_extractor.hpp"

namespace vtr::cli {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kFrameDt = 0.1;  // 10 frames per second
constexpr int kSubsteps = 5;      // physics steps per frame

double secondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}
double msSince(Clock::time_point t) { return 1e3 * secondsSince(t); }
constexpr double kDeg = 180.0 / std::numbers::pi;

eval::GroundTrack teachTrack(const std::vector<io::StampedPose>& gt) {
  std::vector<Eigen::Vector2d> xy;
  for (const io::StampedPose& p : gt) xy.emplace_back(p.T.translation().x(), p.T.translation().y());
  return eval::GroundTrack(std::move(xy));
}

void writeCsvHeader(std::ofstream& csv) {
  csv << "frame,t,submap,localized,matches,inliers,quality,est_x,est_y,est_theta,est_lateral,est_"
         "heading,"
         "true_x,true_y,true_z,true_yaw,true_lateral,true_heading,true_s,v,omega,state,handoff,"
         "handoff_waited,"
         "extract_ms,odometry_ms,localize_ms,control_ms,total_ms,render_ms,reason\n";
}

}  // namespace

eval::PassTrack passTrack(const std::string& name, const std::vector<io::StampedPose>& gt) {
  eval::PassTrack t;
  t.name = name;
  double d = 0.0;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    const geometry::Vec3 r = gt[i].T.translation();
    if (i > 0) d += (r - gt[i - 1].T.translation()).norm();
    const geometry::YawPitchRoll ypr = geometry::toYawPitchRoll(gt[i].T.rotation());
    t.x.push_back(r.x());
    t.y.push_back(r.y());
    t.distance.push_back(d);
    t.pitch_deg.push_back(ypr.pitch * kDeg);
    t.roll_deg.push_back(ypr.roll * kDeg);
  }
  return t;
}

SimTeachResult teachInSim(const sim::WorldSpec& world, const std::filesystem::path& map,
                          double max_length_m, const std::string& label) {
  const auto start = Clock::now();
  sim::Simulator sim(world, sim::SimulatorConfig{});
  sim::TeachPilot pilot(sim.route(), sim::TeachPilotConfig{});
  map::MapMetadata metadata;
  metadata.T_v_c = sim.camera().T_v_c;
  metadata.rig = sim.camera().rig;
  metadata.source = "sim world " + world.name;
  navigation::TeachPipeline teach(map, metadata, {}, true);
  vision::StereoExtractor extractor(sim.camera().rig);
  odometry::VisualOdometry vo(sim.camera().rig);
  const double length =
      max_length_m > 0 ? std::min(max_length_m, sim.route().length()) : sim.route().length();
  Progress progress(label, static_cast<std::size_t>(length + 0.5));
  SimTeachResult result;
  for (bool done = false; !done;) {
    const sim::StepResult r = sim.render();
    vision::ExtractionTimes times;
    const vision::StereoFrame frame = extractor.extract(r.left, r.right, r.t, &times);
    const odometry::FrameEstimate estimate = vo.process(frame);
    teach.recordStage("extract", times.detect_ms + times.stereo_ms);
    teach.recordStage("odometry", estimate.times.total_ms);
    teach.process(frame, estimate);
    result.gt.push_back({r.t, r.T_w_v});
    for (int k = 0; k < kSubsteps && !done; ++k) {
      const sim::PilotCommand cmd = pilot.command(sim.state(), kFrameDt / kSubsteps);
      done = cmd.done || pilot.progress() >= length;
      sim.advance(cmd.v, cmd.omega, kFrameDt / kSubsteps);
    }
    progress.update(
        std::min(static_cast<std::size_t>(pilot.progress()), static_cast<std::size_t>(length)),
        std::to_string(teach.submapsWritten()) + " submaps");
  }
  progress.update(static_cast<std::size_t>(length + 0.5), "done");
  result.summary = teach.finish();
  result.track = passTrack("teach", result.gt);
  result.wall_s = secondsSince(start);
  return result;
}

namespace {

void placeRover(sim::Simulator& sim, const std::vector<io::StampedPose>& teach_gt,
                const SimRepeatOptions& o) {
  const double lat = o.start_lateral, head = o.start_heading_deg / kDeg;
  const geometry::Transform& T = o.reverse ? teach_gt.back().T : teach_gt.front().T;
  const double yaw = geometry::toYawPitchRoll(T.rotation()).yaw;
  const double x = T.translation().x(), y = T.translation().y();
  sim.place(x - std::sin(yaw) * lat, y + std::cos(yaw) * lat, yaw + head);
}

struct FrameTruth {
  eval::GroundTrack::Projection proj;
  double yaw = 0.0;
  double heading_error = 0.0;
};

void logFrame(std::ofstream& csv, const navigation::RepeatFrame& f, const sim::StepResult& r,
              const FrameTruth& truth, double render_ms) {
  if (!csv.is_open()) return;
  char line[1024];
  const geometry::Vec3 p = r.T_w_v.translation();
  std::snprintf(line, sizeof(line),
                "%zu,%.3f,%lld,%d,%d,%d,%.3f,%.4f,%.4f,%.5f,%.4f,%.5f,%.4f,%.4f,%.4f,%.5f,%.4f,%."
                "5f,%.3f,%.4f,%.4f,"
                "%s,%d,%d,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,\"%s\"\n",
                f.index, f.timestamp, static_cast<long long>(f.submap.value), f.localized,
                f.matches, f.inliers, f.quality, f.pose_p.x, f.pose_p.y, f.pose_p.theta,
                f.lateral_error, f.heading_error, p.x(), p.y(), p.z(), truth.yaw,
                truth.proj.lateral, truth.heading_error, truth.proj.s, f.command.v, f.command.omega,
                std::string(navigation::toString(f.state)).c_str(), f.handoff, f.handoff_waited,
                f.times.extract_ms, f.times.odometry_ms, f.times.localize_ms, f.times.control_ms,
                f.times.total_ms, render_ms, (f.localization_reason + " " + f.message).c_str());
  csv << line;
}

struct StageSums {
  double extract = 0, odometry = 0, localize = 0, control = 0;
  void add(const navigation::RepeatStageTimes& t) {
    extract += t.extract_ms, odometry += t.odometry_ms, localize += t.localize_ms,
        control += t.control_ms;
  }
};

/// Summary, figure track and outcome of a finished repeat.
void finishRepeat(const navigation::RepeatPipeline& repeat,
                  const std::vector<eval::RepeatSample>& samples, const StageSums& stages,
                  const SimRepeatOptions& o, SimRepeatResult& result) {
  eval::RepeatSummary& s = result.summary;
  s.name = o.name;
  s.completed = repeat.status().state == navigation::RouteState::kComplete;
  if (s.completed)
    s.outcome = "completed";
  else if (s.outcome.empty())
    s.outcome = "frame limit reached before the end of the route";
  s.handoffs = repeat.handoffs();
  eval::summarizeRepeat(samples, s);
  result.track = passTrack(o.name, result.gt);
  for (const eval::RepeatSample& sample : samples) {
    result.track.lateral.push_back(sample.lateral_true);
    result.track.heading_deg.push_back(sample.heading_true * kDeg);
    result.track.localized.push_back(sample.localized);
  }
  const double n = double(std::max<std::size_t>(1, samples.size()));
  result.track.stage_mean_ms = {{"extract", stages.extract / n},
                                {"odometry", stages.odometry / n},
                                {"localize", stages.localize / n},
                                {"control", stages.control / n}};
}

}  // namespace

SimRepeatResult repeatInSim(const sim::WorldSpec& world,
                            const std::vector<io::StampedPose>& teach_gt,
                            const SimRepeatOptions& o) {
  const auto start = Clock::now();
  sim::SimulatorConfig config;
  config.appearance = sim::parseChanges(o.changes, o.seed);
  config.seed = o.seed;
  sim::Simulator sim(world, config);
  placeRover(sim, teach_gt, o);
  const control::Direction direction =
      o.reverse ? control::Direction::kReverse : control::Direction::kForward;
  navigation::RepeatPipeline repeat(o.map, sim.camera().rig, direction, o.config);
  const eval::GroundTrack track = teachTrack(teach_gt);
  std::ofstream csv;
  if (!o.log_csv.empty()) {
    csv.open(o.log_csv);
    if (!csv) throw std::runtime_error("cannot write log " + o.log_csv.string());
    writeCsvHeader(csv);
  }
  SimRepeatResult result;
  std::vector<eval::RepeatSample> samples;
  StageSums stages;
  Progress progress(o.name, static_cast<std::size_t>(track.length() + 0.5));
  std::optional<std::size_t> hint;
  const std::size_t max_frames = static_cast<std::size_t>(3.0 * track.length() / 0.05 + 200);
  double driven = 0.0;
  for (std::size_t frame = 0; frame < max_frames; ++frame) {
    auto t0 = Clock::now();
    const sim::StepResult r = sim.render();
    const double render_ms = msSince(t0);
    const navigation::RepeatFrame f = repeat.processImages(r.left, r.right, r.t, kFrameDt);
    FrameTruth truth;
    const geometry::Vec3 p = r.T_w_v.translation();
    truth.proj = track.project({p.x(), p.y()}, hint);
    hint = truth.proj.segment;
    truth.yaw = geometry::toYawPitchRoll(r.T_w_v.rotation()).yaw;
    truth.heading_error = geometry::wrapAngle(truth.yaw - truth.proj.heading);
    if (!result.gt.empty()) driven += (p - result.gt.back().T.translation()).norm();
    result.gt.push_back({r.t, r.T_w_v});
    samples.push_back({driven, p.x(), p.y(), truth.proj.lateral, truth.heading_error, f.localized,
                       f.times.total_ms, f.handoff_waited});
    stages.add(f.times);
    logFrame(csv, f, r, truth, render_ms);
    result.summary.outcome =
        f.state == navigation::RouteState::kStopped
            ? std::string(navigation::toString(f.stop_reason)) + ": " + f.message
            : "";
    char extra[160];
    std::snprintf(extra, sizeof(extra), "submap %lld, lat %+.2f m, %s",
                  static_cast<long long>(f.submap.value), truth.proj.lateral,
                  f.localized ? "localized" : "VO only");
    progress.update(
        std::min(static_cast<std::size_t>(o.reverse ? track.length() - truth.proj.s : truth.proj.s),
                 static_cast<std::size_t>(track.length())),
        extra);
    if (repeat.finished()) break;
    for (int k = 0; k < kSubsteps; ++k)
      sim.advance(f.command.v, f.command.omega, kFrameDt / kSubsteps);
  }
  progress.update(static_cast<std::size_t>(track.length() + 0.5), "end");
  finishRepeat(repeat, samples, stages, o, result);
  result.summary.wall_s = secondsSince(start);
  return result;
}

}  // namespace vtr::cli
