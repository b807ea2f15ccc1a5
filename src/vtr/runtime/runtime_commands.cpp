// The runtime's commands (runtime.hpp), executed on its processing thread between frames:
// each checks that it fits the mode and refuses with a reason when it does not.
#include <algorithm>

#include "vtr/runtime/runtime_impl.hpp"

namespace vtr::runtime {
namespace {

CommandResult refused(std::string why) { return {false, std::move(why), std::nullopt}; }
CommandResult accepted(std::string what) { return {true, std::move(what), std::nullopt}; }

bool validRouteName(const std::string& name) {
  return !name.empty() && name.size() <= 200 &&
         std::all_of(name.begin(), name.end(),
                     [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' ||
                              c == '.';
                     }) &&
         name != "." && name != "..";
}

}  // namespace

std::filesystem::path Runtime::Impl::routeFile(const std::string& route) const {
  const std::filesystem::path as_path(route);
  if (as_path.extension() == ".vtrmap" || as_path.has_parent_path()) return as_path;
  return setup.maps / (route + ".vtrmap");
}

std::vector<std::string> Runtime::Impl::routes() const {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(setup.maps, ec))
    if (entry.path().extension() == ".vtrmap") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string Runtime::Impl::busyReason() const {
  const std::string on = " route " + route_;
  if (mode_ == Mode::kTeaching) return "teaching" + on + ": end or cancel the teach first";
  if (mode_ == Mode::kRepeating) return "repeating" + on + ": stop the repeat first";
  return "a pass on" + on + " is paused: stop it first";
}

CommandResult Runtime::Impl::doStartTeach(const TeachRequest& request) {
  if (passRunning()) return refused(busyReason());
  const std::filesystem::path as_path(request.route);
  if (!as_path.has_parent_path() && as_path.extension() != ".vtrmap" &&
      !validRouteName(request.route))
    return refused("route name '" + request.route +
                   "' is not valid (letters, digits, '-', '_', '.')");
  const std::filesystem::path file = routeFile(request.route);
  if (!file.parent_path().empty() && !std::filesystem::is_directory(file.parent_path()))
    return refused("map folder " + file.parent_path().string() + " does not exist");
  try {
    pass_ = factory->makeTeach(request, file);
  } catch (const std::exception& e) {
    return refused(e.what());
  }
  mode_ = Mode::kTeaching;
  startPassChecks();
  route_ = request.route;
  stop_reason_.clear();
  last_repeat_.reset();
  last_teach_.reset();
  restart_dt_ = true;
  last_event_ = "teaching route " + route_ + " into " + file.string();
  return accepted(last_event_);
}

CommandResult Runtime::Impl::doEndTeach() {
  if (passKind() != Mode::kTeaching)
    return refused("not teaching (mode " + std::string(toString(mode_)) + ")");
  CommandResult r{true, {}, std::nullopt};
  try {
    r.reason = pass_->finish(r.teach);
  } catch (const std::exception& e) {
    stopWith(std::string("saving the route failed: ") + e.what());
    return refused(stop_reason_);
  }
  pass_.reset();
  mode_ = Mode::kIdle;
  last_event_ = "teach of route " + route_ + ": " + r.reason;
  return r;
}

CommandResult Runtime::Impl::doCancelTeach(bool discard) {
  if (passKind() != Mode::kTeaching)
    return refused("not teaching (mode " + std::string(toString(mode_)) + ")");
  std::string what;
  try {
    what = pass_->abandon(discard);
  } catch (const std::exception& e) {
    what = std::string("cancelling failed: ") + e.what();
  }
  pass_.reset();
  mode_ = Mode::kIdle;
  last_event_ = "route " + route_ + ": " + what;
  return accepted(last_event_);
}

CommandResult Runtime::Impl::doStartRepeat(const RepeatRequest& request) {
  if (passRunning()) return refused(busyReason());
  const std::filesystem::path file = routeFile(request.route);
  if (!std::filesystem::exists(file)) {
    std::string known;
    for (const std::string& r : routes()) known += (known.empty() ? "" : ", ") + r;
    return refused("no route '" + request.route + "' (" + file.string() + " does not exist" +
                   (known.empty() ? "" : "; routes: " + known) + ")");
  }
  try {
    pass_ = factory->makeRepeat(request, file);
  } catch (const std::exception& e) {
    return refused(e.what());
  }
  mode_ = Mode::kRepeating;
  startPassChecks();
  route_ = request.route;
  stop_reason_.clear();
  last_repeat_.reset();
  last_teach_.reset();
  restart_dt_ = true;
  resetArrival();
  sendZero();
  last_event_ = std::string(request.reverse ? "repeating route " : "repeating route ") + route_ +
                (request.reverse ? " in reverse" : "");
  return accepted(last_event_);
}

CommandResult Runtime::Impl::doPause() {
  if (mode_ == Mode::kPaused) return refused("already paused");
  if (!passRunning())
    return refused("nothing to pause (mode " + std::string(toString(mode_)) + ")");
  pass_->setHold(true);
  paused_from_ = mode_;
  mode_ = Mode::kPaused;
  if (paused_from_ == Mode::kRepeating) sendZero();
  last_event_ = "paused";
  return accepted(last_event_);
}

CommandResult Runtime::Impl::doResume() {
  if (mode_ != Mode::kPaused)
    return refused("not paused (mode " + std::string(toString(mode_)) + ")");
  pass_->setHold(false);
  mode_ = paused_from_;
  restart_dt_ = true;
  resetArrival();
  last_event_ = "resumed";
  return accepted(last_event_);
}

CommandResult Runtime::Impl::doStop(const std::string& why) {
  if (!passRunning()) return refused("nothing to stop (mode " + std::string(toString(mode_)) + ")");
  stopWith(why);
  return accepted(last_event_);
}

}  // namespace vtr::runtime
