#pragma once
// The teach pass (design.md sections 1 and 3): per frame, the caller's stereo
// front end and visual odometry hand over a StereoFrame and its FrameEstimate;
// the pipeline feeds the SubmapBuilder and writes each submap to the route's
// MapStore the moment it is finished, so only the submap being built is in
// memory and a killed teach keeps every finished submap. finish() flushes the
// last partial submap, marks the store complete and sums up the run.
//
//   TrackedFrame (StereoFrame + FrameEstimate) ──> SubmapBuilder ──> finished Submap ──> MapStore
//
// abandon() ends a teach without completing it: discarded, the store file is removed; kept,
// it stays as a killed teach leaves it (state "teaching", every finished submap, no partial
// one). With `replace` of an existing route the new one is built beside it and swapped in
// by finish() only: a teach that fails, is cancelled or killed leaves the old route intact.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "vtr/map/map_store.hpp"
#include "vtr/map/submap_builder.hpp"
#include "vtr/navigation/front_end.hpp"
#include "vtr/navigation/stage_stats.hpp"
#include "vtr/odometry/frame_estimate.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::navigation {

struct TeachConfig {
  map::SubmapBuilderConfig builder;
};

struct StageSummary {
  std::string name;
  std::size_t frames = 0;
  double mean_ms = 0.0;
  double median_ms = 0.0;
  double p95_ms = 0.0;
  double max_ms = 0.0;
};

struct TeachSummary {
  std::filesystem::path store;
  std::size_t frames = 0;
  double length_m = 0.0;  ///< vehicle path length from odometry
  std::size_t submaps = 0;
  std::size_t landmarks = 0;        ///< summed over submaps (overlap counts twice)
  std::size_t fallback_planes = 0;  ///< submaps whose plane fell back to the vehicle poses
  std::int64_t bytes = 0;           ///< store file size
  double mb_per_km = 0.0;
  std::vector<StageSummary> stages;  ///< caller stages first, then "submap builder", "map store"
  /// Frames the pass never saw (skipped for sensor faults by the runtime), and in words.
  std::size_t skipped_frames = 0;
  std::string skipped;
  /// Empty when the map is one file; else why it is not (map::MapStore::checkpointProblem).
  std::string store_note;
};

/// The summary as a few human-readable lines.
std::string formatTeachSummary(const TeachSummary& summary);

class TeachPipeline {
 public:
  /// Creates the route's store (refused if it exists, unless `replace`). The
  /// metadata's T_v_c is the camera mount; an empty metadata.config is filled
  /// with the builder config as JSON.
  TeachPipeline(const std::filesystem::path& store_file, map::MapMetadata metadata,
                const TeachConfig& config = {}, bool replace = false);

  /// Feeds one frame; returns the id of the submap written during it, if any.
  std::optional<map::SubmapId> process(const vision::StereoFrame& frame,
                                       const odometry::FrameEstimate& estimate);
  /// The same from the front end, whose extract and odometry times join the summary.
  std::optional<map::SubmapId> process(const TrackedFrame& tracked);

  /// Adds a stage timed by the caller (e.g. "extract", "odometry") to the summary.
  void recordStage(const std::string& name, double ms);

  /// Flushes the last submap, marks the store complete and returns the summary. A teach
  /// that made no submap (too short) is abandoned, its store removed, and throws
  /// std::runtime_error saying so.
  TeachSummary finish();
  /// Ends the teach without completing the route: discard removes the store file, otherwise
  /// it keeps the finished submaps in state "teaching". A replacement (`replace` of an
  /// existing route, built beside it) is removed either way and the route stays as it was.
  /// No process() or finish() after it; a second abandon() does nothing.
  void abandon(bool discard);
  /// Replacing an existing route (map::MapStore::create): finish() swaps the new one in.
  bool replacing() const { return replacing_; }

  std::size_t submapsWritten() const { return summary_.submaps; }
  std::size_t frames() const { return summary_.frames; }
  const std::filesystem::path& file() const { return summary_.store; }
  double lengthM() const { return summary_.length_m; }

 private:
  void write(const map::Submap& submap);

  map::MapStore store_;
  map::SubmapBuilder builder_;
  geometry::Transform T_c_v_;
  std::optional<geometry::Vec3> last_r_o_v_;
  TeachSummary summary_;
  std::vector<std::string> caller_stage_order_;
  std::map<std::string, StageStats> stages_;
  bool replacing_ = false;
  bool finished_ = false;
  bool abandoned_ = false;
};

}  // namespace vtr::navigation
