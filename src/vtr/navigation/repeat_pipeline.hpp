#pragma once
// The repeat pass (design.md section 4, paper section III-B): one submap in memory (the
// next one loading on the caller's Executor as soon as the current one is entered), and per
// frame
//
//   TrackedFrame (features + VO increment T_prev_c) ──> prior T_m_c = T_m_c_prev * T_prev_c
//     ──> localize against the current submap (gated) or dead-reckon on VO alone
//     ──> T_m_v = T_m_c * T_c_v ──> (x, y, theta) in the submap's p frame (eqs. 9-11)
//     ──> RouteManager (projection onto the path, handoff, stops) ──> PathTracker ──> (v, omega)
//
// The rules the estimate goes through (the start search, the experiences selected, the
// carried matches, relocalizing, the close-fit guard, the gate refusals, VO's state) are
// LocalizationPolicy's (localization_policy.hpp); the pass and its experiences in the store
// are PassRecorder's (pass_recorder.hpp). This class is the loop around them: submaps in
// and out of memory, the route manager, the obstacle check and the tracker.
//
// Handoff at the middle of the current path: the next submap (already loaded) replaces
// the landmarks, the reference path and T_m_p, and the camera pose is carried across the
// explicit edge between the two submaps, T_mnew_c = T_mnew_mold * T_mold_c, never
// through a global frame. The handoff happens on the frame it falls due: if the next
// submap were still loading, that frame waits for it (counted as a handoff wait; at most
// config.preload_timeout_s, then a stop, the map unusable), so no frame is ever skipped or
// processed against the wrong submap.
//
// Bad starts are refused with RepeatRefused before any command: a missing or corrupt
// map (openRepeatStore), a map taught with another rig, a start that the start search
// (start_search.hpp: hypotheses around the taught start pose on the start submap and its
// neighbours, zero command meanwhile) does not localize within start.max_frames frames, or
// that puts the vehicle more than max_start_distance_m from the path.
//
// Experiences (map/experience.hpp): each frame is localized against the teach's landmarks
// plus the stored experiences the selector picks (experience_selector.hpp); the next
// submap's experiences load with it. When config.experiences.record is set and the store is
// writable, the pass is begun in the store at the start, each submap's experience is written
// (one transaction) once the vehicle has left it, uses are counted per submap, and the pass
// is finished when the route completes or stops (aborted with the reason if the pipeline is
// destroyed first). A failed experience write is reported and the pass carries on.
//
// Threads: one caller thread drives process(). The preload of the next submap runs on the
// Executor given (the runtime's worker thread; none: at once, on the caller's thread); it
// holds its own reference to the store (which serialises its connection, map_store.hpp), so
// a pipeline destroyed while a load runs leaves the worker nothing dangling.
#include <filesystem>
#include <future>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "vtr/control/path_tracker.hpp"
#include "vtr/map/map_store.hpp"
#include "vtr/navigation/executor.hpp"
#include "vtr/navigation/front_end.hpp"
#include "vtr/navigation/localization_policy.hpp"
#include "vtr/navigation/map_localizer.hpp"
#include "vtr/navigation/obstacle_guard.hpp"
#include "vtr/navigation/pass_recorder.hpp"
#include "vtr/navigation/repeat_types.hpp"
#include "vtr/navigation/route_geometry.hpp"
#include "vtr/navigation/route_manager.hpp"

namespace vtr::navigation {

/// A repeat pass that must not start (bad map, other rig, start far from the route).
class RepeatRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Opens a route's store for a repeat (checked): read-only, or for storing the pass's
/// experiences (a version-1 store is upgraded). Throws RepeatRefused naming the file and the
/// problem.
map::MapStore openRepeatStore(const std::filesystem::path& file, bool for_experiences = false,
                              const map::ExperienceStoreConfig& config = {});

class RepeatPipeline {
 public:
  /// Checks the store against `rig` and the start against the route. Throws RepeatRefused
  /// naming the file and the problem. localizer: nullptr = localization::SubmapLocalizer.
  /// preload: where the next submap is loaded (empty: at once, on the caller's thread).
  RepeatPipeline(map::MapStore store, const camera::StereoRig& rig, control::Direction direction,
                 RepeatConfig config = {}, RepeatStart start = {},
                 std::unique_ptr<MapLocalizer> localizer = nullptr, Executor preload = {});
  ~RepeatPipeline();

  /// One frame through the front end. dt: seconds since the last frame (> 0). The first
  /// calls localize the start (record.starting, zero command) and throw RepeatRefused if it
  /// is bad.
  RepeatFrame process(const TrackedFrame& frame, double dt);

  /// VO's prior for the next frame: the motion the last command makes over dt (s), nothing
  /// when odometry.use_command is off (odometry_watch.hpp).
  std::optional<odometry::MotionPrior> motionPrior(double dt) const;

