#include "vtr/navigation/experience_recorder.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>

namespace vtr::navigation {
namespace {

std::string percent(double share) { return std::to_string(static_cast<int>(100.0 * share + 0.5)); }

}  // namespace

ExperienceRecorder::ExperienceRecorder(const ExperienceConfig& config, int descriptor_bytes)
    : config_(config), bytes_(descriptor_bytes) {
  if (const auto error = validationError(config))
    throw std::invalid_argument("experience config: " + *error);
  if (descriptor_bytes <= 0)
    throw std::invalid_argument("ExperienceRecorder: descriptor width must be > 0, got " +
                                std::to_string(descriptor_bytes));
}

void ExperienceRecorder::enter(map::SubmapId submap) {
  if (current_ && *current_ != submap)
    for (Open& o : open_)
      if (o.id == *current_) o.left = true;
  current_ = submap;
}

ExperienceRecorder::Open& ExperienceRecorder::openFor(const ExperienceFrame& f) {
  for (Open& o : open_)
    if (o.id == f.submap) {
      o.left = false;  // back into a submap not yet finished: the same experience
      return o;
    }
  Open o;
  o.id = f.submap;
  o.first_frame = f.index;
  open_.push_back(std::move(o));
  return open_.back();
}

ExperienceRecorder::Held ExperienceRecorder::observe(const ExperienceFrame& f) const {
  const vision::StereoFrame& frame = *f.frame;
  const std::vector<odometry::TrackId>& ids = *f.track_ids;
  if (ids.size() != frame.size() || frame.descriptors.rows != static_cast<int>(frame.size()) ||
      (frame.size() > 0 &&
       (frame.descriptors.cols != bytes_ || frame.descriptors.type() != CV_8UC1)))
    throw std::invalid_argument(
        "ExperienceRecorder: frame " + std::to_string(f.index) + " has " +
        std::to_string(frame.size()) + " features, " + std::to_string(ids.size()) +
        " track ids and descriptors of " + std::to_string(frame.descriptors.rows) + " x " +
        std::to_string(frame.descriptors.cols) + " (need " + std::to_string(bytes_) + " bytes)");
  Held held;
  held.submap = f.submap;
  held.points.reserve(frame.size());
  held.descriptors.resize(frame.size() * static_cast<std::size_t>(bytes_));
  for (std::size_t i = 0; i < frame.size(); ++i) {
    held.points.emplace_back(ids[i], f.T_m_c * frame.features[i].p_c);
    std::memcpy(held.descriptors.data() + i * bytes_, frame.descriptors.ptr(static_cast<int>(i)),
                static_cast<std::size_t>(bytes_));
  }
  return held;
}

void ExperienceRecorder::commit(
    map::SubmapId submap, const std::vector<std::pair<odometry::TrackId, geometry::Vec3>>& points,
    const std::uint8_t* descriptors) {
  Open* open = nullptr;
  for (Open& o : open_)
    if (o.id == submap) open = &o;  // the latest visit
  if (!open) return;
  ++open->usable;
  for (std::size_t i = 0; i < points.size(); ++i) {
    auto [it, fresh] = open->tracks.try_emplace(points[i].first);
    Track& t = it->second;
    if (fresh) {
      t.descriptor = open->descriptors.size();
      open->descriptors.resize(open->descriptors.size() + static_cast<std::size_t>(bytes_));
    }
    t.sum_p_m += points[i].second;
    ++t.count;
    std::memcpy(open->descriptors.data() + t.descriptor, descriptors + i * bytes_,
                static_cast<std::size_t>(bytes_));
  }
}

void ExperienceRecorder::resolveHeld(bool keep) {
  for (const Held& h : held_) {
    if (keep) {
      commit(h.submap, h.points, h.descriptors.data());
      ++stats_.frames_kept;
    } else {
      ++stats_.frames_dropped;
    }
  }
  held_.clear();
}

void ExperienceRecorder::add(const ExperienceFrame& f) {
  if (!f.frame || !f.track_ids)
    throw std::invalid_argument("ExperienceRecorder: frame " + std::to_string(f.index) +
                                " without features or track ids");
  enter(f.submap);
  // Entered again after its experience was finished: the first visit's is kept.
  const bool done = std::find(finished_.begin(), finished_.end(), f.submap) != finished_.end();
  Open* open = done ? nullptr : &openFor(f);
  if (open) ++open->frames;
  if (f.localized) {
    if (open) ++open->localized;
    if (!held_.empty()) resolveHeld(f.correction_m <= config_.max_reacquire_correction_m);
    const Held now = observe(f);
    commit(f.submap, now.points, now.descriptors.data());
    ++stats_.frames_kept;
    ever_localized_ = true;
    unlocalized_m_ = 0.0;
    return;
  }
  if (!ever_localized_) return;
  unlocalized_m_ += f.distance_step;
  if (unlocalized_m_ <= config_.dead_reckon_limit_m)
    held_.push_back(observe(f));
  else
    ++stats_.frames_dropped;
}

std::optional<map::SubmapExperience> ExperienceRecorder::finish(Open& open) {
  const std::string name = "submap " + std::to_string(open.id.value);
  const double usable = open.frames > 0 ? static_cast<double>(open.usable) / open.frames : 0.0;
  if (usable < config_.min_usable_fraction) {
    stats_.skipped.push_back(name + ": " + percent(usable) + " % of frames usable (need " +
                             percent(config_.min_usable_fraction) + " %)");
    return std::nullopt;
  }
  std::vector<const std::pair<const odometry::TrackId, Track>*> kept;
  for (const auto& entry : open.tracks)
    if (entry.second.count >= static_cast<std::uint32_t>(config_.min_track_frames))
      kept.push_back(&entry);
  if (kept.size() < static_cast<std::size_t>(config_.min_landmarks)) {
    stats_.skipped.push_back(name + ": " + std::to_string(kept.size()) + " landmarks (need " +
                             std::to_string(config_.min_landmarks) + ")");
    return std::nullopt;
  }
  std::sort(kept.begin(), kept.end(), [](const auto* a, const auto* b) {
    if (a->second.count != b->second.count) return a->second.count > b->second.count;
    return a->first < b->first;
  });
  kept.resize(std::min(kept.size(), static_cast<std::size_t>(config_.max_landmarks)));
  map::SubmapExperience e;
  e.submap = open.id;
  e.landmarks_m.resize(3, static_cast<Eigen::Index>(kept.size()));
  e.descriptors = cv::Mat(static_cast<int>(kept.size()), bytes_, CV_8UC1);
  e.observations.reserve(kept.size());
  for (std::size_t j = 0; j < kept.size(); ++j) {
    const Track& t = kept[j]->second;
    e.landmarks_m.col(static_cast<Eigen::Index>(j)) = (t.sum_p_m / t.count).cast<float>();
    std::memcpy(e.descriptors.ptr(static_cast<int>(j)), open.descriptors.data() + t.descriptor,
                static_cast<std::size_t>(bytes_));
    e.observations.push_back(static_cast<std::uint16_t>(std::min<std::uint32_t>(t.count, 65535)));
  }
  e.first_frame = open.first_frame;
  e.frame_count = open.frames;
  e.localized_fraction = static_cast<double>(open.localized) / open.frames;
  ++stats_.experiences;
  return e;
}

std::vector<map::SubmapExperience> ExperienceRecorder::takeFinished() {
  std::vector<map::SubmapExperience> out;
  auto waiting = [&](const Open& o) {
    return std::any_of(held_.begin(), held_.end(), [&](const Held& h) { return h.submap == o.id; });
  };
  for (auto it = open_.begin(); it != open_.end();) {
    if (!it->left || waiting(*it)) {
      ++it;
      continue;
    }
    if (auto e = finish(*it)) out.push_back(std::move(*e));
    finished_.push_back(it->id);
    it = open_.erase(it);
  }
  return out;
}

std::vector<map::SubmapExperience> ExperienceRecorder::flush() {
  resolveHeld(false);
  for (Open& o : open_) o.left = true;
  return takeFinished();
}

}  // namespace vtr::navigation
