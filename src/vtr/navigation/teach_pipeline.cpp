#include "vtr/navigation/teach_pipeline.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>

namespace vtr::navigation {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

map::MapMetadata withConfig(map::MapMetadata metadata, const TeachConfig& config) {
  if (metadata.config.empty()) metadata.config = map::toJson(config.builder);
  return metadata;
}

constexpr const char* kBuilderStage = "submap builder";
constexpr const char* kStoreStage = "map store";

}  // namespace

TeachPipeline::TeachPipeline(const std::filesystem::path& store_file, map::MapMetadata metadata,
                             const TeachConfig& config, bool replace)
    : store_(map::MapStore::create(store_file, withConfig(std::move(metadata), config), replace)),
      builder_(store_.metadata().T_v_c.inverse(), config.builder),
      T_c_v_(store_.metadata().T_v_c.inverse()),
      replacing_(store_.replaces().has_value()) {
  summary_.store = store_file;
}

void TeachPipeline::recordStage(const std::string& name, double ms) {
  if (!stages_.contains(name)) caller_stage_order_.push_back(name);
  stages_[name].add(ms);
}

void TeachPipeline::write(const map::Submap& submap) {
  store_.writeSubmap(submap);
  ++summary_.submaps;
  summary_.landmarks += submap.landmarkCount();
  if (submap.plane.method != map::PlaneMethod::kWeightedLandmarks) ++summary_.fallback_planes;
}

std::optional<map::SubmapId> TeachPipeline::process(const vision::StereoFrame& frame,
                                                    const odometry::FrameEstimate& estimate) {
  if (finished_) throw std::logic_error("TeachPipeline::process after finish()");
  const auto start = Clock::now();
  std::optional<map::Submap> submap = builder_.add(frame, estimate);
  const double build_ms = msSince(start);
  stages_[kBuilderStage].add(build_ms);
  const geometry::Vec3 r_o_v = (estimate.T_o_c * T_c_v_).translation();
  if (last_r_o_v_) summary_.length_m += (r_o_v - *last_r_o_v_).norm();
  last_r_o_v_ = r_o_v;
  ++summary_.frames;
  const auto store_start = Clock::now();
  std::optional<map::SubmapId> written;
  if (submap) {
    write(*submap);
    written = submap->id;
  }
  stages_[kStoreStage].add(msSince(store_start));
  return written;
}

std::optional<map::SubmapId> TeachPipeline::process(const TrackedFrame& tracked) {
  recordStage("extract", tracked.extract_ms);
  recordStage("odometry", tracked.odometry_ms);
  return process(tracked.frame, tracked.estimate);
}

void TeachPipeline::abandon(bool discard) {
  if (abandoned_) return;
  if (finished_) throw std::logic_error("TeachPipeline::abandon after finish()");
  finished_ = abandoned_ = true;
  // An unfinished replacement is never kept: the route it was to replace stays as it was.
  if (!discard && !replacing()) return;
  const std::filesystem::path written = store_.file();
  { const map::MapStore closed = std::move(store_); }
  for (const char* suffix : {"", "-wal", "-shm"})
    std::filesystem::remove(written.string() + suffix);
}

TeachSummary TeachPipeline::finish() {
  if (finished_) return summary_;
  if (std::optional<map::Submap> last = builder_.flush()) write(*last);
  if (summary_.submaps == 0) {  // nothing to repeat: no empty route is left behind
    char what[160];
    std::snprintf(what, sizeof what, "%zu frame%s, %.1f m", summary_.frames,
                  summary_.frames == 1 ? "" : "s", summary_.length_m);
    abandon(true);
    throw std::runtime_error("the teach made no submap from its " + std::string(what) +
                             ": too short a route to repeat; nothing was saved");
  }
  store_.finish();
  finished_ = true;
  summary_.store_note = store_.checkpointProblem();
  summary_.bytes = store_.fileBytes();
  summary_.mb_per_km = summary_.length_m > 0 ? (static_cast<double>(summary_.bytes) / 1e6) /
                                                   (summary_.length_m / 1000.0)
                                             : 0.0;
  std::vector<std::string> order = caller_stage_order_;
  order.push_back(kBuilderStage);
  order.push_back(kStoreStage);
  for (const std::string& name : order) {
    const StageStats& s = stages_[name];
    summary_.stages.push_back(
        {name, s.count(), s.meanMs(), s.quantileMs(0.5), s.quantileMs(0.95), s.maxMs()});
  }
  return summary_;
}

std::string formatTeachSummary(const TeachSummary& s) {
  char line[256];
  std::string out;
  const std::string skipped =
      s.skipped_frames ? " (+" + std::to_string(s.skipped_frames) + " skipped)" : std::string();
  std::snprintf(line, sizeof(line),
                "teach: %zu frames%s, %.1f m, %zu submaps (one per %.2f m), %zu landmarks stored\n",
                s.frames, skipped.c_str(), s.length_m, s.submaps,
                s.submaps ? s.length_m / static_cast<double>(s.submaps) : 0.0, s.landmarks);
  out += line;
  if (!s.skipped.empty())
    out += "sensor faults: " + s.skipped + ": " + std::to_string(s.frames) + " of " +
           std::to_string(s.frames + s.skipped_frames) + " frames taught\n";
  std::snprintf(line, sizeof(line),
                "map: %s, %.2f MB, %.1f MB/km, %zu planes from the vehicle-pose fallback\n",
                s.store.c_str(), static_cast<double>(s.bytes) / 1e6, s.mb_per_km,
                s.fallback_planes);
  out += line;
  out += "ms per frame      mean   median      p95      max\n";
  for (const StageSummary& st : s.stages) {
    std::snprintf(line, sizeof(line), "  %-14s %7.2f  %7.2f  %7.2f  %7.2f\n", st.name.c_str(),
                  st.mean_ms, st.median_ms, st.p95_ms, st.max_ms);
    out += line;
  }
  if (!s.store_note.empty())
    out += "warning: the route is complete, but " + s.store.string() +
           " could not be made a single file (" + s.store_note + "): until `vtr map checkpoint " +
           s.store.string() + "` succeeds (free some space first), the route is " +
           s.store.string() + " and " + s.store.string() +
           "-wal together; copy it with `vtr map copy`, never the .vtrmap alone\n";
  return out;
}

}  // namespace vtr::navigation
