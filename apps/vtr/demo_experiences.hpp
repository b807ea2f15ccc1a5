#pragma once
// vtr demo --experiences N: a series of N repeats whose appearance drifts (sim::driftSeries),
// run twice on copies of one teach: once storing and using experiences, once with the teach
// alone. Writes with/ and without/ reports and experiences.md / experiences.csv beside them.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "vtr/passes/sim_passes.hpp"
#include "vtr/runtime/runtime_config.hpp"
#include "vtr/sim/world_file.hpp"

namespace vtr::cli {

struct ExperienceDemoOptions {
  int passes = 8;
  std::uint64_t seed = 1;
  double start_lateral = 0.3, start_heading_deg = 5.0;
  double max_vo_distance = 15.0;
  double rate = 10.0;  ///< frames per second of the repeats
};

/// One pass of both series.
struct ExperienceDemoRow {
  int pass = 0;
  eval::RepeatSummary with, without;
  std::int64_t map_bytes = 0;   ///< the experience map after the pass
  std::size_t experiences = 0;  ///< stored in it after the pass
  std::size_t stored = 0;       ///< by this pass
};

/// Runs both series; returns the rows (also written to out). Throws std::runtime_error after
/// writing the report if any pass of the series with experiences did not complete.
std::vector<ExperienceDemoRow> runExperienceDemo(const sim::WorldSpec& world,
                                                 const std::string& world_name,
                                                 const passes::SimTeachResult& teach,
                                                 const std::filesystem::path& out,
                                                 const runtime::Config& config,
                                                 const ExperienceDemoOptions& options);

/// The comparison table as Markdown.
std::string experienceTable(const std::vector<ExperienceDemoRow>& rows);

}  // namespace vtr::cli
