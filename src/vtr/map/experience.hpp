#pragma once
// Passes and experiences of a route (map format version 2, docs/map-format.md).
//
// A *pass* is one drive along the route: the teach pass (always pass 1, its landmarks are
// the submaps' own) or a repeat pass. An *experience* is what one repeat pass saw in one
// teach submap: the landmarks it tracked there, expressed in that submap's frame m through
// the pass's localized poses, with their descriptors and observation counts. Experiences
// are tied to the teach submaps: the reference path, ground plane, projection frame and
// edges stay the teach's. The teach's own landmarks (the submaps table) count as the teach
// experience, which is never stored here and never dropped.
//
// Usefulness: a localizer that selects an experience for a frame and finds inliers in it
// records that (MapStore::recordUse); when a submap holds more than
// ExperienceStoreConfig::max_per_submap experiences, appending one more drops the least
// useful other one (leastUseful() below).
#include <Eigen/Core>
#include <cstdint>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vtr/core/strong_id.hpp"
#include "vtr/map/submap_id.hpp"

namespace vtr::map {

struct PassIdTag {};
/// A pass of the route, assigned in order from 1 (the teach pass); never reused.
using PassId = StrongId<PassIdTag, std::int64_t>;

inline constexpr PassId kTeachPass{1};

enum class PassKind { kTeach, kRepeat };
enum class PassState { kRunning, kFinished, kAborted };
enum class PassDirection { kForward, kReverse };

/// A pass row. beginPass() fills id, started_utc (if empty) and state.
struct PassInfo {
  PassId id;
  PassKind kind = PassKind::kRepeat;
  std::string label;        ///< free text ("repeat 3", "dusk"); may be empty
  std::string started_utc;  ///< ISO 8601 UTC
  std::string finished_utc;
  std::string changes;  ///< appearance changes as text ("gravel,lighting"; empty: none known)
  PassDirection direction = PassDirection::kForward;
  double length_m = 0.0;            ///< driven, set by finishPass (teach: along the reference)
  double localized_fraction = 0.0;  ///< of the length, [0, 1]; the teach pass has 1
  PassState state = PassState::kRunning;
  std::string note;  ///< why the pass was aborted
};

/// What finishPass() records about a pass.
struct PassSummary {
  double length_m = 0.0;
  double localized_fraction = 0.0;  ///< [0, 1]
};

/// Usefulness bookkeeping of a stored experience (MapStore::recordUse).
struct ExperienceUsage {
  std::int64_t times_selected = 0;     ///< times a localizer chose it
  std::int64_t times_contributed = 0;  ///< of those, times it gave inliers
  std::string last_used_utc;           ///< empty: never selected
};

/// What one repeat pass saw in one teach submap.
struct SubmapExperience {
  PassId pass;
  SubmapId submap;
  std::string created_utc;                  ///< filled by appendExperience if empty
  Eigen::Matrix3Xf landmarks_m;             ///< 3 x N positions in the teach submap's frame m
  cv::Mat descriptors;                      ///< N x D, CV_8U, D = the store's descriptor_bytes
  std::vector<std::uint16_t> observations;  ///< frames each landmark was seen in (saturates)
  std::int64_t first_frame = 0;             ///< the pass's first frame index in the submap
  std::int64_t frame_count = 0;             ///< the pass's frames inside the submap
  double localized_fraction = 0.0;          ///< of those frames, localized, [0, 1]
  ExperienceUsage usage;                    ///< read back by the store; ignored when appending

  std::size_t landmarkCount() const { return static_cast<std::size_t>(landmarks_m.cols()); }
};

/// An experience's row without its landmarks, for selection and listings (cheap).
struct ExperienceInfo {
  PassId pass;
  SubmapId submap;
  std::string created_utc;
  std::int64_t landmark_count = 0;
  std::int64_t first_frame = 0;
  std::int64_t frame_count = 0;
  double localized_fraction = 0.0;
  ExperienceUsage usage;
  std::int64_t bytes = 0;  ///< sum of the row's BLOB sizes
};

/// One use of an experience by a localizer, for MapStore::recordUse.
struct ExperienceUse {
  SubmapId submap;
  PassId pass;
  bool contributed = false;  ///< it gave inliers to the pose
};

struct ExperienceStoreConfig {
  /// Repeat experiences kept per submap (the teach experience is extra); at least 1.
  int max_per_submap = 8;
};

/// "" when `config` is valid, otherwise "KEY PROBLEM".
std::string validationError(const ExperienceStoreConfig& config);

/// The usefulness score the cap drops by: (contributed + 1) / (selected + 2), so an
/// experience never selected scores 1/2, one that always gave inliers tends to 1 and one
/// that was selected and never helped tends to 0.
double usefulness(const ExperienceUsage& usage);

/// Of `candidates`, the one to drop: the lowest usefulness(), ties to the oldest (lowest
/// pass id). Never the teach pass. nullopt when there is none.
std::optional<PassId> leastUseful(const std::vector<ExperienceInfo>& candidates);

const char* toString(PassKind kind);
const char* toString(PassState state);
const char* toString(PassDirection direction);
/// Parse the strings toString() writes; nullopt for anything else.
std::optional<PassKind> parsePassKind(const std::string& text);
std::optional<PassState> parsePassState(const std::string& text);
std::optional<PassDirection> parsePassDirection(const std::string& text);

}  // namespace vtr::map
