#pragma once
// The one line `vtr teach` / `vtr repeat` end with when a signal stopped the pass: what the
// map store kept, read back from the closed store.
#include <string>

namespace vtr::cli {

/// "stopped by SIGTERM; map M keeps 3 finished submaps (state 'teaching': teach interrupted)"
std::string stoppedTeachLine(const std::string& why, const std::string& map, bool replacing);
/// "stopped by SIGTERM; map M: repeat pass 4 aborted ('stopped by SIGTERM'), 2 submap
/// experiences kept"
std::string stoppedRepeatLine(const std::string& why, const std::string& map, bool recording);

}  // namespace vtr::cli
