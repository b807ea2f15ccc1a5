#pragma once
// A command sink that keeps the last command sent, for a caller that reads it after each
// frame (the simulator's closed loop).
#include <mutex>

#include "vtr/runtime/observer.hpp"

namespace vtr::sources {

class LatestCommand final : public runtime::CommandSink {
 public:
  void send(const control::VelocityCommand& command, double) override {
    const std::lock_guard lock(mutex_);
    command_ = command;
  }
  control::VelocityCommand get() const {
    const std::lock_guard lock(mutex_);
    return command_;
  }

 private:
  mutable std::mutex mutex_;
  control::VelocityCommand command_;
};

}  // namespace vtr::sources
