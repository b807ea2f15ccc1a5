#include "vtr/passes/pass_script.hpp"

#include <atomic>
#include <memory>

namespace vtr::passes {

void runPass(session::Session& session, const StopPtr& stop,
             std::function<bool(const runtime::Snapshot&)> go_on) {
  auto interrupted = std::make_shared<std::atomic<bool>>(false);  // outlives a stalled frame
  session.setFrameHook([stop, interrupted, go_on](const runtime::Snapshot& s) {
    if (stop && stop->requested()) {
      *interrupted = true;
      return false;
    }
    return go_on(s);
  });
  struct ClearHook {
    session::Session& s;
    ~ClearHook() {
      s.halt(5.0);
      s.setFrameHook({});
    }
  } clear{session};
  session.run();
  session.waitUntilStopped(120.0);
  if (*interrupted) stopIfRequested(session.runtime(), stop);
}

}  // namespace vtr::passes
