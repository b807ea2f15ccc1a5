// The simulator gate (style.md "the simulator is a gate"): teach the first metres of
// paper-route in the simulator, repeat them closed loop through the rendered images from a
// 0.3 m / 5 deg offset start, all through the runtime, and fail if the repeat stops early or
// its ground-truth lateral error passes a bound. Two more runs cross the first gravel hill
// with the gravel re-laid where the rover drove. With the grid's sparse cells filled
// (the default), the walls and far texture keep it localized; without the fill,
// localization drops out there and VO alone must carry the rover through to
// relocalization, as in the paper.
#include "vtr/passes/sim_passes.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <iostream>

#include "vtr/sim/world_file.hpp"

namespace vtr::passes {
namespace {

namespace fs = std::filesystem;
constexpr double kTeachLength = 12.0;
constexpr double kGravelTeachLength = 22.0;  // over the first hill (gravel from x = 8 m)

/// Counts frames that ended with a handoff due but not done (the next submap late).
class LateHandoffs final : public runtime::Observer {
 public:
  void onSnapshot(const runtime::SnapshotPtr& s) override {
    if (s->frame && s->repeat && s->repeat->state == navigation::RouteState::kHandoffDue) ++late;
  }
  std::size_t late = 0;
};

struct ClosedLoopRun {
  observers::RepeatResult result;
  double max_after_3m = 0.0;
  std::size_t late_handoffs = 0;
};

ClosedLoopRun teachAndRepeat(double length, const std::string& changes, bool fill = true) {
  const fs::path map =
      fs::temp_directory_path() / ("vtr_closed_loop_" + std::to_string(::getpid()) + ".vtrmap");
  const sim::WorldSpec world = sim::loadWorld("paper-route");
  SimTeachOptions teach;
  teach.max_length_m = length;
  teach.progress = false;
  if (!fill) teach.config.front_end.extractor.grid.fill_per_cell = 0;
  const SimTeachResult taught = teachInSim(world, map, teach);
  EXPECT_NEAR(taught.summary.length_m, length, 1.0);
  SimRepeatOptions repeat;
  repeat.map = map;
  repeat.changes = changes;
  repeat.seed = 5;
  repeat.progress = false;
  repeat.config.front_end = teach.config.front_end;
  auto late = std::make_shared<LateHandoffs>();
  ClosedLoopRun run;
  run.result = repeatInSim(world, taught.gt, repeat, {late});
  fs::remove(map);
  run.late_handoffs = late->late;
  const eval::PassTrack& t = run.result.track;
  for (std::size_t i = 0; i < t.lateral.size(); ++i)
    if (t.distance[i] > 3.0) run.max_after_3m = std::max(run.max_after_3m, std::abs(t.lateral[i]));
  return run;
}

TEST(SimPasses, RepeatsTheFirstMetresOfPaperRouteFromAnOffsetStart) {
  const ClosedLoopRun run = teachAndRepeat(kTeachLength, "none");
  const eval::RepeatSummary& s = run.result.summary;
  EXPECT_TRUE(s.completed) << s.outcome;
  EXPECT_GT(s.distance_m, kTeachLength - 1.5);
  EXPECT_LT(s.lateral.rms, 0.12) << "lateral RMS incl. the 0.3 m start offset";
  EXPECT_LT(run.max_after_3m, 0.10) << "after converging from the offset start";
  EXPECT_GT(s.localized_percent, 95.0);
  EXPECT_GE(s.handoffs, 2u);
  EXPECT_EQ(run.late_handoffs, 0u);
  EXPECT_EQ(s.handoff_waits, 0u);
}

TEST(SimPasses, StaysLocalizedOnReLaidGravelByTheFilledCells) {
  const ClosedLoopRun run = teachAndRepeat(kGravelTeachLength, "gravel");
  const eval::RepeatSummary& s = run.result.summary;
  std::cout << "gravel, filled cells: localized " << s.localized_percent << " %, longest dropout "
            << s.longest_dropout_m << " m, lateral RMS " << s.lateral.rms << " m, max after 3 m "
            << run.max_after_3m << " m\n";
  EXPECT_TRUE(s.completed) << s.outcome;
  EXPECT_GT(s.distance_m, kGravelTeachLength - 1.5);
  EXPECT_GT(s.localized_percent, 98.0);  // 100 % measured; without the fill 86.9 %
  EXPECT_LT(s.longest_dropout_m, 0.5);
  EXPECT_LT(s.lateral.rms, 0.12);
  EXPECT_LT(run.max_after_3m, 0.10);
  EXPECT_EQ(run.late_handoffs, 0u);
}

TEST(SimPasses, CarriesThroughReLaidGravelOnVisualOdometry) {
  const ClosedLoopRun run = teachAndRepeat(kGravelTeachLength, "gravel", false);
  const eval::RepeatSummary& s = run.result.summary;
  std::cout << "gravel: localized " << s.localized_percent << " %, longest dropout "
            << s.longest_dropout_m << " m, lateral RMS " << s.lateral.rms << " m, max after 3 m "
            << run.max_after_3m << " m\n";
  EXPECT_TRUE(s.completed) << s.outcome;
  EXPECT_GT(s.distance_m, kGravelTeachLength - 1.5);
  EXPECT_GT(s.longest_dropout_m, 1.0) << "the re-laid gravel should defeat localization";
  EXPECT_LT(s.localized_percent, 97.0);
  EXPECT_GT(s.localized_percent, 50.0);
  EXPECT_LT(s.lateral.rms, 0.12);
  EXPECT_LT(run.max_after_3m, 0.15) << "VO alone over the dropout";
  EXPECT_EQ(run.late_handoffs, 0u);
}

}  // namespace
}  // namespace vtr::passes
