#pragma once
// Inside the runtime (runtime.hpp): the state shared between threads (under mutex_ or
// observers_mutex_) and the state only the processing thread touches (below "processing
// thread only"). The processing thread holds a shared_ptr to this Impl, so a thread that
// shutdown gave up on still finds everything it uses.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>

#include "vtr/runtime/bounded_thread.hpp"
#include "vtr/runtime/observer_thread.hpp"
#include "vtr/runtime/pass_tally.hpp"
#include "vtr/runtime/runtime.hpp"
#include "vtr/runtime/task_worker.hpp"

namespace vtr::runtime {

using Clock = std::chrono::steady_clock;

/// A queued command and who waits for its answer. It runs only if the processing thread
/// moves it from kQueued to kRunning before a waiter that gave up moves it to kExpired.
struct CommandTicket {
  enum State { kQueued, kRunning, kExpired };
  Command command;
  std::function<void(const CommandResult&)> done;
  Clock::time_point deadline;
  bool urgent = false;  ///< stop and pause: first in the queue, never expire
  std::atomic<int> state{kQueued};
};

struct ObserverEntry {
  ObserverId id;
  std::shared_ptr<Observer> observer;      ///< kInline
  std::unique_ptr<ObserverThread> thread;  ///< kLatest
};

struct Runtime::Impl : std::enable_shared_from_this<Runtime::Impl> {
  explicit Impl(RuntimeSetup s);
  void start();  ///< the processing thread (needs shared_from_this)

  // Called from any thread.
  CommandResult execute(const Command& command);
  std::shared_ptr<CommandTicket> enqueue(Command command,
                                         std::function<void(const CommandResult&)> done);
  PushResult push(StereoInput input);
  bool flush(double timeout_s);
  ObserverId addObserver(std::shared_ptr<Observer> observer);
  bool removeObserver(ObserverId id);
  void shutDown();

  // Processing thread.
  void run();
  void runTicket(CommandTicket& ticket);
  CommandResult dispatch(const Command& command);
  void processFrame(StereoInput& input, Clock::time_point pushed);
  /// Runs the sensor checks; false: the frame is skipped (or the pass stopped) with *fault.
  bool checkFrame(const StereoInput& input, std::string* fault);
  void queueStop(const std::string& why, StopCode code);  ///< under mutex_: a stop between frames
  void startPassChecks();
  void finishFrame(const PassFrame& frame, double stamp);
  void checkWatchdog();
  double frameDt(double stamp);
  void send(control::VelocityCommand command, double stamp);
  void sendZero() { send({}, last_stamp_.value_or(0.0)); }
  void stopWith(StopCode code, const std::string& why);
  PassId beginPass(PassKind kind, const std::string& route);
  /// The pass ends: its outcome is kept and told to the observers after the next snapshot.
  void endPass(OutcomeKind outcome, StopCode code, const std::string& reason);
  /// The ending pass's store errors, kept for its outcome (before pass_ is let go).
  void takeStoreErrors();
  SnapshotPtr makeSnapshot(bool frame, double stamp, const StereoInput* input = nullptr,
                           const PassFrame* pass_frame = nullptr);
  void publish(const SnapshotPtr& snapshot);  ///< setLatest, then deliver
  void setLatest(const SnapshotPtr& snapshot);
  void deliver(const SnapshotPtr& snapshot);  ///< to the observers, then a pending outcome
  void publishEvent();
  void deliverOutcome(const PassOutcome& outcome);
  void resetArrival();
  bool passRunning() const {
    return mode_ == Mode::kTeaching || mode_ == Mode::kRepeating || mode_ == Mode::kPaused;
  }
  Mode passKind() const { return mode_ == Mode::kPaused ? paused_from_ : mode_; }
  std::string busyReason() const;

  // Commands, executed on the processing thread.
  CommandResult doStartTeach(const TeachRequest& request);
  CommandResult doEndTeach();
  CommandResult doCancelTeach(bool discard);
  CommandResult doStartRepeat(const RepeatRequest& request);
  CommandResult doPause();
  CommandResult doResume();
  CommandResult doStop(const Stop& stop);
  CommandResult doTurnBack(const TurnBack& turn);
  std::vector<std::string> routes() const;

  RuntimeSetup setup;
  std::shared_ptr<TaskWorker> preload_;  ///< the repeat's submap preloads
  std::shared_ptr<PassFactory> factory;

  // Shared, under mutex_.
  std::mutex mutex_;
  std::condition_variable wake_;   ///< the processing thread: a command, a frame, quit
  std::condition_variable taken_;  ///< push (kEveryFrame) and flush: a frame taken or done
  struct Pending {
    StereoInput input;
    Clock::time_point pushed;
  };
  std::optional<Pending> slot_;
  std::deque<std::shared_ptr<CommandTicket>> commands_;
  bool busy_ = false;
  bool quit_ = false;
  Counters counters_;
  std::optional<double> last_pushed_stamp_;
  StampCheck stamps_;
  Clock::time_point last_arrival_ = Clock::now();

  std::mutex observers_mutex_;
  std::vector<ObserverEntry> observers_;
  std::uint64_t next_observer_ = 1;
  std::atomic<bool> wants_images_{false};
  /// Inline observers being called (depth: an observer's command delivers again), so that
  /// removeObserver can wait for the round to end.
  std::mutex delivery_mutex_;
  std::condition_variable delivery_done_;
  int delivery_depth_ = 0;
  std::uint64_t delivery_rounds_ = 0;
  void beginDelivery();
  void endDelivery();

  mutable std::mutex latest_mutex_;
  SnapshotPtr latest_;
  std::atomic<Mode> mode_seen_{Mode::kIdle};

  // Processing thread only.
  Mode mode_ = Mode::kIdle;
  Mode paused_from_ = Mode::kIdle;
  std::unique_ptr<Pass> pass_;
  std::string route_;
  RepeatRequest repeat_request_;  ///< of the repeat running (what a turn back reverses)
  PassId pass_id_;                ///< the pass running (0: none)
  PassKind pass_kind_ = PassKind::kRepeat;
  std::uint64_t passes_started_ = 0;
  PassTally tally_;
  std::vector<std::string> store_errors_;  ///< of the pass ending now (takeStoreErrors)
  std::shared_ptr<const navigation::RepeatFrame> repeat_frame_;  ///< this pass's latest
  std::shared_ptr<const navigation::TeachFrame> teach_frame_;
  std::shared_ptr<const PassOutcome> last_outcome_;
  std::optional<PassOutcome> outcome_to_tell_;
  std::optional<RefusalRecord> last_refusal_;
  std::string stop_reason_, last_event_;
  StopCode stop_code_ = StopCode::kNone;
  std::optional<double> last_stamp_;
  bool restart_dt_ = true;
  SensorHealth health_;
  std::uint64_t skipped_since_used_ = 0;  ///< frames skipped since the last one the pass saw
  std::string frame_fault_;               ///< of the frame being published
  std::uint64_t sequence_ = 0;
  control::VelocityCommand last_sent_;
  StageTimes last_times_;
  double last_runtime_ms_ = 0.0;

  std::optional<BoundedThread> worker_;  ///< the processing thread, started last (start())
};

}  // namespace vtr::runtime
