// The runtime's threads and hand-overs (runtime.hpp): commands and frames into the processing
// thread, and the bounded shutdown. What the processing thread does with frames and commands
// is in runtime_frames.cpp and runtime_commands.cpp; snapshots and observers in
// runtime_publish.cpp.
#include "vtr/runtime/runtime.hpp"

#include <cmath>
#include <cstdio>
#include <future>
#include <stdexcept>

#include "vtr/runtime/route_name.hpp"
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
  check(std::isfinite(c.shutdown_timeout_s) && c.shutdown_timeout_s > 0.0,
        "shutdown_timeout_s must be > 0");
  if (const auto e = validationError(c.sensor_faults))
    throw std::invalid_argument("runtime config: sensor_faults." + *e);
}

bool urgent(const Command& c) {
  return std::holds_alternative<Stop>(c) || std::holds_alternative<Pause>(c);
}

std::string secondsText(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", s);
  return text;
}

}  // namespace

Runtime::Impl::Impl(RuntimeSetup s)
    : setup(std::move(s)),
      preload_(std::make_shared<TaskWorker>("vtr-preload")),
      stamps_(setup.config.runtime.sensor_faults.max_bad_stamps),
      health_(setup.config.runtime.sensor_faults) {
  validate(setup.config.runtime);
  factory = setup.factory ? setup.factory
                          : std::shared_ptr<PassFactory>(makePipelineFactory(
                                setup.rig, setup.T_v_c, setup.config, preload_->executor()));
  latest_ = makeSnapshot(false, 0.0);
}

void Runtime::Impl::start() {
  worker_.emplace("vtr-runtime", [self = shared_from_this()] { self->run(); });
}

std::shared_ptr<CommandTicket> Runtime::Impl::enqueue(
    Command command, std::function<void(const CommandResult&)> done) {
  auto ticket = std::make_shared<CommandTicket>();
  ticket->urgent = urgent(command);
  ticket->command = std::move(command);
  ticket->done = std::move(done);
  ticket->deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        seconds(setup.config.runtime.command_timeout_s));
  {
    const std::lock_guard lock(mutex_);
    if (quit_) return nullptr;
    if (ticket->urgent) {  // before every command that is not urgent, after those that are
      auto at = commands_.begin();
      while (at != commands_.end() && (*at)->urgent) ++at;
      commands_.insert(at, ticket);
    } else {
      commands_.push_back(ticket);
    }
  }
  wake_.notify_all();
  return ticket;
}

CommandResult Runtime::Impl::execute(const Command& command) {
  const std::string name(commandName(command));
  if (worker_ && worker_->isCurrent()) {  // from an inline observer or the sink
    const CommandResult r = dispatch(command);
    publishEvent();
    return r;
  }
  auto answer = std::make_shared<std::promise<CommandResult>>();
  std::future<CommandResult> result = answer->get_future();
  const auto ticket = enqueue(command, [answer](const CommandResult& r) { answer->set_value(r); });
  if (!ticket)
    return refusedResult(Refusal::kShuttingDown, name + " refused: the runtime is shutting down");
  const double timeout = setup.config.runtime.command_timeout_s;
  if (result.wait_for(seconds(timeout)) == std::future_status::ready) return result.get();
  if (ticket->urgent) {
    CommandResult r = acceptedResult(name +
                                     " pending: the processing thread is busy; it runs "
                                     "before the next frame");
    r.pending = true;
    return r;
  }
  int queued = CommandTicket::kQueued;
  if (ticket->state.compare_exchange_strong(queued, CommandTicket::kExpired))
    return refusedResult(Refusal::kTimedOut,
                         name + " refused: the processing thread did not take it within " +
                             secondsText(timeout) + "; it will not run");
  // Begun in time: it runs to its end, and that is its answer (given before the observers
  // hear of it, so only the command itself is waited for).
  while (result.wait_for(seconds(1.0)) != std::future_status::ready) {
    const std::lock_guard lock(mutex_);
    if (quit_) break;
  }
  if (result.wait_for(seconds(setup.config.runtime.shutdown_timeout_s)) ==
      std::future_status::ready)
    return result.get();
  return refusedResult(Refusal::kShuttingDown,
                       name + ": the runtime shut down before the command had finished");
}

