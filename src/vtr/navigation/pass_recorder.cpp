#include "vtr/navigation/pass_recorder.hpp"

#include <stdexcept>

namespace vtr::navigation {

PassRecorder::PassRecorder(std::shared_ptr<map::MapStore> store, const ExperienceConfig& config)
    : store_(std::move(store)), config_(config) {
  report_.recording = config_.record && store_->writable();
  if (config_.record && !store_->writable())
    report_.errors.push_back("experiences not stored: map " + store_->file().string() +
                             " is opened read-only");
}

void PassRecorder::describe(std::string label, std::string changes) {
  label_ = std::move(label);
  changes_ = std::move(changes);
}

void PassRecorder::begin(control::Direction direction) {
  if (!report_.recording) return;
  map::PassInfo info;
  info.kind = map::PassKind::kRepeat;
  info.label = label_;
  info.changes = changes_;
  info.direction = direction == control::Direction::kForward ? map::PassDirection::kForward
                                                             : map::PassDirection::kReverse;
  try {
    pass_ = store_->beginPass(info);
    report_.pass = pass_->value;
  } catch (const std::exception& e) {
    report_.recording = false;
    report_.errors.push_back(std::string("beginning the pass failed: ") + e.what());
  }
}

void PassRecorder::record(const TrackedFrame& tracked,
                          const localization::LocalizationResult& result,
                          const geometry::Transform& T_m_c, double distance_step,
                          map::SubmapId submap, std::int64_t index) {
  report_.length_m += distance_step;
  if (result.localized) localized_m_ += distance_step;
  if (!pass_) return;
  if (!recorder_)
    recorder_.emplace(config_, tracked.frame.descriptors.cols > 0
                                   ? tracked.frame.descriptors.cols
                                   : store_->metadata().descriptor_bytes);
  ExperienceFrame f;
  f.submap = submap;
  f.index = index;
  f.frame = &tracked.frame;
  f.track_ids = &tracked.estimate.track_ids;
  f.T_m_c = T_m_c;
  f.localized = result.localized;
  f.correction_m = result.correction_m;
  f.distance_step = distance_step;
  try {
    recorder_->add(f);
  } catch (const std::invalid_argument& e) {  // a front end without track ids: not stored
    if (report_.errors.size() < 10) report_.errors.push_back(e.what());
  }
}

void PassRecorder::storeFinished() {
  if (recorder_ && pass_) store(recorder_->takeFinished());
}

void PassRecorder::store(std::vector<map::SubmapExperience> experiences) {
  for (map::SubmapExperience& e : experiences) {
    e.pass = *pass_;
    try {
      report_.dropped += store_->appendExperience(e).size();
      ++report_.stored;
    } catch (const std::exception& ex) {
      report_.errors.push_back("storing the experience of submap " +
                               std::to_string(e.submap.value) + " failed: " + ex.what());
    }
  }
  if (recorder_) report_.skipped = recorder_->stats().skipped;
}

void PassRecorder::storeUses(const std::vector<map::ExperienceUse>& uses) {
  if (uses.empty() || !pass_) return;
  try {
    store_->recordUse(uses);
  } catch (const std::exception& e) {
    report_.errors.push_back(std::string("counting experience uses failed: ") + e.what());
  }
}

void PassRecorder::close(const std::string& why, bool complete,
                         const std::vector<map::ExperienceUse>& uses) {
  if (!pass_) return;
  if (recorder_) store(recorder_->flush());
  report_.localized_fraction = report_.length_m > 0.0 ? localized_m_ / report_.length_m : 0.0;
  try {
    if (!uses.empty()) store_->recordUse(uses);
    if (complete)
      store_->finishPass(*pass_, {report_.length_m, report_.localized_fraction});
    else
      store_->abortPass(*pass_, why, {report_.length_m, report_.localized_fraction});
  } catch (const std::exception& e) {
    report_.errors.push_back(std::string("closing the pass failed: ") + e.what());
  }
  pass_.reset();
}

}  // namespace vtr::navigation
