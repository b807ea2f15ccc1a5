#pragma once
// The pass scripts' answer to a StopRequest (runtime/stop_request.hpp), checked between frames.
#include <memory>

#include "vtr/runtime/runtime.hpp"
#include "vtr/runtime/stop_request.hpp"

namespace vtr::passes {

using StopPtr = std::shared_ptr<const runtime::StopRequest>;

/// When `stop` is requested: stops the pass on `rt` with its reason (zero command; a teach
/// keeps its finished submaps, the route marked unfinished; a repeat aborts its pass in the
/// store, keeping the experiences of the submaps it finished) and throws runtime::Interrupted
/// with the reason. The store is closed when this returns by throwing.
inline void stopIfRequested(runtime::Runtime& rt, const StopPtr& stop) {
  if (!stop || !stop->requested()) return;
  const std::string why = stop->reason();
  rt.stop(why);
  throw runtime::Interrupted(why);
}

}  // namespace vtr::passes
