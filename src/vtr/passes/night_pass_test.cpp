// Low light in a tight turn, closed loop through the rendered images: teach the first 26 m of
// tight-loop (a straight over grass and soil, then a hairpin of 2 m radius), repeat it with
// the exposure halved and the sensor noise up (`lowlight`) from 0.5 m / 10 degrees off the
// start, no stored experience. The repeat must start, complete and stay localized, and visual
// odometry must never report a heading it tracked more than 5 degrees from the truth (before
// the commanded motion was its prior and check, VO diverged in such a turn: issue 25).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include "vtr/passes/sim_passes.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::passes {
namespace {

namespace fs = std::filesystem;
constexpr double kTeachLength = 26.0;  // the hairpin is from 15 to 21 m

TEST(NightPass, ALowLightRepeatThroughAHairpinCompletesAndItsOdometryNeverDiverges) {
  const fs::path map =
      fs::temp_directory_path() / ("vtr_night_pass_" + std::to_string(::getpid()) + ".vtrmap");
  const sim::WorldSpec world = sim::loadWorld("tight-loop");
  SimTeachOptions teach;
  teach.max_length_m = kTeachLength;
  teach.progress = false;
  const SimTeachResult taught = teachInSim(world, map, teach);
  SimRepeatOptions repeat;
  repeat.map = map;
  repeat.changes = "lowlight";
  repeat.seed = 3;
  repeat.start_lateral = 0.5;
  repeat.start_heading_deg = 10.0;
  repeat.progress = false;
  const observers::RepeatResult r = repeatInSim(world, taught.gt, repeat);
  fs::remove(map);
  const eval::RepeatSummary& s = r.summary;
  std::cout << "lowlight through the hairpin: " << s.outcome << ", localized "
            << s.localized_percent << " %, lateral RMS " << s.lateral.rms << " m, VO predicted "
            << s.vo_predicted << " frames, lost " << s.vo_lost << ", tracked heading error max "
            << s.max_tracked_heading_error_deg << " deg\n";
  EXPECT_TRUE(s.completed) << s.outcome;
  EXPECT_GT(s.distance_m, kTeachLength - 1.5);
  EXPECT_GT(s.localized_percent, 95.0);
  EXPECT_LT(s.max_tracked_heading_error_deg, 5.0);
  EXPECT_EQ(s.vo_lost, 0u);
  EXPECT_LT(s.lateral.rms, 0.25) << "incl. the 0.5 m start offset";
  double max_after_5m = 0.0;  // once converged from the offset start
  for (std::size_t i = 0; i < r.track.lateral.size(); ++i)
    if (r.track.distance[i] > 5.0)
      max_after_5m = std::max(max_after_5m, std::abs(r.track.lateral[i]));
  std::cout << "lateral error after 5 m: max " << max_after_5m << " m\n";
  EXPECT_LT(max_after_5m, 0.20);
}

}  // namespace
}  // namespace vtr::passes
