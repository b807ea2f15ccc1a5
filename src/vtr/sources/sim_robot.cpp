#include "vtr/sources/sim_robot.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <thread>

#include "vtr/sim/appearance.hpp"

namespace vtr::sources {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kDeg = std::numbers::pi / 180.0;

double msSince(Clock::time_point t) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t).count();
}

void validate(const SimRobotConfig& c) {
  if (!(c.rate > 0.0 && c.rate <= 100.0))
    throw std::invalid_argument("simulator robot: rate must be in (0, 100] frames per second");
  if (c.substeps < 1) throw std::invalid_argument("simulator robot: substeps must be >= 1");
  if (!(c.pace >= 0.0 && std::isfinite(c.pace)))
    throw std::invalid_argument("simulator robot: pace must be >= 0");
  camera::validateOrThrow(c.sim.camera.rig, "simulator camera");
}

}  // namespace

SimRobot::SimRobot(sim::WorldSpec world, SimRobotConfig config)
    : world_(std::move(world)), config_(std::move(config)) {
  validate(config_);
  status_.world = world_.name;
}

SimRobot::~SimRobot() = default;

std::string SimRobot::describe() const { return "simulator " + world_.name; }
camera::StereoRig SimRobot::rig() const { return config_.sim.camera.rig; }
std::optional<geometry::Transform> SimRobot::mount() const { return config_.sim.camera.T_v_c; }

std::future<void> SimRobot::reset(const SimReset& where) {
  auto done = std::make_shared<std::promise<void>>();
  std::future<void> applied = done->get_future();
  const std::lock_guard lock(mutex_);
  pending_.push_back([this, where, done] {
    try {
      std::optional<std::pair<std::string, std::uint64_t>> changes;
      {
        const std::lock_guard inner(mutex_);
        changes.swap(next_changes_);
      }
      if (changes) rebuild(changes->first, changes->second);
      placeAt(where);
      done->set_value();
    } catch (...) {  // told to the caller; the robot goes on in the world it had
      done->set_exception(std::current_exception());
    }
  });
  return applied;
}

void SimRobot::place(double x, double y, double yaw) {
  const std::lock_guard lock(mutex_);
  pending_.push_back([this, x, y, yaw] {
    sim_->place(x, y, yaw);
    pilot_done_ = false;
  });
}

void SimRobot::setChanges(const std::string& changes, std::uint64_t seed) {
  sim::parseChanges(changes, seed);  // throws naming an unknown change
  const std::lock_guard lock(mutex_);
  next_changes_ = {changes.empty() ? "none" : changes, seed};
  status_.pending_changes = next_changes_->first;
}

void SimRobot::teleop(const control::VelocityCommand& command) {
  const std::lock_guard lock(mutex_);
  if (std::isfinite(command.v) && std::isfinite(command.omega)) {
    teleop_ = command;
    teleop_at_ = Clock::now();
  }
}

void SimRobot::interrupt() {
  const std::lock_guard lock(mutex_);
  interrupted_ = true;
}

void SimRobot::close() {
  pilot_.reset();
  sim_.reset();  // its GL context belongs to this thread
}

SimRobotStatus SimRobot::status() const {
  const std::lock_guard lock(mutex_);
  return status_;
}

void SimRobot::rebuild(const std::string& changes, std::uint64_t seed) {
  sim::SimulatorConfig c = config_.sim;
  c.appearance = sim::parseChanges(changes, seed);
  c.seed = seed;
  auto fresh = std::make_unique<sim::Simulator>(world_, c);
  pilot_.reset();
  sim_ = std::move(fresh);
  pilot_ = std::make_unique<sim::TeachPilot>(sim_->route(), config_.pilot);
  stamp_offset_ = last_stamp_ + 1.0 / config_.rate;  // the new world's time starts at 0
  pace_start_.reset();
  const std::lock_guard lock(mutex_);
  status_.changes = changes;
  status_.pending_changes.clear();
}

void SimRobot::placeAt(const SimReset& where) {
  const sim::Route& route = sim_->route();
  if (!where.at_end) {
    sim_->placeAtStart({where.along_m, where.lateral_m, where.heading_deg * kDeg});
  } else {
    const sim::RoutePoint p = route.at(route.length() - where.along_m);
    const double yaw = p.heading + std::numbers::pi;
    sim_->place(p.x - std::sin(yaw) * where.lateral_m, p.y + std::cos(yaw) * where.lateral_m,
                yaw + where.heading_deg * kDeg);
  }
  pilot_ = std::make_unique<sim::TeachPilot>(route, config_.pilot);
  pilot_done_ = false;
  pace_start_.reset();
}

void SimRobot::applyPending() {
  std::deque<std::function<void()>> work;
  {
    const std::lock_guard lock(mutex_);
    work.swap(pending_);
  }
  for (auto& w : work) w();
}

