#pragma once
// Inside the runtime (runtime.hpp): the state shared between threads (under mutex_) and the
// state only the processing thread touches (below "processing thread only").
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <future>
#include <mutex>
#include <thread>

#include "vtr/runtime/observer_thread.hpp"
#include "vtr/runtime/runtime.hpp"

namespace vtr::runtime {

using Clock = std::chrono::steady_clock;

struct Runtime::Impl {
  explicit Impl(RuntimeSetup s);

  // Called from any thread.
  CommandResult submit(const std::string& name, std::function<CommandResult()> command,
                       bool run_even_if_late = false);
  PushResult push(StereoInput input);
  bool flush(double timeout_s);
  void addObserver(std::shared_ptr<Observer> observer);
  void shutDown();

  // Processing thread.
  void run();
  void processFrame(StereoInput& input, Clock::time_point pushed);
  /// Runs the sensor checks; false: the frame is skipped (or the pass stopped) with *fault.
  bool checkFrame(const StereoInput& input, std::string* fault);
  void queueStop(const std::string& why);  ///< under mutex_: a stop between frames
  void startPassChecks();
  void finishFrame(const PassFrame& frame, double stamp);
  void checkWatchdog();
  double frameDt(double stamp);
  void send(control::VelocityCommand command, double stamp);
  void sendZero() { send({}, last_stamp_.value_or(0.0)); }
  void stopWith(const std::string& why);
  void publish(const SnapshotPtr& snapshot);
  SnapshotPtr makeSnapshot(bool frame, double stamp) const;
  void publishEvent();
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
  CommandResult doStop(const std::string& why);
  std::filesystem::path routeFile(const std::string& route) const;
  std::vector<std::string> routes() const;

  RuntimeSetup setup;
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
  std::deque<std::packaged_task<CommandResult()>> commands_;
  bool busy_ = false;
  bool quit_ = false;
  Counters counters_;
  std::optional<double> last_pushed_stamp_;
  StampCheck stamps_;
  Clock::time_point last_arrival_ = Clock::now();

  std::mutex observers_mutex_;
  std::vector<std::shared_ptr<Observer>> inline_observers_;
  std::vector<std::unique_ptr<ObserverThread>> observer_threads_;
  std::atomic<bool> wants_images_{false};

  mutable std::mutex latest_mutex_;
  SnapshotPtr latest_;
  std::atomic<Mode> mode_seen_{Mode::kIdle};

  // Processing thread only.
  Mode mode_ = Mode::kIdle;
  Mode paused_from_ = Mode::kIdle;
  std::unique_ptr<Pass> pass_;
  std::string route_;
  std::string last_refusal_, stop_reason_, last_event_;
  std::optional<double> last_stamp_;
  bool restart_dt_ = true;
  SensorHealth health_;
  std::uint64_t skipped_since_used_ = 0;  ///< frames skipped since the last one the pass saw
  std::string frame_fault_;               ///< of the frame being published
  std::uint64_t sequence_ = 0;
  std::optional<RepeatState> last_repeat_;
  std::optional<TeachState> last_teach_;
  control::VelocityCommand last_sent_;
  StageTimes last_times_;
  double last_runtime_ms_ = 0.0;

  std::thread worker_;  ///< last: started once everything above exists
};

}  // namespace vtr::runtime
