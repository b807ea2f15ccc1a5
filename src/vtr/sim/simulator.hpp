#pragma once
// The closed-loop simulator: a world, a rover, its stereo camera and the
// renderer. step(v, omega, dt) drives the rover and returns the stereo pair
// seen at the end of the step with the ground-truth poses, so a repeat pass
// can close the loop through the images (design.md section 1).
//
//   Simulator sim(loadWorld("paper-route"), {});
//   sim.placeAtStart({.lateral = 0.3, .heading = 5 deg});
//   StepResult r = sim.step(0.5, 0.0, 0.1);   // r.pair (left, right, stamp), r.T_w_c
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "vtr/sim/appearance.hpp"
#include "vtr/sim/obstacles.hpp"
#include "vtr/sim/renderer.hpp"
#include "vtr/sim/rover.hpp"
#include "vtr/sim/rover_contact.hpp"
#include "vtr/sim/scene_streamer.hpp"
#include "vtr/sim/stereo_camera.hpp"
#include "vtr/sim/world.hpp"

namespace vtr::sim {

struct SimulatorConfig {
  RoverConfig rover;
  StereoCameraConfig camera;
  RendererConfig renderer;  ///< width/height are taken from camera.rig
  StreamerConfig streamer;
  AppearanceConfig appearance;
  std::uint64_t seed = 1;     ///< sensor noise and slip
  bool rover_shadow = true;   ///< the rover casts its shadow (renderer.shadow.rover, its mast
                              ///< placed at the camera mount)
  bool solid_objects = true;  ///< the rover cannot drive through objects (rover_contact.hpp)
  ContactConfig contact;
  ObstaclePlacement obstacle;  ///< of the appearance's obstacle changes
};

/// A rendered frame: the stereo pair (stamped with the simulated time, s) and its truth.
struct StepResult {
  camera::StereoPair pair;     ///< CV_8UC1, rectified
  geometry::Transform T_w_v;   ///< vehicle pose
  geometry::Transform T_w_c;   ///< left camera pose
  std::size_t collisions = 0;  ///< contacts with objects since the simulator was built
  /// Closest the body came to an obstacle of the pass since the last render (m; none: the
  /// pass has none standing).
  std::optional<double> obstacle_clearance_m;
  /// How far the vehicle origin is past the far edge of the obstacle it passed last (m along
  /// the route there; none before the first, or 30 m past it).
  std::optional<double> past_obstacle_m;
};

/// Where to put the rover relative to the route: `along` metres from its
/// start, `lateral` metres to the left, heading rotated by `heading` radians.
struct StartOffset {
  double along = 0.0;
  double lateral = 0.0;
  double heading = 0.0;
};

class Simulator {
 public:
  Simulator(WorldSpec spec, SimulatorConfig config = {});
  ~Simulator();

  void placeAtStart(const StartOffset& offset = {});
  void place(double x, double y, double yaw);

  /// Drives for dt seconds, then renders.
  StepResult step(double v, double omega, double dt);
  /// Drives without rendering (for physics sub-steps).
  void advance(double v, double omega, double dt);
  /// Renders the current state (with motion blur over the exposure if on).
  StepResult render();

  const World& world() const { return *world_; }
  const Route& route() const { return world_->route(); }
  const RoverState& state() const { return rover_->state(); }
  const StereoCameraConfig& camera() const { return config_.camera; }
  geometry::Transform vehiclePose() const { return rover_->pose(); }
  double time() const { return t_; }
  Renderer& renderer() { return *renderer_; }
  /// The pass's obstacles (appearance changes), removed ones included.
  std::vector<Obstacle> obstacles() const;
  std::size_t collisions() const { return collisions_; }
  /// Obstacles of the pass still standing (not cleared).
  std::size_t standingObstacles() const;

 private:
  struct PlacedObstacle {
    Obstacle obstacle;
    SolidObject solid;
    std::optional<Renderer::MeshHandle> mesh;  ///< none once removed
    double stood_s = 0.0;                      ///< the rover stood by it this long
  };
  void placeObstacles();
  void checkContact(const RoverState& before);
  void updateObstacles(double dt);
  camera::StereoPair renderPair(const geometry::Transform& T_w_v, std::uint32_t seed);
  geometry::Transform interpolatedPose(double fraction) const;

  SimulatorConfig config_;
  std::unique_ptr<World> world_;
  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<SceneStreamer> streamer_;
  std::unique_ptr<Rover> rover_;
  std::vector<SolidObject> solids_;  ///< the world's objects (empty: not solid)
  std::vector<PlacedObstacle> obstacles_;
  std::size_t collisions_ = 0;
  double last_contact_t_ = -1e9;
  std::optional<double> clearance_;  ///< to the obstacles, since the last render
  std::optional<double> pastObstacle() const;
  FrameEffects effects_;
  RoverState previous_;  ///< state at the last render (start of the blur)
  double previous_t_ = 0.0;
  double t_ = 0.0;
  std::uint32_t frame_ = 0;
};

}  // namespace vtr::sim
