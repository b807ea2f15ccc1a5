#pragma once
// Tuning of the repeat's experiences (experience_recorder.hpp, experience_selector.hpp):
// what a repeat pass stores of what it saw, and how many stored experiences it localizes
// against besides the teach.
#include <optional>
#include <string>

namespace vtr::navigation {

struct ExperienceConfig {
  /// Store this pass's experience of each submap it drove through (needs a writable map).
  bool record = true;
  /// Stored experiences matched per frame besides the teach's landmarks (0 = teach only).
  int select = 4;
  /// Stored repeat experiences kept per submap; the least useful is dropped beyond it.
  int max_per_submap = 8;
  /// Frames run on VO alone are kept up to this far past the last localized frame ...
  double dead_reckon_limit_m = 8.0;
  /// ... and only when the next localization corrects the VO pose by at most this.
  double max_reacquire_correction_m = 0.10;
  /// A submap's experience is stored only when at least this share of its frames had a
  /// localized (or checked dead-reckoned) pose, and it has at least min_landmarks.
  double min_usable_fraction = 0.5;
  int min_landmarks = 100;
  int max_landmarks = 1600;  ///< most observed kept
  int min_track_frames = 2;  ///< landmarks seen in fewer frames are not stored
  /// Selection is redone every this many frames (and on entering a submap, and after a
  /// frame that did not localize).
  int reselect_frames = 10;
  /// A frame feature votes for an experience holding a descriptor within this Hamming
  /// distance; up to vote_features features of the frame vote.
  int vote_distance = 40;
  int vote_features = 100;
  /// Weight of recent success (share of inliers along this pass) against the vote share.
  double success_weight = 1.0;
};

/// Describes the first bad value, or nothing.
std::optional<std::string> validationError(const ExperienceConfig& config);

}  // namespace vtr::navigation
