#pragma once
// Teach and repeat passes in the simulator, shared by `vtr repeat --sim` and `vtr demo`:
// the teach pilot drives and TeachPipeline writes the map; the repeat closes the loop
// through the rendered images, RepeatPipeline and the rover, and measures the errors in
// ground truth against the teach pass's true track.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "vtr/eval/pass_track.hpp"
#include "vtr/eval/repeat_metrics.hpp"
#include "vtr/io/trajectory_io.hpp"
#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/navigation/teach_pipeline.hpp"
#include "vtr/sim/world.hpp"

namespace vtr::cli {

struct SimTeachResult {
  navigation::TeachSummary summary;
  std::vector<io::StampedPose> gt;  ///< T_w_v per frame
  eval::PassTrack track;
  double wall_s = 0.0;
};

struct SimRepeatOptions {
  std::string name = "repeat";
  std::filesystem::path map;
  std::string changes = "none";
  std::uint64_t seed = 2;
  bool reverse = false;
  double start_lateral = 0.3;
  double start_heading_deg = 5.0;
  std::filesystem::path log_csv;    ///< per-frame log, empty: none
  navigation::RepeatConfig config;  ///< pipeline configuration (localizer, tracker, limits)
};

struct SimRepeatResult {
  eval::RepeatSummary summary;
  eval::PassTrack track;
  std::vector<io::StampedPose> gt;
};

/// Teaches `world` into a new map store (replacing it). max_length_m > 0 cuts the route short.
SimTeachResult teachInSim(const sim::WorldSpec& world, const std::filesystem::path& map,
                          double max_length_m, const std::string& label);

/// Repeats `options.map` closed loop in `world` against the teach ground-truth track.
/// Throws navigation::RepeatRefused for a bad start.
SimRepeatResult repeatInSim(const sim::WorldSpec& world,
                            const std::vector<io::StampedPose>& teach_gt,
                            const SimRepeatOptions& options);

/// The ground-truth track of a pass as a PassTrack (positions, distance, pitch, roll).
eval::PassTrack passTrack(const std::string& name, const std::vector<io::StampedPose>& gt);

}  // namespace vtr::cli
