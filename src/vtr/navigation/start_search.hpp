#pragma once
// The start of a repeat (issue 10). The vehicle stands still (zero command) near the start
// of the route: maybe half a metre and ten degrees off it, maybe under another light. A
// single prior (the taught start pose) with a wide search loses most matches to the ratio
// test among many neighbours, so instead of refusing after a few frames the start searches
// while it stands:
//
//   hypotheses = {the start submap, its neighbours up to `neighbours` along the route}
//              x {the taught start pose moved across by k * lateral_m and turned by
//                 l * heading_deg, |k| <= lateral_steps, |l| <= heading_steps}, nearest first
//   each matched with MapLocalizer::search() (every candidate in a moderate radius; a weak
//   RANSAC fit is re-matched around its estimate and confirmed or rejected by that), a few
//   hypotheses per frame, cycling through them, the start submap's unmoved pose first.
//   The best fit found so far (even a weak one) becomes the lead: an accurate prior, tried
//   first on every following frame.
//
// Accepted: one estimate that passes the relocalize gates (relocalize_min_inliers inliers
// after the re-match), or estimates from two different frames that agree to agree_m and
// agree_deg with at least agree_min_inliers each (the vehicle stands still, so independent
// frames agreeing is evidence a single weak fit is not). Refused after max_frames frames
// with the best try in the reason.
//
// Frames: estimates against a neighbour are carried into the start submap's frame over the
// explicit edges (T_ms_mn); frames while searching are chained by VO (T_c0_c), so a vehicle
// nudged during the search still agrees with itself.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vtr/geometry/se3.hpp"
#include "vtr/map/submap.hpp"
#include "vtr/navigation/front_end.hpp"
#include "vtr/navigation/map_localizer.hpp"
#include "vtr/navigation/start_search_config.hpp"

namespace vtr::navigation {

/// A submap the start may localize against, with its frame in the start submap's frame.
struct StartCandidate {
  std::shared_ptr<const map::Submap> submap;
  geometry::Transform T_ms_m = geometry::Transform::Identity();  ///< T_{m_start, m}
};

struct StartOutcome {
  enum class State { kSearching, kFound, kRefused };
  State state = State::kSearching;
  /// The best result so far (this frame's when found); T_m_c in the start submap's frame
  /// when found.
  localization::LocalizationResult result;
  geometry::Transform T_ms_c = geometry::Transform::Identity();  ///< when found
  std::string reason;                                            ///< when refused
};

class StartSearch {
 public:
  /// candidates[0] is the start submap (T_ms_m = identity); T_ms_c0: the taught start
  /// pose of the left camera in it; T_v_c: camera on the vehicle.
  StartSearch(std::vector<StartCandidate> candidates, const geometry::Transform& T_ms_c0,
              const geometry::Transform& T_v_c, StartSearchConfig config);

  /// One frame standing still. Leaves the localizer on some candidate's submap: the caller
  /// sets the submap it starts on.
  StartOutcome step(const TrackedFrame& frame, MapLocalizer& localizer);

  std::size_t hypothesisCount() const { return hypotheses_.size(); }
  int frames() const { return frames_; }

 private:
  struct Hypothesis {
    std::size_t candidate = 0;
    geometry::Transform T_ms_c0 = geometry::Transform::Identity();  ///< prior, start frame
    double lateral_m = 0.0, heading_deg = 0.0;
    bool lead = false;  ///< a fit found earlier, tried first
  };
  struct Weak {
    int frame = 0;
    int inliers = 0;
    geometry::Transform T_ms_c0 = geometry::Transform::Identity();
  };
  void makeHypotheses(const geometry::Transform& T_ms_c0, const geometry::Transform& T_v_c);
  std::string describe(const Hypothesis& h) const;
  /// true when the start is found (out filled).
  bool tryHypothesis(const Hypothesis& h, const vision::StereoFrame& frame, MapLocalizer& localizer,
                     StartOutcome& out);
  std::optional<geometry::Transform> agreeing(const Weak& weak) const;
  std::string refusal() const;

  std::vector<StartCandidate> candidates_;
  StartSearchConfig config_;
  std::vector<Hypothesis> hypotheses_;
  std::vector<Weak> weak_;
  geometry::Transform T_c0_c_ = geometry::Transform::Identity();  ///< VO since the first frame
  std::size_t next_ = 0;
  int frames_ = 0;
  std::optional<Hypothesis> lead_;  ///< the best fit so far as a prior
  int lead_inliers_ = 0;
  localization::LocalizationResult best_;
  std::string best_where_;
};

}  // namespace vtr::navigation
