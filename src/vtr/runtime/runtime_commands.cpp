// The runtime's commands (runtime.hpp), executed on its processing thread between frames:
// each checks that it fits the mode and refuses with a code and a reason when it does not.
#include <algorithm>
#include <cstdio>

#include "vtr/navigation/repeat_pipeline.hpp"
#include "vtr/runtime/route_name.hpp"
#include "vtr/runtime/runtime_impl.hpp"

namespace vtr::runtime {
namespace {

template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};

std::string modeText(Mode mode) { return " (mode " + std::string(toString(mode)) + ")"; }

}  // namespace

CommandResult Runtime::Impl::dispatch(const Command& command) {
  CommandResult r =
      std::visit(Overloaded{[this](const TeachRequest& c) { return doStartTeach(c); },
                            [this](const EndTeach&) { return doEndTeach(); },
                            [this](const CancelTeach& c) { return doCancelTeach(c.discard); },
                            [this](const RepeatRequest& c) { return doStartRepeat(c); },
                            [this](const Pause&) { return doPause(); },
                            [this](const Resume&) { return doResume(); },
                            [this](const Stop& c) { return doStop(c); },
                            [this](const TurnBack& c) { return doTurnBack(c); }},
                 command);
  if (!r.accepted)
    last_refusal_ = RefusalRecord{std::string(commandName(command)), r.code, r.reason};
  return r;
}

