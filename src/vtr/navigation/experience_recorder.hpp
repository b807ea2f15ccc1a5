#pragma once
// What a repeat pass stores of what it saw (map/experience.hpp): per teach submap it drove
// through, the landmarks it tracked there, expressed in that submap's frame m through the
// pass's poses T_m_c, with their latest descriptor and observation count.
//
// Only geometry that is known to be good is kept:
//   * frames localized against the map;
//   * frames on VO alone after a localized one, up to dead_reckon_limit_m past it, held
//     back until the next localization and kept only if that localization corrected the VO
//     pose by at most max_reacquire_correction_m (a dropout that ends badly, or never,
//     contributes nothing);
//   * nothing before the pass first localized.
// A submap's experience is finished once the vehicle has left it and no held-back frames
// refer to it; it is returned only when enough of its frames were usable and it has enough
// landmarks (ExperienceConfig), otherwise counted as skipped with the reason.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "vtr/geometry/se3.hpp"
#include "vtr/map/experience.hpp"
#include "vtr/navigation/experience_config.hpp"
#include "vtr/odometry/track_id.hpp"
#include "vtr/vision/stereo_frame.hpp"

namespace vtr::navigation {

/// One repeat frame as the recorder sees it.
struct ExperienceFrame {
  map::SubmapId submap;  ///< the submap T_m_c is expressed in
  std::int64_t index = 0;
  const vision::StereoFrame* frame = nullptr;
  const std::vector<odometry::TrackId>* track_ids = nullptr;  ///< one per feature
  geometry::Transform T_m_c = geometry::Transform::Identity();
  bool localized = false;
  /// When localized: the correction of the VO prior, |r| of T_m_c_prior^-1 T_m_c (m).
  double correction_m = 0.0;
  double distance_step = 0.0;  ///< m driven since the previous frame
};

struct ExperienceRecorderStats {
  std::size_t frames_kept = 0;       ///< localized or checked dead-reckoned
  std::size_t frames_dropped = 0;    ///< dead-reckoned and not confirmed
  std::size_t experiences = 0;       ///< returned for storing
  std::vector<std::string> skipped;  ///< "submap 4: 12 % of frames usable (need 50 %)"
};

class ExperienceRecorder {
 public:
  /// descriptor_bytes: width of the frames' descriptors. Throws std::invalid_argument for a
  /// bad config.
  ExperienceRecorder(const ExperienceConfig& config, int descriptor_bytes);

  /// Adds one frame. Throws std::invalid_argument when its features, descriptors and track
  /// ids do not fit together.
  void add(const ExperienceFrame& frame);
  /// The experiences that are finished (their submap left, nothing held back), in the order
  /// the submaps were entered. pass is left unset for the caller.
  std::vector<map::SubmapExperience> takeFinished();
  /// Ends the pass: held-back frames are dropped and every open submap is finished.
  std::vector<map::SubmapExperience> flush();

  const ExperienceRecorderStats& stats() const { return stats_; }

 private:
  struct Track {
    geometry::Vec3 sum_p_m = geometry::Vec3::Zero();
    std::uint32_t count = 0;
    std::size_t descriptor = 0;  ///< offset in Open::descriptors
  };
  struct Open {
    map::SubmapId id;
    std::unordered_map<odometry::TrackId, Track> tracks;
    std::vector<std::uint8_t> descriptors;
    std::int64_t first_frame = 0;
    std::int64_t frames = 0, localized = 0, usable = 0;
    bool left = false;  ///< the vehicle has moved on to another submap
  };
  struct Held {
    map::SubmapId submap;
    std::vector<std::pair<odometry::TrackId, geometry::Vec3>> points;  ///< in m
    std::vector<std::uint8_t> descriptors;
  };
  void enter(map::SubmapId submap);
  Open& openFor(const ExperienceFrame& frame);
  void commit(map::SubmapId submap,
              const std::vector<std::pair<odometry::TrackId, geometry::Vec3>>& points,
              const std::uint8_t* descriptors);
  Held observe(const ExperienceFrame& frame) const;
  std::optional<map::SubmapExperience> finish(Open& open);
  void resolveHeld(bool keep);

  ExperienceConfig config_;
  int bytes_;
  std::vector<Open> open_;  ///< in the order entered
  std::vector<Held> held_;
  std::vector<map::SubmapId> finished_;
  std::optional<map::SubmapId> current_;
  bool ever_localized_ = false;
  double unlocalized_m_ = 0.0;
  ExperienceRecorderStats stats_;
};

}  // namespace vtr::navigation