void SimRobot::pace(double sim_t) {
  if (config_.pace <= 0.0) return;
  const auto now = Clock::now();
  if (!pace_start_) {
    pace_start_ = now;
    pace_t0_ = sim_t;
  }
  const auto due =
      *pace_start_ + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>((sim_t - pace_t0_) / config_.pace));
  if (due < now - std::chrono::seconds(1)) pace_start_.reset();  // far behind: start again
  while (Clock::now() < due) {
    {
      const std::lock_guard lock(mutex_);
      if (interrupted_) return;
    }
    std::this_thread::sleep_for(
        std::min<Clock::duration>(due - Clock::now(), std::chrono::milliseconds(50)));
  }
}

std::optional<runtime::StereoInput> SimRobot::next() {
  if (!sim_) {  // made on the thread that renders: its GL context belongs to it
    sim_ = std::make_unique<sim::Simulator>(world_, config_.sim);
    pilot_ = std::make_unique<sim::TeachPilot>(sim_->route(), config_.pilot);
  }
  applyPending();
  {
    const std::lock_guard lock(mutex_);
    if (interrupted_) return std::nullopt;
  }
  if (config_.end_when_pilot_done && pilot_done_) return std::nullopt;
  if (config_.max_frames > 0 && frames_ >= config_.max_frames) return std::nullopt;
  if (!drove_) drive({}, false);  // resumed after a halt: a frame period stood still
  drove_ = false;
  pace(sim_->time());
  const auto start = Clock::now();
  sim::StepResult r = sim_->render();
  runtime::StereoInput in;
  in.pair = std::move(r.pair);
  in.pair.stamp += stamp_offset_;
  in.truth = runtime::GroundTruth{r.T_w_v, r.T_w_c, r.collisions, r.obstacle_clearance_m,
                                  r.past_obstacle_m};
  in.source_ms = msSince(start);
  if (config_.filter) in = config_.filter(std::move(in), frames_);
  ++frames_;
  last_stamp_ = std::max(last_stamp_, in.pair.stamp);
  const sim::RouteProjection on = sim_->route().project(sim_->state().x, sim_->state().y);
  const std::lock_guard lock(mutex_);
  status_.t = sim_->time();
  status_.stamp = in.pair.stamp;
  status_.frames = frames_;
  status_.x = sim_->state().x;
  status_.y = sim_->state().y;
  status_.yaw = sim_->state().yaw;
  status_.route_s = on.s;
  status_.route_lateral = on.lateral;
  status_.route_length = sim_->route().length();
  status_.render_ms = in.source_ms;
  status_.collisions = sim_->collisions();
  const auto now = Clock::now();
  if (last_next_) {
    const double wall = std::chrono::duration<double>(now - *last_next_).count();
    if (wall > 0.0) {
      const double speed = (1.0 / config_.rate) / wall;
      status_.sim_speed = status_.sim_speed > 0.0 ? 0.9 * status_.sim_speed + 0.1 * speed : speed;
    }
  }
  last_next_ = now;
  return in;
}

void SimRobot::drive(control::VelocityCommand command, bool pilot) {
  const double dt = (1.0 / config_.rate) / config_.substeps;  // 0.1 / 5 at 10 Hz, bit for bit
  for (int k = 0; k < config_.substeps; ++k) {
    if (pilot) {
      if (pilot_done_) {
        pilot = false;
        command = {};
      } else {
        const sim::PilotCommand cmd = pilot_->command(sim_->state(), dt);
        pilot_done_ = cmd.done || (config_.max_pilot_progress_m > 0 &&
                                   pilot_->progress() >= config_.max_pilot_progress_m);
        sim_->advance(cmd.v, cmd.omega, dt);
        if (pilot_done_ && config_.end_when_pilot_done) break;
        continue;
      }
    }
    sim_->advance(command.v, command.omega, dt);
  }
  drove_ = true;
  const std::lock_guard lock(mutex_);
  status_.v = sim_->state().v;
  status_.omega = command.omega;
  status_.pilot_done = pilot_done_;
}

void SimRobot::afterFrame(const runtime::Snapshot& processed) {
  std::optional<control::VelocityCommand> teleop;
  {
    const std::lock_guard lock(mutex_);
    const double age = std::chrono::duration<double>(Clock::now() - teleop_at_).count();
    if (teleop_ && age <= config_.teleop_timeout_s) teleop = teleop_;
  }
  std::string driver = "still";
  if (teleop) {
    driver = "teleop";
    drive(*teleop, false);
  } else if (processed.mode == runtime::Mode::kTeaching) {
    driver = pilot_done_ ? "still" : "pilot";
    drive({}, true);
  } else if (processed.mode == runtime::Mode::kRepeating) {
    driver = "runtime";
    drive(processed.command, false);
  } else {
    drive({}, false);
  }
  const std::lock_guard lock(mutex_);
  status_.driver = driver;
}

}  // namespace vtr::sources
