#include "vtr/navigation/experience_selector.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

#include "vtr/vision/hamming.hpp"

namespace vtr::navigation {
namespace {

constexpr double kSuccessRate = 0.3;  ///< running-mean weight of the newest frame
constexpr int kMinFramesBetween = 3;  ///< selections after a failed frame, at most this often

}  // namespace

std::shared_ptr<const map::Submap> combineLandmarks(
    const map::Submap& teach, const std::vector<const map::SubmapExperience*>& experiences,
    std::vector<ExperienceBlock>* blocks) {
  auto out = std::make_shared<map::Submap>();
  out->id = teach.id;
  out->T_o_m = teach.T_o_m;
  out->T_m_p = teach.T_m_p;
  out->plane = teach.plane;
  out->reference = teach.reference;
  out->path_length_m = teach.path_length_m;
  out->edges = teach.edges;
  out->landmark_sets = 1 + static_cast<int>(experiences.size());
  Eigen::Index total = teach.landmarks_m.cols();
  for (const map::SubmapExperience* e : experiences) total += e->landmarks_m.cols();
  out->landmarks_m.resize(3, total);
  const int bytes = teach.descriptors.cols;
  out->descriptors = cv::Mat(static_cast<int>(total), bytes, CV_8UC1);
  out->observations.reserve(static_cast<std::size_t>(total));
  if (blocks) blocks->clear();
  Eigen::Index at = 0;
  auto append = [&](map::PassId pass, const Eigen::Matrix3Xf& p, const cv::Mat& d,
                    const std::vector<std::uint16_t>& obs) {
    if (d.cols != bytes && p.cols() > 0)
      throw std::invalid_argument("submap " + std::to_string(teach.id.value) +
                                  ": experience of pass " + std::to_string(pass.value) + " has " +
                                  std::to_string(d.cols) + "-byte descriptors, the teach " +
                                  std::to_string(bytes));
    out->landmarks_m.middleCols(at, p.cols()) = p;
    if (p.cols() > 0)
      d.copyTo(out->descriptors.rowRange(static_cast<int>(at), static_cast<int>(at + p.cols())));
    out->observations.insert(out->observations.end(), obs.begin(), obs.end());
    if (blocks) blocks->push_back({pass, static_cast<int>(at), static_cast<int>(at + p.cols())});
    at += p.cols();
  };
  append(map::kTeachPass, teach.landmarks_m, teach.descriptors, teach.observations);
  for (const map::SubmapExperience* e : experiences)
    append(e->pass, e->landmarks_m, e->descriptors, e->observations);
  out->observations.resize(static_cast<std::size_t>(total), 1);
  return out;
}

double appearanceVotes(const vision::StereoFrame& frame, const cv::Mat& descriptors,
                       int max_distance, int max_features) {
  const int n = static_cast<int>(frame.size());
  if (n == 0 || descriptors.rows == 0 || max_features <= 0) return 0.0;
  if (descriptors.cols != frame.descriptors.cols) return 0.0;
  const int sampled = std::min(n, max_features);
  const int bytes = descriptors.cols;
  int votes = 0;
  for (int k = 0; k < sampled; ++k) {
    const std::uint8_t* f =
        frame.descriptors.ptr<std::uint8_t>(static_cast<int>(static_cast<long>(k) * n / sampled));
    for (int j = 0; j < descriptors.rows; ++j)
      if (vision::hammingDistance(f, descriptors.ptr<std::uint8_t>(j), bytes) <= max_distance) {
        ++votes;
        break;
      }
  }
  return static_cast<double>(votes) / sampled;
}

ExperienceSelector::ExperienceSelector(const ExperienceConfig& config) : config_(config) {
  if (const auto error = validationError(config))
    throw std::invalid_argument("experience config: " + *error);
}

void ExperienceSelector::noteUses() {
  if (!teach_) return;
  for (const auto& [pass, contributed] : used_) uses_.push_back({teach_->id, pass, contributed});
  used_.clear();
}

void ExperienceSelector::setSubmap(
    std::shared_ptr<const map::Submap> teach,
    std::vector<std::shared_ptr<const map::SubmapExperience>> stored) {
  if (!teach) throw std::invalid_argument("ExperienceSelector: no submap");
  noteUses();
  teach_ = std::move(teach);
  stored_ = std::move(stored);
  std::erase_if(stored_, [&](const auto& e) { return !e || e->submap != teach_->id; });
  chosen_.clear();
  blocks_.clear();
  fresh_ = true;
  failed_ = false;
  since_select_ = 0;
}

std::vector<std::size_t> ExperienceSelector::choose(const vision::StereoFrame& frame) {
  std::vector<std::size_t> all(stored_.size());
  std::iota(all.begin(), all.end(), std::size_t{0});  // newest first
  const std::size_t k = static_cast<std::size_t>(config_.select);
  std::vector<double> score(stored_.size(), 0.0);
  if (k == 0) {
    scores_ = score;
    return {};
  }
  if (stored_.size() > k) {
    for (std::size_t i = 0; i < stored_.size(); ++i) {
      const auto it = success_.find(stored_[i]->pass);
      score[i] = appearanceVotes(frame, stored_[i]->descriptors, config_.vote_distance,
                                 config_.vote_features) +
                 config_.success_weight * (it == success_.end() ? 0.0 : it->second);
    }
    std::stable_sort(all.begin(), all.end(),
                     [&](std::size_t a, std::size_t b) { return score[a] > score[b]; });
    all.resize(k);
  }
  std::sort(all.begin(), all.end());
  scores_ = score;
  return all;
}

std::shared_ptr<const map::Submap> ExperienceSelector::select(const vision::StereoFrame& frame) {
  if (!teach_) throw std::logic_error("ExperienceSelector::select before setSubmap");
  ++since_select_;
  const bool due = fresh_ || since_select_ >= config_.reselect_frames ||
                   (failed_ && since_select_ >= kMinFramesBetween);
  if (!due) return nullptr;
  since_select_ = 0;
  std::vector<std::size_t> chosen = choose(frame);
  if (!fresh_ && chosen == chosen_) return nullptr;
  fresh_ = false;
  chosen_ = std::move(chosen);
  std::vector<const map::SubmapExperience*> experiences;
  for (std::size_t i : chosen_) experiences.push_back(stored_[i].get());
  std::shared_ptr<const map::Submap> combined = combineLandmarks(*teach_, experiences, &blocks_);
  for (std::size_t b = 1; b < blocks_.size(); ++b) {
    blocks_[b].score = scores_.empty() ? 0.0 : scores_[chosen_[b - 1]];
    used_.try_emplace(blocks_[b].pass, false);
  }
  return combined;
}

void ExperienceSelector::observe(const localization::LocalizationResult& result) {
  failed_ = !result.localized;
  last_inliers_.clear();
  if (!result.localized) return;
  std::vector<int> per_block(blocks_.size(), 0);
  for (int j : result.inlier_landmarks)
    for (std::size_t b = 0; b < blocks_.size(); ++b)
      if (j >= blocks_[b].begin && j < blocks_[b].end) ++per_block[b];
  const int total = std::accumulate(per_block.begin(), per_block.end(), 0);
  for (std::size_t b = 0; b < blocks_.size(); ++b) {
    const map::PassId pass = blocks_[b].pass;
    last_inliers_[pass] = per_block[b];
    const double share = total > 0 ? static_cast<double>(per_block[b]) / total : 0.0;
    double& s = success_[pass];
    s = (1.0 - kSuccessRate) * s + kSuccessRate * share;
    if (b > 0 && per_block[b] > 0) used_[pass] = true;
  }
}

std::vector<map::ExperienceUse> ExperienceSelector::takeUses(bool current) {
  if (current) noteUses();
  std::vector<map::ExperienceUse> out = std::move(uses_);
  uses_.clear();
  return out;
}

}  // namespace vtr::navigation