PushResult Runtime::Impl::push(StereoInput input) {
  std::unique_lock lock(mutex_);
  if (quit_) return PushResult::kShutDown;
  ++counters_.received;
  last_arrival_ = Clock::now();
  const double stamp = input.pair.stamp;
  if (!std::isfinite(stamp) || (last_pushed_stamp_ && !(stamp > *last_pushed_stamp_))) {
    ++counters_.rejected_stamps;
    const Mode mode = mode_seen_.load();
    const bool in_pass =
        mode == Mode::kTeaching || mode == Mode::kRepeating || mode == Mode::kPaused;
    if (in_pass)
      if (const auto why = stamps_.refused(stamp, last_pushed_stamp_.value_or(NAN))) {
        queueStop(*why, StopCode::kSensorFault);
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
  last_pushed_stamp_ = stamp;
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

void Runtime::Impl::queueStop(const std::string& why, StopCode code) {
  auto ticket = std::make_shared<CommandTicket>();
  ticket->urgent = true;
  ticket->command = Stop{why, code};
  ticket->done = [](const CommandResult&) {};
  commands_.push_front(std::move(ticket));
}

bool Runtime::Impl::flush(double timeout_s) {
  std::unique_lock lock(mutex_);
  return taken_.wait_for(lock, seconds(timeout_s),
                         [this] { return (!slot_ && !busy_ && commands_.empty()) || quit_; });
}

void Runtime::Impl::run() {
  const double watchdog = setup.config.runtime.watchdog_s;
  const auto tick = seconds(watchdog > 0.0 ? std::min(0.05, watchdog / 4.0) : 0.2);
  for (;;) {
    std::shared_ptr<CommandTicket> command;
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
    if (command) runTicket(*command);
    if (frame) processFrame(frame->input, frame->pushed);
    if (command || frame) {
      {
        const std::lock_guard lock(mutex_);
        busy_ = false;
      }
      taken_.notify_all();
    }
    if (!command && !frame) checkWatchdog();
  }
  if (passRunning()) {
    stopWith(StopCode::kShutdown, "the runtime shut down");
    publishEvent();
  }
}

void Runtime::Impl::runTicket(CommandTicket& ticket) {
  const std::string name(commandName(ticket.command));
  int queued = CommandTicket::kQueued;
  const bool late = !ticket.urgent && Clock::now() > ticket.deadline;
  if (late || !ticket.state.compare_exchange_strong(queued, CommandTicket::kRunning)) {
    ticket.state = CommandTicket::kExpired;
    const CommandResult r = refusedResult(
        Refusal::kTimedOut, name + " refused: the processing thread took it too late (after " +
                                secondsText(setup.config.runtime.command_timeout_s) +
                                "); it did not run");
    last_refusal_ = RefusalRecord{name, r.code, r.reason};
    const SnapshotPtr after = makeSnapshot(false, last_stamp_.value_or(0.0));
    setLatest(after);
    ticket.done(r);
    deliver(after);
    return;
  }
  const CommandResult r = dispatch(ticket.command);
  const SnapshotPtr after = makeSnapshot(false, last_stamp_.value_or(0.0));
  setLatest(after);  // latest() and mode() as the answer says
  ticket.done(r);    // the answer before the observers: a slow one must not hold the caller
  deliver(after);
}

void Runtime::Impl::shutDown() {
  {
    const std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  taken_.notify_all();
  const double limit = setup.config.runtime.shutdown_timeout_s;
  if (worker_ && !worker_->joinFor(seconds(limit)))
    std::fprintf(stderr,
                 "vtr: the processing thread did not stop within %.1f s (an observer or the "
                 "command sink blocked?); left to end on its own\n",
                 limit);
  std::deque<std::shared_ptr<CommandTicket>> left;
  {
    const std::lock_guard lock(mutex_);
    left.swap(commands_);
  }
  for (const auto& ticket : left) {
    int queued = CommandTicket::kQueued;
    if (ticket->state.compare_exchange_strong(queued, CommandTicket::kExpired))
      ticket->done(refusedResult(
          Refusal::kShuttingDown,
          std::string(commandName(ticket->command)) + " refused: the runtime is shutting down"));
  }
  std::vector<ObserverEntry> observers;
  {
    const std::lock_guard lock(observers_mutex_);
    observers.swap(observers_);
  }
  for (ObserverEntry& e : observers)
    if (e.thread) e.thread->requestStop();
  const auto deadline = Clock::now() + std::chrono::milliseconds(400);  // they deliver what waits
  for (ObserverEntry& e : observers)
    if (e.thread) {
      const auto left_s =
          std::max(0.0, std::chrono::duration<double>(deadline - Clock::now()).count());
      if (!e.thread->joinFor(seconds(left_s)))
        std::fprintf(stderr, "vtr: an observer did not return in time; left to end on its own\n");
    }
  preload_->stop(seconds(0.3));
}

Runtime::Runtime(RuntimeSetup setup) : impl_(std::make_shared<Impl>(std::move(setup))) {
  impl_->start();
}
Runtime::~Runtime() { impl_->shutDown(); }

CommandResult Runtime::execute(const Command& command) { return impl_->execute(command); }

void Runtime::submit(Command command, std::function<void(const CommandResult&)> done) {
  const std::string name(commandName(command));
  if (!impl_->enqueue(std::move(command), done))
    done(refusedResult(Refusal::kShuttingDown, name + " refused: the runtime is shutting down"));
}

PushResult Runtime::push(StereoInput input) { return impl_->push(std::move(input)); }
bool Runtime::flush(double timeout_s) { return impl_->flush(timeout_s); }
ObserverId Runtime::addObserver(std::shared_ptr<Observer> o) {
  return impl_->addObserver(std::move(o));
}
bool Runtime::removeObserver(ObserverId id) { return impl_->removeObserver(id); }
SnapshotPtr Runtime::latest() const {
  const std::lock_guard lock(impl_->latest_mutex_);
  return impl_->latest_;
}
Mode Runtime::mode() const { return impl_->mode_seen_.load(); }
const std::filesystem::path& Runtime::maps() const { return impl_->setup.maps; }
std::vector<std::string> Runtime::routes() const { return impl_->routes(); }
std::filesystem::path Runtime::routeFile(const std::string& name) const {
  return routeFileIn(impl_->setup.maps, name);
}

}  // namespace vtr::runtime