std::vector<std::string> Runtime::Impl::routes() const {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(setup.maps, ec)) {
    const std::string name = entry.path().stem().string();
    if (entry.path().extension() == ".vtrmap" && !routeNameError(name)) names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

std::string Runtime::Impl::busyReason() const {
  const std::string on = " route " + route_ + " (pass " + std::to_string(pass_id_.value) + ")";
  if (mode_ == Mode::kTeaching) return "teaching" + on + ": end or cancel the teach first";
  if (mode_ == Mode::kRepeating) return "repeating" + on + ": stop the repeat first";
  return "a pass on" + on + " is paused: stop it first";
}

PassId Runtime::Impl::beginPass(PassKind kind, const std::string& route) {
  pass_id_ = PassId{++passes_started_};
  pass_kind_ = kind;
  tally_ = PassTally(kind);
  route_ = route;
  repeat_frame_.reset();
  teach_frame_.reset();
  stop_reason_.clear();
  stop_code_ = StopCode::kNone;
  restart_dt_ = true;
  startPassChecks();
  return pass_id_;
}

CommandResult Runtime::Impl::doStartTeach(const TeachRequest& request) {
  if (passRunning()) return refusedResult(Refusal::kBusy, busyReason());
  if (const auto error = routeNameError(request.route))
    return refusedResult(Refusal::kInvalidName, *error);
  if (!std::filesystem::is_directory(setup.maps))
    return refusedResult(Refusal::kMapUnusable,
                         "the map folder " + setup.maps.string() + " does not exist");
  const std::filesystem::path file = routeFileIn(setup.maps, request.route);
  if (!request.replace && std::filesystem::exists(file))
    return refusedResult(Refusal::kRouteExists, "route '" + request.route + "' exists (" +
                                                    file.string() +
                                                    "): teach with replace to overwrite it");
  std::unique_ptr<Pass> pass;
  try {
    pass = factory->makeTeach(request, file);
  } catch (const std::exception& e) {
    return refusedResult(Refusal::kMapUnusable, e.what());
  }
  pass_ = std::move(pass);
  mode_ = Mode::kTeaching;
  const PassId id = beginPass(PassKind::kTeach, request.route);
  last_event_ = "teaching route " + route_ + " into " + file.string();
  return acceptedResult(last_event_, id);
}

CommandResult Runtime::Impl::doEndTeach() {
  if (passKind() != Mode::kTeaching)
    return refusedResult(Refusal::kNotTeaching, "not teaching" + modeText(mode_));
  const PassId id = pass_id_;
  CommandResult r = acceptedResult({}, id);
  try {
    r.reason = pass_->finish(r.teach);
  } catch (const std::exception& e) {
    stopWith(StopCode::kError, std::string("saving the route failed: ") + e.what());
    return refusedResult(Refusal::kSaveFailed, stop_reason_);
  }
  if (r.teach) {  // frames the pass never saw: counted, said
    const SensorFaultCounts faults = health_.counts();
    r.teach->skipped_frames = faults.skipped();
    if (faults.any()) r.teach->skipped = describe(faults);
  }
  pass_.reset();
  mode_ = Mode::kIdle;
  last_event_ = "teach of route " + route_ + ": " + r.reason;
  endPass(OutcomeKind::kCompleted, StopCode::kNone, last_event_);
  return r;
}

CommandResult Runtime::Impl::doCancelTeach(bool discard) {
  if (passKind() != Mode::kTeaching)
    return refusedResult(Refusal::kNotTeaching, "not teaching" + modeText(mode_));
  const PassId id = pass_id_;
  std::string what;
  try {
    what = pass_->abandon(discard);
  } catch (const std::exception& e) {
    what = std::string("cancelling failed: ") + e.what();
  }
  pass_.reset();
  mode_ = Mode::kIdle;
  last_event_ = "route " + route_ + ": " + what;
  endPass(OutcomeKind::kCancelled, StopCode::kNone, last_event_);
  return acceptedResult(last_event_, id);
}

CommandResult Runtime::Impl::doStartRepeat(const RepeatRequest& request) {
  if (passRunning()) return refusedResult(Refusal::kBusy, busyReason());
  if (const auto error = routeNameError(request.route))
    return refusedResult(Refusal::kInvalidName, *error);
  const std::filesystem::path file = routeFileIn(setup.maps, request.route);
  if (!std::filesystem::exists(file)) {
    std::string known;
    for (const std::string& r : routes()) known += (known.empty() ? "" : ", ") + r;
    return refusedResult(Refusal::kNoSuchRoute,
                         "no route '" + request.route + "' (" + file.string() + " does not exist" +
                             (known.empty() ? "" : "; routes: " + known) + ")");
  }
  std::unique_ptr<Pass> pass;
  try {
    pass = factory->makeRepeat(request, file);
  } catch (const std::exception& e) {
    return refusedResult(Refusal::kMapUnusable, e.what());
  }
  pass_ = std::move(pass);
  mode_ = Mode::kRepeating;
  repeat_request_ = request;
  const PassId id = beginPass(PassKind::kRepeat, request.route);
  resetArrival();
  sendZero();
  last_event_ = "repeating route " + route_ + (request.reverse ? " in reverse" : "");
  return acceptedResult(last_event_, id);
}

CommandResult Runtime::Impl::doPause() {
  if (mode_ == Mode::kPaused) return refusedResult(Refusal::kAlreadyPaused, "already paused");
  if (!passRunning())
    return refusedResult(Refusal::kNothingToPause, "nothing to pause" + modeText(mode_));
  pass_->setHold(true);
  paused_from_ = mode_;
  mode_ = Mode::kPaused;
  if (paused_from_ == Mode::kRepeating) sendZero();
  last_event_ = "paused";
  return acceptedResult(last_event_, pass_id_);
}

CommandResult Runtime::Impl::doResume() {
  if (mode_ != Mode::kPaused)
    return refusedResult(Refusal::kNotPaused, "not paused" + modeText(mode_));
  pass_->setHold(false);
  mode_ = paused_from_;
  restart_dt_ = true;
  resetArrival();
  last_event_ = "resumed";
  return acceptedResult(last_event_, pass_id_);
}

CommandResult Runtime::Impl::doStop(const Stop& stop) {
  if (!passRunning())
    return refusedResult(Refusal::kNothingToStop, "nothing to stop" + modeText(mode_));
  const PassId id = pass_id_;
  stopWith(stop.code, stop.why);
  return acceptedResult(last_event_, id);
}

CommandResult Runtime::Impl::doTurnBack(const TurnBack& turn) {
  if (mode_ != Mode::kRepeating)
    return refusedResult(Refusal::kNotRepeating, "no repeat is driving" + modeText(mode_));
  if (!repeat_frame_ || repeat_frame_->starting)
    return refusedResult(Refusal::kNotRepeating,
                         "the repeat is still localizing its start: stop it instead");
  const navigation::RepeatFrame here = *repeat_frame_;
  RepeatRequest back = repeat_request_;
  back.reverse = !back.reverse;
  back.start = {};
  back.start.distance_m = here.route_to_go;  // the distance left is the way back, reversed
  back.label = repeat_request_.label.empty() ? "turned back" : repeat_request_.label + " (back)";
  char at[160];
  std::snprintf(at, sizeof at, " at %.1f m of %.1f m", here.route_distance,
                here.route_distance + here.route_to_go);
  const std::string why = turn.why + at;
  stopWith(StopCode::kTurnedBack, why);
  CommandResult r = doStartRepeat(back);
  if (!r) {  // stays stopped, saying why the way back could not begin
    stop_reason_ = why + "; the repeat back could not start: " + r.reason;
    last_event_ = "stopped: " + stop_reason_;
    return r;
  }
  last_event_ =
      why + ": repeating route " + route_ + (back.reverse ? " in reverse" : "") + " from there";
  r.reason = last_event_;
  return r;
}

}  // namespace vtr::runtime
