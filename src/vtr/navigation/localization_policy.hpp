#pragma once
// The rules behind the localizer (issue 25): everything a repeat frame's pose estimate goes
// through between visual odometry and the route manager, in one place with its own tests,
// so RepeatPipeline reads as the paper's loop (VO -> localize -> project -> follow).
//
//   start:     StartSearch over hypotheses around the taught start (start_search.hpp), the
//              vehicle standing still, until found or refused
//   per frame: prior T_m_c = T_m_c_prev * T_prev_c (VO, or the command where VO refused)
//              -> landmarks: the teach's plus the experiences the selector picks
//              -> relocalize? (unlocalized too far, or the gate refusing fit after fit)
//              -> MapLocalizer::localize with the matches carried along VO tracks
//              -> close-fit guard (a close-tier fit must stay near VO since the last full fit)
//              -> estimate: the fit when localized, else the prior (dead reckoning)
//              -> VO state: tracked / predicted / lost (odometry_watch.hpp)
//   handoff:   the estimate, the carried matches and the guard move over the edge T_mnew_mold
//
// The experience recorder is not a rule of the estimate: PassRecorder (pass_recorder.hpp)
// stores what these frames saw.
#include <memory>
#include <optional>
#include <vector>

#include "vtr/control/velocity_command.hpp"
#include "vtr/geometry/se3.hpp"
#include "vtr/map/experience.hpp"
#include "vtr/map/submap.hpp"
#include "vtr/navigation/close_fit_guard.hpp"
#include "vtr/navigation/experience_selector.hpp"
#include "vtr/navigation/front_end.hpp"
#include "vtr/navigation/gate_refusals.hpp"
#include "vtr/navigation/map_localizer.hpp"
#include "vtr/navigation/odometry_watch.hpp"
#include "vtr/navigation/repeat_types.hpp"
#include "vtr/navigation/start_search.hpp"
#include "vtr/navigation/tracked_matches.hpp"

namespace vtr::navigation {

/// What the rules made of one frame after the start.
struct PolicyFrame {
  localization::LocalizationResult result;                          ///< after the close-fit guard
  geometry::Transform T_m_c = geometry::Transform::Identity();      ///< the estimate now
  geometry::Transform T_vprev_v = geometry::Transform::Identity();  ///< VO increment, vehicle
  double distance_step = 0.0;                                       ///< |r| of T_vprev_v (m)
  VoState vo_state = VoState::kTracked;
  double predicted_distance = 0.0;  ///< m on the command's prediction since VO last tracked
  int experience_inliers = 0;       ///< inliers on stored experiences' landmarks
  int experiences_selected = 0;     ///< experiences among the landmarks (teach not counted)
};

class LocalizationPolicy {
 public:
  /// localizer: nullptr = localization::SubmapLocalizer (SubmapLocalizerAdapter).
  LocalizationPolicy(const RepeatConfig& config, const camera::StereoRig& rig,
                     const geometry::Transform& T_v_c, std::unique_ptr<MapLocalizer> localizer);

  /// Begins the start search: candidates[0] is the start submap, T_ms_c0 the taught start
  /// pose of the camera in it.
  void beginStart(std::vector<StartCandidate> candidates, const geometry::Transform& T_ms_c0);
  bool searching() const { return search_ != nullptr; }
  bool started() const { return started_; }
  /// One frame of the start search (standing still). When found, the estimate is the
  /// found pose in the start submap; the caller enters that submap next.
  StartOutcome startStep(const TrackedFrame& frame);

  /// Landmarks from now on: `submap` and its stored experiences.
  void enterSubmap(std::shared_ptr<const map::Submap> submap,
                   std::vector<std::shared_ptr<const map::SubmapExperience>> experiences);
  /// Carries the estimate and what hangs on it over a handoff's edge.
  void moveTo(const geometry::Transform& T_mnew_mold);

  /// One frame after the start. unlocalized_distance: the route manager's distance since
  /// the last localized frame (m); dt: seconds since the last frame.
  PolicyFrame localize(const TrackedFrame& frame, double unlocalized_distance, double dt);

  /// VO's prior for the next frame: the motion the last command makes over dt (s). Nothing
  /// before the start (the vehicle may still roll from a pass before) or with
  /// odometry.use_command off.
  std::optional<odometry::MotionPrior> motionPrior(double dt) const;
  /// The command the frame's result drove (zero when stopped or held).
  void commanded(const control::VelocityCommand& command) { odometry_.commanded(command); }

  const geometry::Transform& T_m_c() const { return T_m_c_; }
  const OdometryWatch& odometry() const { return odometry_; }
  ExperienceSelector& selector() { return selector_; }
  const ExperienceSelector& selector() const { return selector_; }

 private:
  RepeatConfig config_;
  geometry::Transform T_c_v_;
  std::unique_ptr<MapLocalizer> localizer_;
  geometry::Transform T_m_c_ = geometry::Transform::Identity();
  ExperienceSelector selector_;
  TrackedMatches tracked_matches_;       ///< inliers carried along VO tracks
  CloseFitGuard close_guard_;            ///< close-tier fits stay near VO since the last full fit
  GateRefusals gate_refusals_;           ///< a wrong prior, refused fit after fit
  OdometryWatch odometry_;               ///< tracked, predicted or lost
  std::unique_ptr<StartSearch> search_;  ///< until the start is found
  bool started_ = false;
  bool last_localized_ = false;
};

}  // namespace vtr::navigation
