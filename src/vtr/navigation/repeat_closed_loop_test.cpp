// The simulator gate (style.md "the simulator is a gate"): teach the first metres of
// paper-route in the simulator, repeat them closed loop through the rendered images
// from a 0.3 m / 5 deg offset start, and fail if the repeat stops early or its
// ground-truth lateral error passes a bound.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <numbers>

#include "vtr/geometry/rotations.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/navigation/teach_pipeline.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/teach_pilot.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::navigation {
namespace {

namespace fs = std::filesystem;
constexpr double kFrameDt = 0.1;
constexpr int kSubsteps = 5;
constexpr double kTeachLength = 12.0;

/// Teaches the first kTeachLength metres; returns the true vehicle track (x, y).
std::vector<Eigen::Vector2d> teach(const fs::path& store) {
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
      done = c.done || pilot.progress() >= kTeachLength;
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

TEST(RepeatClosedLoop, RepeatsTheFirstMetresOfPaperRouteFromAnOffsetStart) {
  const fs::path store =
      fs::temp_directory_path() / ("vtr_closed_loop_" + std::to_string(::getpid()) + ".vtrmap");
  const std::vector<Eigen::Vector2d> track = teach(store);
  sim::SimulatorConfig config;
  config.seed = 5;
  sim::Simulator sim(sim::loadWorld("paper-route"), config);
  sim.placeAtStart({0.0, 0.3, 5.0 * std::numbers::pi / 180.0});
  RepeatPipeline repeat(store, sim.camera().rig, control::Direction::kForward);
  double sum2 = 0, max_after_3m = 0, driven = 0;
  std::size_t frames = 0, localized = 0, late_handoffs = 0;
  Eigen::Vector2d last = track.front();
  for (std::size_t i = 0; i < 1500 && !repeat.finished(); ++i) {
    const sim::StepResult r = sim.render();
    const RepeatFrame f = repeat.processImages(r.left, r.right, r.t, kFrameDt);
    const Eigen::Vector2d p(r.T_w_v.translation().x(), r.T_w_v.translation().y());
    driven += frames ? (p - last).norm() : 0.0;
    last = p;
    const double e = lateral(track, p);
    sum2 += e * e;
    if (driven > 3.0) max_after_3m = std::max(max_after_3m, std::abs(e));
    ++frames;
    localized += f.localized;
    late_handoffs += f.state == RouteState::kHandoffDue;  // a due handoff not done this frame
    for (int k = 0; k < kSubsteps; ++k)
      sim.advance(f.command.v, f.command.omega, kFrameDt / kSubsteps);
  }
  fs::remove(store);
  EXPECT_EQ(repeat.status().state, RouteState::kComplete) << repeat.status().message;
  EXPECT_GT(driven, kTeachLength - 1.5);
  const double rms = std::sqrt(sum2 / double(frames));
  EXPECT_LT(rms, 0.12) << "lateral RMS incl. the 0.3 m start offset";
  EXPECT_LT(max_after_3m, 0.10) << "after converging from the offset start";
  EXPECT_GT(double(localized) / double(frames), 0.95);
  EXPECT_GE(repeat.handoffs(), 2u);
  EXPECT_EQ(late_handoffs, 0u);
}

}  // namespace
}  // namespace vtr::navigation
