#include "vtr/runtime/command.hpp"

namespace vtr::runtime {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};

}  // namespace

std::string_view commandName(const Command& command) {
  return std::visit(
      Overloaded{[](const TeachRequest&) { return "start teach"; },
                 [](const EndTeach&) { return "end teach"; },
                 [](const CancelTeach&) { return "cancel teach"; },
                 [](const RepeatRequest&) { return "start repeat"; },
                 [](const Pause&) { return "pause"; }, [](const Resume&) { return "resume"; },
                 [](const Stop&) { return "stop"; }, [](const TurnBack&) { return "turn back"; }},
      command);
}

std::string_view toString(Refusal code) {
  switch (code) {
    case Refusal::kNone:
      return "none";
    case Refusal::kBusy:
      return "busy";
    case Refusal::kNotTeaching:
      return "not_teaching";
    case Refusal::kNothingToPause:
      return "nothing_to_pause";
    case Refusal::kAlreadyPaused:
      return "already_paused";
    case Refusal::kNotPaused:
      return "not_paused";
    case Refusal::kNothingToStop:
      return "nothing_to_stop";
    case Refusal::kInvalidName:
      return "invalid_name";
    case Refusal::kNoSuchRoute:
      return "no_such_route";
    case Refusal::kRouteExists:
      return "route_exists";
    case Refusal::kMapUnusable:
      return "map_unusable";
    case Refusal::kSaveFailed:
      return "save_failed";
    case Refusal::kTimedOut:
      return "timed_out";
    case Refusal::kShuttingDown:
      return "shutting_down";
    case Refusal::kNotRepeating:
      return "not_repeating";
  }
  return "unknown";
}

CommandResult acceptedResult(std::string what, PassId pass) {
  CommandResult r;
  r.accepted = true;
  r.reason = std::move(what);
  r.pass = pass;
  return r;
}

CommandResult refusedResult(Refusal code, std::string why) {
  CommandResult r;
  r.code = code;
  r.reason = std::move(why);
  return r;
}

}  // namespace vtr::runtime
