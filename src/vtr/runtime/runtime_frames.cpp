// What the runtime's processing thread does with a frame (runtime.hpp): run the pass, send
// its command, end or stop the pass, publish the snapshot; and the watchdog.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/runtime/runtime_impl.hpp"

namespace vtr::runtime {
namespace {

double msBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

}  // namespace

double Runtime::Impl::frameDt(double stamp) {
  const RuntimeConfig& c = setup.config.runtime;
  const double frames = 1.0 + static_cast<double>(skipped_since_used_);  // the gap they span
  skipped_since_used_ = 0;
  if (c.fixed_frame_dt_s > 0.0) return std::min(frames * c.fixed_frame_dt_s, c.max_frame_dt_s);
  const bool first = restart_dt_ || !last_stamp_;
  restart_dt_ = false;
  if (first) return c.default_frame_dt_s;
  return std::clamp(stamp - *last_stamp_, 1e-3, c.max_frame_dt_s);
}

void Runtime::Impl::send(control::VelocityCommand command, double stamp) {
  if (!std::isfinite(command.v) || !std::isfinite(command.omega)) command = {};
  last_sent_ = command;
  if (setup.sink) setup.sink->send(command, stamp);
}

void Runtime::Impl::stopWith(const std::string& why) {
  const bool commanding = passKind() == Mode::kRepeating;
  stop_reason_ = why;
  if (pass_) {
    try {
      pass_->stop(why);
    } catch (const std::exception& e) {
      stop_reason_ += std::string(" (and closing the pass failed: ") + e.what() + ")";
    }
    pass_.reset();
  }
  mode_ = Mode::kStopped;
  mode_seen_ = mode_;
  if (commanding) sendZero();
  last_event_ = "stopped: " + why;
}

void Runtime::Impl::startPassChecks() {
  health_.reset();
  skipped_since_used_ = 0;
  const std::lock_guard lock(mutex_);
  stamps_.reset();
}

bool Runtime::Impl::checkFrame(const StereoInput& input, std::string* fault) {
  const FrameDecision d = health_.check(input);
  if (d.use) return true;
  *fault = describe(d.verdict);
  ++skipped_since_used_;
  if (d.stop) {
    stopWith(*d.stop);
  } else if (passKind() == Mode::kRepeating) {  // the last command held while it lasts
    send(mode_ == Mode::kPaused ? control::VelocityCommand{} : last_sent_, input.pair.stamp);
  }
  return false;
}

void Runtime::Impl::processFrame(StereoInput& input, Clock::time_point pushed) {
  const auto start = Clock::now();
  PassFrame frame;
  frame_fault_.clear();
  const bool used = !passRunning() || checkFrame(input, &frame_fault_);
  if (passRunning() && used) {
    try {
      frame = pass_->process(input, frameDt(input.pair.stamp));
    } catch (const navigation::RepeatRefused& e) {
      stopWith(e.what());
    } catch (const std::exception& e) {
      char at[64];
      std::snprintf(at, sizeof at, "frame at t = %.3f s: ", input.pair.stamp);
      stopWith(std::string(at) + e.what());
    }
  }
  if (used) last_stamp_ = input.pair.stamp;
  const auto processed = Clock::now();
  if (passRunning() && used) finishFrame(frame, input.pair.stamp);
  if (frame.repeat) last_repeat_ = frame.repeat;
  if (frame.teach) last_teach_ = frame.teach;
  last_times_ = frame.times;
  last_times_.handover_ms = msBetween(pushed, start);
  last_times_.runtime_ms = last_runtime_ms_;
  last_times_.source_ms = input.source_ms;
  auto snapshot = std::const_pointer_cast<Snapshot>(makeSnapshot(true, input.pair.stamp));
  snapshot->truth = input.truth;
  if (wants_images_) {
    auto view = std::make_shared<FrameView>();
    view->left = input.pair.left;
    view->features = std::move(frame.features);
    snapshot->view = std::move(view);
  }
  publish(snapshot);
  last_runtime_ms_ = msBetween(processed, Clock::now());
}

void Runtime::Impl::finishFrame(const PassFrame& frame, double stamp) {
  if (frame.sends_command)
    send(mode_ == Mode::kPaused ? control::VelocityCommand{} : frame.command, stamp);
  if (frame.end == PassFrame::End::kComplete) {
    last_event_ = "repeat of route " + route_ + " complete";
    pass_.reset();
    mode_ = Mode::kIdle;
    mode_seen_ = mode_;
    sendZero();
  } else if (frame.end == PassFrame::End::kStopped) {
    stopWith(frame.stop_reason);
  }
}

void Runtime::Impl::resetArrival() {
  const std::lock_guard lock(mutex_);
  last_arrival_ = Clock::now();
}

void Runtime::Impl::checkWatchdog() {
  const double limit = setup.config.runtime.watchdog_s;
  if (mode_ != Mode::kRepeating || limit <= 0.0) return;
  double idle_s = 0.0;
  {
    const std::lock_guard lock(mutex_);
    idle_s = std::chrono::duration<double>(Clock::now() - last_arrival_).count();
  }
  if (idle_s <= limit) return;
  char why[128];
  std::snprintf(why, sizeof why, "watchdog: no camera frame for %.2f s (limit %.2f s)", idle_s,
                limit);
  stopWith(why);
  publishEvent();
}

SnapshotPtr Runtime::Impl::makeSnapshot(bool frame, double stamp) const {
  auto s = std::make_shared<Snapshot>();
  s->sequence = sequence_;
  s->stamp = stamp;
  s->frame = frame;
  s->mode = mode_;
  s->paused_from = mode_ == Mode::kPaused ? paused_from_ : Mode::kIdle;
  s->route = route_;
  s->repeat = last_repeat_;
  s->teach = last_teach_;
  s->command = last_sent_;
  s->times = last_times_;
  s->last_refusal = last_refusal_;
  s->stop_reason = mode_ == Mode::kStopped ? stop_reason_ : std::string();
  s->last_event = last_event_;
  s->faults = health_.counts();
  s->frame_fault = frame ? frame_fault_ : std::string();
  return s;
}

void Runtime::Impl::publishEvent() {
  auto s = std::const_pointer_cast<Snapshot>(makeSnapshot(false, last_stamp_.value_or(0.0)));
  publish(s);
}

void Runtime::Impl::publish(const SnapshotPtr& snapshot) {
  auto s = std::const_pointer_cast<Snapshot>(snapshot);
  s->sequence = ++sequence_;
  {
    const std::lock_guard lock(mutex_);
    s->counters = counters_;
    s->faults.stamps = stamps_.refusedCount();
  }
  mode_seen_ = mode_;
  {
    const std::lock_guard lock(latest_mutex_);
    latest_ = s;
  }
  // Called without the lock held: an observer may add observers or send commands.
  std::vector<std::shared_ptr<Observer>> observers;
  {
    const std::lock_guard lock(observers_mutex_);
    observers = inline_observers_;
    for (const auto& t : observer_threads_) t->offer(s);
  }
  std::string failure;
  for (const auto& o : observers) {
    try {
      o->onSnapshot(s);
    } catch (const std::exception& e) {
      failure = e.what();
      const std::lock_guard lock(observers_mutex_);  // it will not be called again
      std::erase(inline_observers_, o);
    }
  }
  if (!failure.empty() && passRunning()) {
    stopWith("an observer failed: " + failure);
    publishEvent();
  }
}

}  // namespace vtr::runtime
