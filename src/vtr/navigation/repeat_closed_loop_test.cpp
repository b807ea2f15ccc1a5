// The simulator gate (style.md "the simulator is a gate"): teach the first metres of
// paper-route in the simulator, repeat them closed loop through the rendered images
// from a 0.3 m / 5 deg offset start, and fail if the repeat stops early or its
// ground-truth lateral error passes a bound. A second run crosses the first gravel hill
// with the gravel re-laid where the rover drove: localization drops out there and VO
// alone must carry the rover through to relocalization, as in the paper.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "vtr/geometry/rotations.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/navigation/teach_pipeline.hpp"
#include "vtr/sim/appearance.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/teach_pilot.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::navigation {
namespace {

namespace fs = std::filesystem;
constexpr double kFrameDt = 0.1;
constexpr int kSubsteps = 5;
constexpr double kTeachLength = 12.0;
constexpr double kGravelTeachLength = 22.0;  // over the first hill (gravel from x = 8 m)

/// Teaches the first `length` metres; returns the true vehicle track (x, y).
std::vector<Eigen::Vector2d> teach(const fs::path& store, double length) {
  sim::Simulator sim(sim::loadWorld("paper-route"));
  sim::TeachPilot pilot(sim.route());
  map::MapMetadata m;
  m.rig = sim.camera().rig;
  m.T_v_c = sim.camera().T_v_c;
  TeachPipeline pipeline(store, m, {}, true);
  vision::StereoExtractor extractor(m.rig);
  odometry::VisualOdometry vo(m.rig);
  std::vector<Eigen::Vector2d> track;
  for (bool done = false; !done;) {
    const sim::StepResult r = sim.render();
    const vision::StereoFrame frame = extractor.extract(r.left, r.right, r.t);
    pipeline.process(frame, vo.process(frame));
    track.emplace_back(r.T_w_v.translation().x(), r.T_w_v.translation().y());
    for (int k = 0; k < kSubsteps && !done; ++k) {
      const sim::PilotCommand c = pilot.command(sim.state(), kFrameDt / kSubsteps);
      done = c.done || pilot.progress() >= length;
      sim.advance(c.v, c.omega, kFrameDt / kSubsteps);
    }
  }
  pipeline.finish();
  return track;
}

/// Signed distance from p to the polyline (+ left).
double lateral(const std::vector<Eigen::Vector2d>& track, const Eigen::Vector2d& p) {
  double best = 1e9, sign = 1;
  for (std::size_t i = 0; i + 1 < track.size(); ++i) {
    const Eigen::Vector2d d = track[i + 1] - track[i];
    if (d.squaredNorm() < 1e-12) continue;
    const double t = std::clamp((p - track[i]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const double dist = (p - track[i] - t * d).norm();
    if (dist < best)
      best = dist, sign = d.x() * (p - track[i]).y() - d.y() * (p - track[i]).x() >= 0 ? 1 : -1;
  }
  return sign * best;
}

struct ClosedLoopRun {
  RouteStatus status;
  std::size_t handoffs = 0;
  double driven = 0, rms = 0, max_after_3m = 0, localized_share = 0, longest_dropout_m = 0;
  std::size_t late_handoffs = 0;
};

/// Teaches `length` m, then repeats from a 0.3 m / 5 deg offset start with `changes`.
ClosedLoopRun teachAndRepeat(double length, const std::string& changes) {
  const fs::path store =
      fs::temp_directory_path() / ("vtr_closed_loop_" + std::to_string(::getpid()) + ".vtrmap");
  const std::vector<Eigen::Vector2d> track = teach(store, length);
  sim::SimulatorConfig config;
  config.seed = 5;
  config.appearance = sim::parseChanges(changes, config.seed);
  sim::Simulator sim(sim::loadWorld("paper-route"), config);
  sim.placeAtStart({0.0, 0.3, 5.0 * std::numbers::pi / 180.0});
  RepeatPipeline repeat(store, sim.camera().rig, control::Direction::kForward);
  ClosedLoopRun run;
  double sum2 = 0, dropout = 0;
  std::size_t frames = 0, localized = 0;
  Eigen::Vector2d last = track.front();
  for (std::size_t i = 0; i < 2500 && !repeat.finished(); ++i) {
    const sim::StepResult r = sim.render();
    const RepeatFrame f = repeat.processImages(r.left, r.right, r.t, kFrameDt);
    const Eigen::Vector2d p(r.T_w_v.translation().x(), r.T_w_v.translation().y());
    const double step = frames ? (p - last).norm() : 0.0;
    run.driven += step;
    last = p;
    const double e = lateral(track, p);
    sum2 += e * e;
    if (run.driven > 3.0) run.max_after_3m = std::max(run.max_after_3m, std::abs(e));
    ++frames;
    localized += f.localized;
    dropout = f.localized ? 0.0 : dropout + step;
    run.longest_dropout_m = std::max(run.longest_dropout_m, dropout);
    run.late_handoffs += f.state == RouteState::kHandoffDue;  // a due handoff not done
    for (int k = 0; k < kSubsteps; ++k)
      sim.advance(f.command.v, f.command.omega, kFrameDt / kSubsteps);
  }
  fs::remove(store);
  run.status = repeat.status();
  run.handoffs = repeat.handoffs();
  run.rms = std::sqrt(sum2 / double(std::max<std::size_t>(frames, 1)));
  run.localized_share = double(localized) / double(std::max<std::size_t>(frames, 1));
  return run;
}

TEST(RepeatClosedLoop, RepeatsTheFirstMetresOfPaperRouteFromAnOffsetStart) {
  const ClosedLoopRun run = teachAndRepeat(kTeachLength, "none");
  EXPECT_EQ(run.status.state, RouteState::kComplete) << run.status.message;
  EXPECT_GT(run.driven, kTeachLength - 1.5);
  EXPECT_LT(run.rms, 0.12) << "lateral RMS incl. the 0.3 m start offset";
  EXPECT_LT(run.max_after_3m, 0.10) << "after converging from the offset start";
  EXPECT_GT(run.localized_share, 0.95);
  EXPECT_GE(run.handoffs, 2u);
  EXPECT_EQ(run.late_handoffs, 0u);
}

TEST(RepeatClosedLoop, CarriesThroughReLaidGravelOnVisualOdometry) {
  const ClosedLoopRun run = teachAndRepeat(kGravelTeachLength, "gravel");
  std::cout << "gravel: localized " << 100.0 * run.localized_share << " %, longest dropout "
            << run.longest_dropout_m << " m, lateral RMS " << run.rms << " m, max after 3 m "
            << run.max_after_3m << " m\n";
  EXPECT_EQ(run.status.state, RouteState::kComplete) << run.status.message;
  EXPECT_GT(run.driven, kGravelTeachLength - 1.5);
  EXPECT_GT(run.longest_dropout_m, 1.0) << "the re-laid gravel should defeat localization";
  EXPECT_LT(run.localized_share, 0.97);
  EXPECT_GT(run.localized_share, 0.5);
  EXPECT_LT(run.rms, 0.12);
  EXPECT_LT(run.max_after_3m, 0.15) << "VO alone over the dropout";
  EXPECT_EQ(run.late_handoffs, 0u);
}

}  // namespace
}  // namespace vtr::navigation
