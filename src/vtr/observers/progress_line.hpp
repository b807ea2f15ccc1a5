#pragma once
// A one-line progress report for long work on stderr: done/total, rate, time left.
#include <chrono>
#include <cstdio>
#include <string>

namespace vtr::observers {

class ProgressLine {
 public:
  ProgressLine(std::string label, std::size_t total)
      : label_(std::move(label)), total_(total), start_(Clock::now()), last_(start_) {}

  /// Reports `done` items; prints at most a few times a second (and at the end).
  void update(std::size_t done, const std::string& extra = "") {
    const auto now = Clock::now();
    if (done < total_ && now - last_ < std::chrono::milliseconds(250)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double rate = elapsed > 0 ? done / elapsed : 0.0;
    const double left = rate > 0 ? (total_ - done) / rate : 0.0;
    std::fprintf(stderr, "\r[%s] %zu/%zu  %.1f/s  %.0fs left  %s\033[K", label_.c_str(), done,
                 total_, rate, left, extra.c_str());
    if (done >= total_) std::fprintf(stderr, "\n");
    std::fflush(stderr);
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  std::size_t total_;
  Clock::time_point start_;
  Clock::time_point last_;
};

}  // namespace vtr::observers