  /// Held: frames are still localized and followed along the route, but the command is zero
  /// and the tracker ramps up from standstill on release (pause / resume).
  void setHold(bool hold);
  /// Safety stop on request (zero command from now on); the pass is closed in the store.
  void stop(const std::string& why);
  /// Label and appearance changes stored with this pass (call before the first frame).
  void describePass(std::string label, std::string changes);
  const ExperienceReport& experienceReport() const { return recorder_.report(); }

  bool finished() const { return route_.finished(); }
  const RouteStatus& status() const { return route_.status(); }
  const map::MapMetadata& metadata() const { return store_->metadata(); }
  const map::MapStore& store() const { return *store_; }
  const std::vector<map::SubmapId>& route() const { return chain_; }
  const RouteGeometry& geometry() const { return geometry_; }
  std::size_t handoffs() const { return handoffs_; }
  /// Handoffs that had to wait for the next submap's load to finish.
  std::size_t handoffWaits() const { return handoff_waits_; }
  /// The submap currently in memory (nullptr before the start).
  std::shared_ptr<const map::Submap> currentSubmap() const { return current_; }

 private:
  struct Loaded {
    std::shared_ptr<const map::Submap> submap;
    std::vector<std::shared_ptr<const map::SubmapExperience>> experiences;
  };
  static Loaded load(const map::MapStore& store, map::SubmapId id, bool experiences);
  Loaded load(map::SubmapId id) const;
  void enterSubmap(Loaded loaded);
  void closePass(const std::string& why);
  RepeatFrame startRoute(const TrackedFrame& frame);
  std::vector<StartCandidate> startCandidates(std::size_t start_index, const Loaded& start);
  struct Driven {
    bool handoff = false, handoff_waited = false;
    control::VelocityCommand command;  ///< zero while held or stopped
  };
  Driven drive(double dt, bool localized, double distance_step, const TrackedFrame& frame);
  /// The route's part of a frame's record, after it drove.
  void describeRoute(RepeatFrame& record) const;
  /// Whether this frame may drive: not when VO is lost (a stop once lost too long).
  bool odometryAllowsDriving();
  void checkObstacles(const TrackedFrame& frame);
  /// Where the vehicle is along the whole route (m), from the route manager's last update.
  double vehicleRouteS() const;
  /// route_.update() of a frame (with the detour's offset), noting vehicleRouteS().
  const RouteStatus& updateRoute(bool localized, double distance_step);
  /// The route manager's observation of a frame, with the detour's offset at the vehicle.
  RouteObservation observation(bool localized, double distance_step) const;
  /// The route manager's projection moved onto the detour being driven (detour_profile.hpp).
  control::PathProjection detourProjection() const;
  void buildCorridor();
  std::vector<CorridorPose> corridorPoses(const map::Submap& submap,
                                          const geometry::Transform& T_mcur_m) const;
  control::VelocityCommand limitForObstacles(control::VelocityCommand command);
  void preloadNext();
  std::optional<bool> tryHandoff();  ///< nullopt: failed (stopped); else whether it waited
  geometry::Pose2D poseInP() const;
  std::size_t chainIndex(map::SubmapId id) const;
  static RepeatFrame recordOf(const localization::LocalizationResult& loc);

  std::shared_ptr<map::MapStore> store_;  ///< shared with a preload still running
  camera::StereoRig rig_;
  control::Direction direction_;
  RepeatConfig config_;
  std::vector<map::SubmapId> chain_;
  RouteGeometry geometry_;
  RouteGeometry::Place start_place_;
  RouteManager route_;
  control::PathTracker tracker_;
  geometry::Transform T_c_v_;
  std::shared_ptr<const map::Submap> current_;
  std::optional<map::SubmapId> next_id_;
  std::shared_future<Loaded> next_;    ///< the preload of *next_id_
  LocalizationPolicy policy_;          ///< the rules behind the localizer
  ObstacleGuard obstacles_;            ///< what is in the way ahead
  Corridor corridor_;                  ///< the taught path ahead, in the current submap's frame
  bool corridor_has_next_ = false;     ///< the corridor runs on into the next submap
  bool stopped_for_obstacle_ = false;  ///< on the last frame checked
  bool vo_lost_ = false;               ///< on the last frame
  double vehicle_route_s_ = 0.0;       ///< m along the route, at the last route update
  Executor preload_;                   ///< where the next submap loads
  PassRecorder recorder_;              ///< the pass and its experiences in the store
  bool hold_ = false;
  std::size_t frames_ = 0;
  std::size_t handoffs_ = 0;
  std::size_t handoff_waits_ = 0;
  Loaded start_loaded_;  ///< the start submap while searching
};

/// The submap ids of a store in route order, following its explicit edges
/// (map::routeChain). Throws RepeatRefused naming the file when the chain is broken.
std::vector<map::SubmapId> routeChain(const map::MapStore& store);

/// The edge transform T_mto_mfrom between two neighbouring submaps, from either's edges.
std::optional<geometry::Transform> edgeTransform(const map::Submap& from, const map::Submap& to);

/// Reference path of a submap as tracker poses.
std::vector<geometry::Pose2D> referencePath2d(const map::Submap& submap);

}  // namespace vtr::navigation
