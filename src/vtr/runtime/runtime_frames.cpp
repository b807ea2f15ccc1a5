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

void Runtime::Impl::stopWith(StopCode code, const std::string& why) {
  const bool commanding = passKind() == Mode::kRepeating;
  stop_reason_ = why;
  stop_code_ = code;
  if (pass_) {
    try {
      pass_->stop(why);
    } catch (const std::exception& e) {
      stop_reason_ += std::string(" (and closing the pass failed: ") + e.what() + ")";
    }
    takeStoreErrors();
    pass_.reset();
  }
  mode_ = Mode::kStopped;
  mode_seen_ = mode_;
  if (commanding) sendZero();
  last_event_ = "stopped: " + why;
  endPass(OutcomeKind::kStopped, code, stop_reason_);
}

void Runtime::Impl::endPass(OutcomeKind outcome, StopCode code, const std::string& reason) {
  if (pass_id_.value == 0) return;
  PassOutcome o;
  o.pass = pass_id_;
  o.kind = pass_kind_;
  o.route = route_;
  o.outcome = outcome;
  o.code = code;
  o.reason = reason;
  o.summary = tally_.summary();
  o.summary.store_errors = std::move(store_errors_);
  store_errors_.clear();
  last_outcome_ = std::make_shared<const PassOutcome>(o);
  outcome_to_tell_ = std::move(o);
  pass_id_ = {};
  repeat_frame_.reset();
  teach_frame_.reset();
}

void Runtime::Impl::takeStoreErrors() {
  try {
    if (pass_) store_errors_ = pass_->storeErrors();
  } catch (const std::exception& e) {
    store_errors_ = {e.what()};
  }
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
    stopWith(StopCode::kSensorFault, *d.stop);
  } else if (passKind() == Mode::kRepeating) {  // the last command held while it lasts
    send(mode_ == Mode::kPaused ? control::VelocityCommand{} : last_sent_, input.pair.stamp);
  }
  return false;
}

void Runtime::Impl::processFrame(StereoInput& input, Clock::time_point pushed) {
  const auto start = Clock::now();
  const double stamp = input.pair.stamp;
  PassFrame frame;
  frame_fault_.clear();
  const bool used = !passRunning() || checkFrame(input, &frame_fault_);
  const bool ran = passRunning() && used;
  if (ran) {
    try {
      frame = pass_->process(input, frameDt(stamp));
    } catch (const navigation::RepeatRefused& e) {
      stopWith(StopCode::kStartFailed, e.what());
    } catch (const std::exception& e) {
      char at[64];
      std::snprintf(at, sizeof at, "frame at t = %.3f s: ", stamp);
      stopWith(StopCode::kError, std::string(at) + e.what());
    }
  }
  if (used) last_stamp_ = stamp;
  const auto processed = Clock::now();
  if (passRunning() && used) {
    if (frame.repeat) repeat_frame_ = frame.repeat;
    if (frame.teach) teach_frame_ = frame.teach;
    tally_.add(frame, stamp);
    finishFrame(frame, stamp);
  }
  last_times_ = frame.times;
  last_times_.handover_ms = msBetween(pushed, start);
  last_times_.runtime_ms = last_runtime_ms_;
  last_times_.source_ms = input.source_ms;
  publish(makeSnapshot(true, stamp, &input, ran ? &frame : nullptr));
  last_runtime_ms_ = msBetween(processed, Clock::now());
}

void Runtime::Impl::finishFrame(const PassFrame& frame, double stamp) {
  if (frame.sends_command)
    send(mode_ == Mode::kPaused ? control::VelocityCommand{} : frame.command, stamp);
  if (frame.end == PassFrame::End::kComplete) {
    last_event_ = "repeat of route " + route_ + " complete";
    takeStoreErrors();
    pass_.reset();
    mode_ = Mode::kIdle;
    mode_seen_ = mode_;
    sendZero();
    endPass(OutcomeKind::kCompleted, StopCode::kNone, last_event_);
  } else if (frame.end == PassFrame::End::kStopped) {
    stopWith(frame.stop_code, frame.stop_reason);
  } else if (frame.turn_back && mode_ == Mode::kRepeating) {
    doTurnBack(TurnBack{frame.turn_back_reason});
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
  stopWith(StopCode::kWatchdog, why);
  publishEvent();
}

}  // namespace vtr::runtime
