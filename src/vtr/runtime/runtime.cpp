// The runtime's threads and hand-overs (runtime.hpp); what the processing thread does with
// frames and commands is in runtime_frames.cpp and runtime_commands.cpp.
#include "vtr/runtime/runtime.hpp"

#include <pthread.h>

#include <cmath>
#include <stdexcept>

#include "vtr/runtime/runtime_impl.hpp"

namespace vtr::runtime {
namespace {

std::chrono::duration<double> seconds(double s) { return std::chrono::duration<double>(s); }

void validate(const RuntimeConfig& c) {
  const auto check = [](bool ok, const char* what) {
    if (!ok) throw std::invalid_argument(std::string("runtime config: ") + what);
  };
  check(std::isfinite(c.watchdog_s) && c.watchdog_s >= 0.0, "watchdog_s must be >= 0");
  check(std::isfinite(c.fixed_frame_dt_s) && c.fixed_frame_dt_s >= 0.0,
        "fixed_frame_dt_s must be >= 0");
  check(std::isfinite(c.default_frame_dt_s) && c.default_frame_dt_s > 0.0,
        "default_frame_dt_s must be > 0");
  check(std::isfinite(c.max_frame_dt_s) && c.max_frame_dt_s >= c.default_frame_dt_s,
        "max_frame_dt_s must be >= default_frame_dt_s");
  check(std::isfinite(c.command_timeout_s) && c.command_timeout_s > 0.0,
        "command_timeout_s must be > 0");
  if (const auto e = validationError(c.sensor_faults))
    throw std::invalid_argument("runtime config: sensor_faults." + *e);
}

}  // namespace

Runtime::Impl::Impl(RuntimeSetup s)
    : setup(std::move(s)),
      stamps_(setup.config.runtime.sensor_faults.max_bad_stamps),
      health_(setup.config.runtime.sensor_faults) {
  validate(setup.config.runtime);
  factory =
      setup.factory
          ? setup.factory
          : std::shared_ptr<PassFactory>(makePipelineFactory(setup.rig, setup.T_v_c, setup.config));
  latest_ = makeSnapshot(false, 0.0);
  worker_ = std::thread([this] { run(); });
  pthread_setname_np(worker_.native_handle(), "vtr-runtime");
}

CommandResult Runtime::Impl::submit(const std::string& name, std::function<CommandResult()> command,
                                    bool run_even_if_late) {
  auto late = std::make_shared<std::atomic<bool>>(false);
  std::packaged_task<CommandResult()> task([this, name, command, late, run_even_if_late] {
    if (*late && !run_even_if_late)
      return CommandResult{false, name + ": answered too late", std::nullopt};
    CommandResult r = command();
    if (!r.accepted) last_refusal_ = name + " refused: " + r.reason;
    publishEvent();
    return r;
  });
  std::future<CommandResult> answer = task.get_future();
  if (std::this_thread::get_id() == worker_.get_id()) {  // from an inline observer or the sink
    task();
    return answer.get();
  }
  {
    const std::lock_guard lock(mutex_);
    if (quit_) return {false, name + " refused: the runtime is shutting down", std::nullopt};
    commands_.push_back(std::move(task));
  }
  wake_.notify_all();
  const double timeout = setup.config.runtime.command_timeout_s;
  if (answer.wait_for(seconds(timeout)) != std::future_status::ready) {
    *late = true;
    return {false,
            name + " refused: the processing thread did not answer within " +
                std::to_string(timeout) + " s",
            std::nullopt};
  }
  try {
    return answer.get();
  } catch (const std::future_error&) {
    return {false, name + " refused: the runtime is shutting down", std::nullopt};
  }
}

PushResult Runtime::Impl::push(StereoInput input) {
  std::unique_lock lock(mutex_);
  if (quit_) return PushResult::kShutDown;
  ++counters_.received;
  last_arrival_ = Clock::now();
  if (!std::isfinite(input.pair.stamp) ||
      (last_pushed_stamp_ && !(input.pair.stamp > *last_pushed_stamp_))) {
    ++counters_.rejected_stamps;
    const Mode mode = mode_seen_.load();
    const bool in_pass =
        mode == Mode::kTeaching || mode == Mode::kRepeating || mode == Mode::kPaused;
    if (in_pass)
      if (const auto why = stamps_.refused(input.pair.stamp, last_pushed_stamp_.value_or(NAN))) {
        queueStop(*why);
        lock.unlock();
        wake_.notify_all();
      }
    return PushResult::kRejectedStamp;
  }
  stamps_.accepted();
  if (setup.config.runtime.delivery == FrameDelivery::kEveryFrame) {
    const bool taken = taken_.wait_for(lock, seconds(setup.config.runtime.command_timeout_s),
                                       [this] { return !slot_ || quit_; });
    if (quit_) return PushResult::kShutDown;
    if (!taken) return PushResult::kTimedOut;
  }
  last_pushed_stamp_ = input.pair.stamp;
  PushResult result = PushResult::kAccepted;
  if (slot_) {
    ++counters_.dropped;
    result = PushResult::kReplacedWaiting;
  }
  slot_ = Pending{std::move(input), Clock::now()};
  lock.unlock();
  wake_.notify_all();
  return result;
}

void Runtime::Impl::queueStop(const std::string& why) {
  commands_.emplace_back([this, why] {
    if (!passRunning()) return CommandResult{false, "nothing to stop", std::nullopt};
    stopWith(why);
    publishEvent();
    return CommandResult{true, last_event_, std::nullopt};
  });
}

bool Runtime::Impl::flush(double timeout_s) {
  std::unique_lock lock(mutex_);
  return taken_.wait_for(lock, seconds(timeout_s),
                         [this] { return (!slot_ && !busy_ && commands_.empty()) || quit_; });
}

void Runtime::Impl::addObserver(std::shared_ptr<Observer> observer) {
  if (!observer) throw std::invalid_argument("Runtime::addObserver: null observer");
  const std::lock_guard lock(observers_mutex_);
  if (observer->wantsImages()) wants_images_ = true;
  if (observer->delivery() == ObserverDelivery::kLatest)
    observer_threads_.push_back(std::make_unique<ObserverThread>(std::move(observer)));
  else
    inline_observers_.push_back(std::move(observer));
}

void Runtime::Impl::run() {
  const double watchdog = setup.config.runtime.watchdog_s;
  const auto tick = seconds(watchdog > 0.0 ? std::min(0.05, watchdog / 4.0) : 0.2);
  for (;;) {
    std::packaged_task<CommandResult()> command;
    std::optional<Pending> frame;
    {
      std::unique_lock lock(mutex_);
      wake_.wait_for(lock, tick, [this] { return quit_ || !commands_.empty() || slot_; });
      if (quit_) break;
      if (!commands_.empty()) {
        command = std::move(commands_.front());
        commands_.pop_front();
        busy_ = true;  // flush() waits for it, as for a frame
      } else if (slot_) {
        frame = std::move(slot_);
        slot_.reset();
        busy_ = true;
        ++counters_.processed;
      }
    }
    taken_.notify_all();
    if (command.valid()) {
      command();
      {
        const std::lock_guard lock(mutex_);
        busy_ = false;
      }
      taken_.notify_all();
    }
    if (frame) {
      processFrame(frame->input, frame->pushed);
      {
        const std::lock_guard lock(mutex_);
        busy_ = false;
      }
      taken_.notify_all();
    }
    if (!command.valid() && !frame) checkWatchdog();
  }
  if (passRunning()) stopWith("the runtime shut down");
}

void Runtime::Impl::shutDown() {
  {
    const std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  taken_.notify_all();
  if (worker_.joinable()) worker_.join();
  const std::lock_guard lock(observers_mutex_);
  observer_threads_.clear();  // each delivers what waits, then joins
}

Runtime::Runtime(RuntimeSetup setup) : impl_(std::make_unique<Impl>(std::move(setup))) {}
Runtime::~Runtime() { impl_->shutDown(); }

CommandResult Runtime::startTeach(const TeachRequest& r) {
  return impl_->submit("start teach", [this, r] { return impl_->doStartTeach(r); });
}
CommandResult Runtime::endTeach() {
  return impl_->submit("end teach", [this] { return impl_->doEndTeach(); });
}
CommandResult Runtime::cancelTeach(bool discard) {
  return impl_->submit("cancel teach", [this, discard] { return impl_->doCancelTeach(discard); });
}
CommandResult Runtime::startRepeat(const RepeatRequest& r) {
  return impl_->submit("start repeat", [this, r] { return impl_->doStartRepeat(r); });
}
CommandResult Runtime::pause() {
  return impl_->submit(
      "pause", [this] { return impl_->doPause(); }, true);
}
CommandResult Runtime::resume() {
  return impl_->submit("resume", [this] { return impl_->doResume(); });
}
CommandResult Runtime::stop(const std::string& why) {
  return impl_->submit(
      "stop", [this, why] { return impl_->doStop(why); }, true);
}
PushResult Runtime::push(StereoInput input) { return impl_->push(std::move(input)); }
bool Runtime::flush(double timeout_s) { return impl_->flush(timeout_s); }
void Runtime::addObserver(std::shared_ptr<Observer> o) { impl_->addObserver(std::move(o)); }
SnapshotPtr Runtime::latest() const {
  const std::lock_guard lock(impl_->latest_mutex_);
  return impl_->latest_;
}
Mode Runtime::mode() const { return impl_->mode_seen_.load(); }
std::vector<std::string> Runtime::routes() const { return impl_->routes(); }
std::filesystem::path Runtime::routeFile(const std::string& route) const {
  return impl_->routeFile(route);
}

}  // namespace vtr::runtime
