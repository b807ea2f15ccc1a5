#pragma once
// vtr demo --long: the paper's scale claim closed loop (issue 24). After the teach of a
// multi-kilometre route (generated:2000 by default; cmd_demo.cpp teaches it, sampled by an
// observers::ProfileObserver), one plain repeat sampled the same way, then the report with
// what a long run shows (long_run_figures.hpp): the teach's chained submaps against ground
// truth (Fig. 6), resident memory, cost, submaps and handoff waits against distance. Prints
// the figures the issue bounds and the wall time.
#include <filesystem>
#include <string>

#include "vtr/eval/pass_profile.hpp"
#include "vtr/passes/sim_passes.hpp"
#include "vtr/runtime/runtime_config.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::cli {

struct LongDemoOptions {
  std::string world_name;
  double rate = 5.0;  ///< frames per second of the repeat (the teach was taught at its own)
  double start_lateral = 0.3, start_heading_deg = 5.0;
  double profile_every_m = 10.0;  ///< distance between memory samples
  double wall_start_s = 0.0;      ///< wall seconds already spent (the teach), for the total
};

/// Runs the repeat and writes the report into `out` (teach.vtrmap there). Throws
/// std::runtime_error after writing the report when the repeat did not complete.
void runLongDemo(const sim::WorldSpec& world, const passes::SimTeachResult& teach,
                 const eval::PassProfile& teach_profile, const std::filesystem::path& out,
                 const runtime::Config& config, const LongDemoOptions& options);

/// The sample of `profile` nearest `distance_m` (a default sample when it has none).
eval::ProfileSample sampleNear(const eval::PassProfile& profile, double distance_m);

}  // namespace vtr::cli
