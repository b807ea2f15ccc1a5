#include "vtr/sim/simulator.hpp"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "vtr/sim/object_footprint.hpp"
#include "vtr/sim/projection.hpp"

namespace vtr::sim {

Simulator::Simulator(WorldSpec spec, SimulatorConfig config) : config_(std::move(config)) {
  camera::validateOrThrow(config_.camera.rig, "simulator camera");
  config_.camera = applyAppearance(config_.camera, config_.appearance);
  effects_.texture_shifts = gravelShifts(spec, config_.appearance);
  effects_.noise_sigma = config_.camera.noise_sigma;
  world_ = std::make_unique<World>(applyAppearance(std::move(spec), config_.appearance));
  config_.renderer.width = config_.camera.rig.width;
  config_.renderer.height = config_.camera.rig.height;
  config_.renderer.shadow.rover.mast_forward = config_.camera.T_v_c.translation().x();
  config_.renderer.shadow.rover.mast_top = config_.camera.T_v_c.translation().z();
  renderer_ = std::make_unique<Renderer>(config_.renderer);
  streamer_ = std::make_unique<SceneStreamer>(*world_, *renderer_, config_.streamer);
  config_.rover.seed = config_.seed * 31 + 7;
  const World* w = world_.get();
  rover_ = std::make_unique<Rover>(config_.rover,
                                   [w](double x, double y) { return w->groundHeight(x, y); });
  if (config_.solid_objects) solids_ = solidObjects(*world_);
  placeObstacles();
  placeAtStart();
}

void Simulator::placeObstacles() {
  for (Obstacle& o : passObstacles(*world_, config_.appearance)) {
    PlacedObstacle p;
    p.obstacle = std::move(o);
    p.solid = {nullptr, objectHeightRange(*world_, p.obstacle.object)};
    p.mesh = renderer_->upload(buildObjectMesh(*world_, {&p.obstacle.object}));
    obstacles_.push_back(std::move(p));
  }
  for (PlacedObstacle& p : obstacles_) p.solid.object = &p.obstacle.object;  // stable now
}

std::vector<Obstacle> Simulator::obstacles() const {
  std::vector<Obstacle> out;
  for (const PlacedObstacle& p : obstacles_) out.push_back(p.obstacle);
  return out;
}

std::size_t Simulator::standingObstacles() const {
  std::size_t n = 0;
  for (const PlacedObstacle& p : obstacles_) n += p.mesh.has_value();
  return n;
}

void Simulator::checkContact(const RoverState& before) {
  if (!config_.solid_objects) return;
  const RoverState& now = rover_->state();
  std::vector<SolidObject> standing;
  for (const PlacedObstacle& p : obstacles_)
    if (p.mesh) standing.push_back(p.solid);
  if (!bodyTouches(*world_, solids_, now.x, now.y, now.yaw, config_.contact) &&
      !bodyTouches(*world_, standing, now.x, now.y, now.yaw, config_.contact))
    return;
  // A contact a second or more after the last one is a new collision; pushing on counts once.
  if (t_ - last_contact_t_ > 1.0) ++collisions_;
  last_contact_t_ = t_;
  rover_->place(before.x, before.y, before.yaw);  // the step is not taken: it stops there
}

void Simulator::updateObstacles(double dt) {
  const RoverState& now = rover_->state();
  for (PlacedObstacle& p : obstacles_) {
    if (!p.mesh) continue;
    const double d = bodyDistance(now.x, now.y, now.yaw, p.obstacle.object, config_.contact);
    clearance_ = clearance_ ? std::min(*clearance_, d) : d;
    if (!p.obstacle.clears || d > config_.obstacle.clear_radius || std::abs(now.v) > 0.02) continue;
    p.stood_s += dt;
    if (p.stood_s < p.obstacle.clear_after_s) continue;
    renderer_->release(*p.mesh);  // it steps off the path
    p.mesh.reset();
  }
}

std::optional<double> Simulator::pastObstacle() const {
  const RoverState& now = rover_->state();
  std::optional<double> out;
  for (const PlacedObstacle& p : obstacles_) {
    const RoutePoint at = world_->route().at(p.obstacle.route_s);
    const Vec2 tangent(std::cos(at.heading), std::sin(at.heading));
    const double past = tangent.dot(Vec2(now.x, now.y) - p.obstacle.object.centre) -
                        footprintRadius(p.obstacle.object);
    constexpr double kFar = 30.0;  // m: the route may have turned; long past it anyway
    if (past >= 0.0 && past <= kFar && (!out || past < *out)) out = past;
  }
  return out;
}

Simulator::~Simulator() = default;

void Simulator::placeAtStart(const StartOffset& offset) {
  const RoutePoint p = route().at(offset.along);
  place(p.x - std::sin(p.heading) * offset.lateral, p.y + std::cos(p.heading) * offset.lateral,
        p.heading + offset.heading);
}

void Simulator::place(double x, double y, double yaw) {
  rover_->place(x, y, yaw);
  previous_ = rover_->state();
  previous_t_ = t_;
}

void Simulator::advance(double v, double omega, double dt) {
  const RoverState before = rover_->state();
  rover_->step(v, omega, dt);
  t_ += dt;
  checkContact(before);
  updateObstacles(dt);
}

StepResult Simulator::step(double v, double omega, double dt) {
  advance(v, omega, dt);
  return render();
}

geometry::Transform Simulator::interpolatedPose(double fraction) const {
  const RoverState& now = rover_->state();
  const double x = previous_.x + fraction * (now.x - previous_.x);
  const double y = previous_.y + fraction * (now.y - previous_.y);
  const double yaw = previous_.yaw + fraction * std::remainder(now.yaw - previous_.yaw, 2 * M_PI);
  return settleOnGround([this](double a, double b) { return world_->groundHeight(a, b); }, x, y,
                        yaw, config_.rover.wheelbase, config_.rover.track);
}

camera::StereoPair Simulator::renderPair(const geometry::Transform& T_w_v, std::uint32_t seed) {
  effects_.noise_seed = seed;
  effects_.T_w_v.reset();
  if (config_.rover_shadow) effects_.T_w_v = T_w_v;
  return renderer_->renderStereo(config_.camera.rig, T_w_v * config_.camera.T_v_c,
                                 world_->spec().lighting, effects_);
}

StepResult Simulator::render() {
  StepResult r;
  r.pair.stamp = t_;
  r.T_w_v = rover_->pose();
  r.T_w_c = r.T_w_v * config_.camera.T_v_c;
  r.collisions = collisions_;
  if (!clearance_) updateObstacles(0.0);  // placed or rendered without driving
  r.obstacle_clearance_m = clearance_;
  r.past_obstacle_m = pastObstacle();
  clearance_.reset();
  streamer_->update(r.T_w_c.translation());
  const camera::StereoRig& rig = config_.camera.rig;
  const std::uint32_t seed = static_cast<std::uint32_t>(config_.seed * 1000003u + 2u * frame_++);
  const int n = config_.camera.blur_subframes;
  const double since_last = t_ - previous_t_;
  if (config_.camera.exposure_time <= 0.0 || since_last <= 0.0 || n < 2) {
    previous_ = rover_->state();
    previous_t_ = t_;
    camera::StereoPair pair = renderPair(r.T_w_v, seed);
    r.pair.left = std::move(pair.left);
    r.pair.right = std::move(pair.right);
    return r;
  }
  // Motion blur: average sub-frames spread over the exposure before now,
  // interpolating between the state at the previous frame and now.
  const double span = std::min(1.0, config_.camera.exposure_time / since_last);
  cv::Mat acc_l = cv::Mat::zeros(rig.height, rig.width, CV_32F);
  cv::Mat acc_r = acc_l.clone();
  for (int k = 0; k < n; ++k) {
    const double fraction = 1.0 - span * k / (n - 1);
    const camera::StereoPair pair = renderPair(interpolatedPose(fraction), seed + 7919u * k);
    cv::accumulate(pair.left, acc_l);
    cv::accumulate(pair.right, acc_r);
  }
  acc_l.convertTo(r.pair.left, CV_8U, 1.0 / n);
  acc_r.convertTo(r.pair.right, CV_8U, 1.0 / n);
  previous_ = rover_->state();
  previous_t_ = t_;
  return r;
}

}  // namespace vtr::sim
