#include "signal_stop.hpp"

#include <pthread.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <ctime>

namespace vtr::cli {
namespace {

sigset_t stopSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

/// The default action of `signal`: the process ends by it, as if nothing had blocked it.
[[noreturn]] void endBy(int signal) {
  std::signal(signal, SIG_DFL);
  sigset_t one;
  sigemptyset(&one);
  sigaddset(&one, signal);
  pthread_sigmask(SIG_UNBLOCK, &one, nullptr);
  raise(signal);
  _exit(128 + signal);  // not reached
}

[[noreturn]] void exitAtOnce(int signal, const char* why) {
  std::fprintf(stderr, "\nvtr: %s: exiting at once (the map store as a killed process leaves it)\n",
               why);
  std::fflush(stderr);
  _exit(128 + signal);
}

}  // namespace

SignalStop::SignalStop(double force_exit_s)
    : force_exit_s_(force_exit_s), request_(std::make_shared<runtime::StopRequest>()) {
  const sigset_t set = stopSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  sigset_t wake;  // SIGUSR2 blocked in the waiting thread from its start, and only there
  sigemptyset(&wake);
  sigaddset(&wake, SIGUSR2);
  pthread_sigmask(SIG_BLOCK, &wake, nullptr);
  thread_ = std::thread([this] { wait(); });
  pthread_sigmask(SIG_UNBLOCK, &wake, nullptr);
  pthread_setname_np(thread_.native_handle(), "vtr-signals");
}

SignalStop::~SignalStop() {
  quit_ = true;
  if (!thread_.joinable()) return;
  pthread_kill(thread_.native_handle(), SIGUSR2);  // wakes it (blocked there, waited for)
  thread_.join();
}

std::shared_ptr<const runtime::StopRequest> SignalStop::arm() {
  armed_ = true;
  return request_;
}

std::string SignalStop::name(int signal) {
  return signal == SIGINT ? "SIGINT" : signal == SIGTERM ? "SIGTERM" : std::to_string(signal);
}

void SignalStop::wait() {
  sigset_t set = stopSignals();
  sigaddset(&set, SIGUSR2);             // the destructor's wake-up
  const timespec tick{0, 100'000'000};  // 0.1 s: how soon quit_ and the deadline are seen
  std::chrono::steady_clock::time_point deadline{};
  while (!quit_) {
    const int signal = sigtimedwait(&set, nullptr, &tick);
    if (signal == SIGUSR2) continue;
    const int first = received_.load();
    if (signal > 0 && first == 0) {
      onSignal(signal);
      deadline = std::chrono::steady_clock::now() +
                 std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                     std::chrono::duration<double>(force_exit_s_));
    } else if (signal > 0 && !finishing_) {
      exitAtOnce(first, ("second signal (" + name(signal) + ") while stopping").c_str());
    } else if (first != 0 && !finishing_ && std::chrono::steady_clock::now() > deadline) {
      char why[96];
      std::snprintf(why, sizeof why, "the pass did not stop within %.1f s of %s", force_exit_s_,
                    name(first).c_str());
      exitAtOnce(first, why);
    }
  }
}

void SignalStop::onSignal(int signal) {
  if (!armed_) endBy(signal);
  received_ = signal;
  request_->request("stopped by " + name(signal));
}

}  // namespace vtr::cli
