#pragma once
// A repeat pass in the map store (issue 12): begun at the start, each submap's experience
// written (one transaction) once the vehicle has left it, the experiences' uses counted,
// and the pass finished when the route completes or aborted with the reason when it stops
// (or the pipeline goes first). Only when config.experiences.record is set and the store
// is writable; a failed write is reported in the ExperienceReport and the pass carries on.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vtr/control/path_tracker.hpp"
#include "vtr/localization/submap_localizer.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/navigation/experience_recorder.hpp"
#include "vtr/navigation/front_end.hpp"
#include "vtr/navigation/repeat_types.hpp"

namespace vtr::navigation {

class PassRecorder {
 public:
  PassRecorder(std::shared_ptr<map::MapStore> store, const ExperienceConfig& config);

  /// Label and appearance changes stored with the pass (before begin()).
  void describe(std::string label, std::string changes);
  /// Begins the pass in the store (when recording).
  void begin(control::Direction direction);
  /// One frame after the start: counts its distance and keeps what it saw. T_m_c: the
  /// estimate in `submap`'s frame.
  void record(const TrackedFrame& frame, const localization::LocalizationResult& result,
              const geometry::Transform& T_m_c, double distance_step, map::SubmapId submap,
              std::int64_t index);
  /// Stores the experiences finished by a handoff (their submap left).
  void storeFinished();
  /// Counts experience uses (ExperienceSelector::takeUses).
  void storeUses(const std::vector<map::ExperienceUse>& uses);
  /// Closes the pass: finished when `complete`, else aborted with `why`. Once; later calls
  /// do nothing.
  void close(const std::string& why, bool complete, const std::vector<map::ExperienceUse>& uses);
  bool open() const { return pass_.has_value(); }
  const ExperienceReport& report() const { return report_; }

 private:
  void store(std::vector<map::SubmapExperience> experiences);

  std::shared_ptr<map::MapStore> store_;
  ExperienceConfig config_;
  std::optional<ExperienceRecorder> recorder_;
  std::optional<map::PassId> pass_;
  std::string label_, changes_;
  ExperienceReport report_;
  double localized_m_ = 0.0;
};

}  // namespace vtr::navigation
