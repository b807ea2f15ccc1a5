#pragma once
// The simulator as a robot (session/frame_source.hpp): a rover in a world that keeps
// running as long as its session. Every frame is rendered, handed to the runtime and, once
// processed (lockstep: the passes stay deterministic), the rover drives until the next frame:
//
//   runtime teaching (not paused) ──> the teach pilot drives the world's route
//   runtime repeating             ──> the runtime's command (the snapshot's, as sent)
//   otherwise (idle, paused, stopped) ──> it stands still; time goes on, frames still flow
//   a teleop command (any mode)  ──> drives for teleop_timeout_s after it was given
//
// Paced to real time (pace 1: a frame every 1/rate s of wall time at most) or as fast as
// the CPU allows (pace 0). Reset (to the route's start or end, with an offset) and the
// appearance changes for the next pass are commands from any thread, applied between frames;
// changes take effect at the next reset (the world is rebuilt with them).
#include <chrono>
#include <cstdint>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "vtr/control/velocity_command.hpp"
#include "vtr/session/frame_source.hpp"
#include "vtr/sim/simulator.hpp"
#include "vtr/sim/teach_pilot.hpp"
#include "vtr/sources/frame_faults.hpp"

namespace vtr::sources {

struct SimRobotConfig {
  double rate = 10.0;  ///< frames per second of simulated time, (0, 100]
  int substeps = 5;    ///< physics steps per frame
  double pace = 0.0;   ///< multiple of real time (1: real time); 0: as fast as the CPU allows
  sim::TeachPilotConfig pilot;
  sim::SimulatorConfig sim;  ///< appearance, seed, camera, rover
  /// A scripted teach: the source ends once the pilot is done (the route's end, or the limits).
  bool end_when_pilot_done = false;
  double max_pilot_progress_m = 0.0;  ///< > 0: the pilot is done this far along the route
  std::size_t max_frames = 0;         ///< > 0: the source ends after this many frames
  double teleop_timeout_s = 0.5;      ///< a teleop command drives this long after it was given
  FrameFilter filter;  ///< between the renderer and the runtime (e.g. a FaultInjector)
};

/// Where to put the rover: on the route's start or end, `along` metres into the route in the
/// driving direction, `lateral` to the left, heading turned by `heading_deg`.
struct SimReset {
  bool at_end = false;  ///< the end, facing back along the route (for a reverse repeat)
  double along_m = 0.0;
  double lateral_m = 0.0;
  double heading_deg = 0.0;
};

struct SimRobotStatus {
  std::string world;
  double t = 0.0;  ///< simulated seconds of the current world (restarts at a reset with changes)
  double stamp = 0.0;                  ///< of the last frame
  std::uint64_t frames = 0;            ///< rendered
  double x = 0.0, y = 0.0, yaw = 0.0;  ///< true vehicle pose in the world (m, rad)
  double v = 0.0, omega = 0.0;         ///< as driven
  double route_s = 0.0;                ///< closest point on the world's route (m)
  double route_lateral = 0.0;          ///< true offset from the world's route (m, + left)
  double route_length = 0.0;
  bool pilot_done = false;
  std::string driver;  ///< "still", "pilot", "runtime", "teleop"
  std::string changes = "none", pending_changes;
  std::size_t collisions = 0;  ///< the rover's contacts with objects in the current world
  double render_ms = 0.0;      ///< of the last frame
  double sim_speed = 0.0;      ///< simulated seconds per wall second, recent
};

class SimRobot final : public session::FrameSource {
 public:
  /// Throws std::invalid_argument for a bad world, rate or camera.
  SimRobot(sim::WorldSpec world, SimRobotConfig config);
  ~SimRobot() override;

  std::string describe() const override;
  camera::StereoRig rig() const override;
  std::optional<geometry::Transform> mount() const override;
  std::optional<runtime::StereoInput> next() override;
  bool lockstep() const override { return true; }
  bool executesCommands() const override { return true; }
  void afterFrame(const runtime::Snapshot& processed) override;
  void interrupt() override;
  void close() override;

  // Any thread; applied before the next frame.
  /// Ready once the rover is there (the world rebuilt first when changes wait): a caller that
  /// starts a pass next waits for it, or the pass would begin before the rover moved.
  std::future<void> reset(const SimReset& where);
  /// Puts the rover at (x, y) in the world facing yaw (rad), as it is.
  void place(double x, double y, double yaw);
  /// Appearance changes ("lighting,gravel", "none") and their seed, for the next reset.
  /// Throws std::invalid_argument naming an unknown change.
  void setChanges(const std::string& changes, std::uint64_t seed);
  void teleop(const control::VelocityCommand& command);
  SimRobotStatus status() const;

 private:
  void applyPending();
  void rebuild(const std::string& changes, std::uint64_t seed);
  void placeAt(const SimReset& where);
  void drive(control::VelocityCommand command, bool pilot);
  void pace(double sim_t);

  sim::WorldSpec world_;
  SimRobotConfig config_;
  std::unique_ptr<sim::Simulator> sim_;
  std::unique_ptr<sim::TeachPilot> pilot_;
  double stamp_offset_ = 0.0;  ///< added to the simulator's time: stamps never go back
  double last_stamp_ = -1.0;
  bool pilot_done_ = false;
  bool drove_ = true;  ///< time went on since the last render (false: halted before afterFrame)
  std::uint64_t frames_ = 0;
  std::optional<std::chrono::steady_clock::time_point> pace_start_;
  double pace_t0_ = 0.0;
  std::optional<std::chrono::steady_clock::time_point> last_next_;

  mutable std::mutex mutex_;  ///< what other threads set or read
  std::deque<std::function<void()>> pending_;
  std::optional<std::pair<std::string, std::uint64_t>> next_changes_;
  std::optional<control::VelocityCommand> teleop_;
  std::chrono::steady_clock::time_point teleop_at_;
  bool interrupted_ = false;
  SimRobotStatus status_;
};

}  // namespace vtr::sources
