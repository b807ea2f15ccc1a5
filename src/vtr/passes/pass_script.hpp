#pragma once
// What every pass script does with its session (session/session.hpp): let the frames flow
// until the pass is over, checking between frames for a stop from outside (a signal in the
// CLI: stop_check.hpp).
#include <functional>

#include "vtr/passes/stop_check.hpp"
#include "vtr/session/session.hpp"

namespace vtr::passes {

/// Runs the session's source until `go_on` returns false for a frame's snapshot (it is
/// called on the source thread after each frame) or the source ends; then the source is
/// halted. Throws runtime::Interrupted (the pass stopped with the reason) when `stop` was
/// requested, std::runtime_error when the source failed or stalled for 120 s.
void runPass(session::Session& session, const StopPtr& stop,
             std::function<bool(const runtime::Snapshot&)> go_on);

}  // namespace vtr::passes
