#pragma once
// SIGINT and SIGTERM for the CLI (issue 11): main() blocks both in every thread before any
// starts and a thread of this object waits for them (sigtimedwait), so no work is done in a
// signal handler. A command that can stop cleanly (teach, repeat) arms it and hands the
// StopRequest to its driver:
//   first signal, armed      the request is set ("stopped by SIGTERM"): the driver stops the
//                            pass between frames (zero command, store closed) and main
//                            prints one line and exits 128 + signal (130, 143)
//   first signal, not armed  the default: the process ends by the signal
//   second signal, or the pass not stopped within force_exit_s: exit 128 + signal at once
#include <atomic>
#include <csignal>
#include <memory>
#include <string>
#include <thread>

#include "vtr/runtime/stop_request.hpp"

namespace vtr::cli {

class SignalStop {
 public:
  /// Blocks SIGINT and SIGTERM in the calling thread (and the threads it starts from now on)
  /// and starts the waiting thread. Construct first in main().
  explicit SignalStop(double force_exit_s = 4.5);
  /// Joins the waiting thread; signals stay blocked (the process is ending).
  ~SignalStop();
  SignalStop(const SignalStop&) = delete;
  SignalStop& operator=(const SignalStop&) = delete;

  /// The request the next signal sets instead of ending the process.
  std::shared_ptr<const runtime::StopRequest> arm();
  /// The signal received (SIGINT, SIGTERM), 0 if none.
  int received() const { return received_.load(); }
  /// main() is printing its last line: a forced exit now would cut it.
  void finishing() { finishing_ = true; }

  static std::string name(int signal);

 private:
  void wait();
  void onSignal(int signal);

  double force_exit_s_;
  std::shared_ptr<runtime::StopRequest> request_;
  std::atomic<bool> armed_{false}, quit_{false}, finishing_{false};
  std::atomic<int> received_{0};
  std::thread thread_;
};

}  // namespace vtr::cli
