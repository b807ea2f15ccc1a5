#include "vtr/runtime/snapshot.hpp"

namespace vtr::runtime {

std::string_view toString(Mode mode) {
  switch (mode) {
    case Mode::kIdle:
      return "idle";
    case Mode::kTeaching:
      return "teaching";
    case Mode::kRepeating:
      return "repeating";
    case Mode::kPaused:
      return "paused";
    case Mode::kStopped:
      return "stopped";
  }
  return "unknown";
}

}  // namespace vtr::runtime
