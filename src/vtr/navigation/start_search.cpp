#include "vtr/navigation/start_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace vtr::navigation {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

/// The vehicle moved across by `lateral` (left, +y) and turned by `heading` in its own frame.
geometry::Transform offsetInVehicle(double lateral, double heading) {
  geometry::Transform T = geometry::Transform::Identity();
  T.linear() = Eigen::AngleAxisd(heading, geometry::Vec3::UnitZ()).toRotationMatrix();
  T.translation() = geometry::Vec3(0.0, lateral, 0.0);
  return T;
}

bool agree(const geometry::Transform& a, const geometry::Transform& b, const StartSearchConfig& c) {
  const geometry::Transform d = a.inverse() * b;
  return d.translation().norm() <= c.agree_m &&
         geometry::rotationAngle(d) <= c.agree_deg * kDegToRad;
}

}  // namespace

std::optional<std::string> validationError(const StartSearchConfig& c) {
  if (c.max_frames < 1) return "max_frames must be >= 1, got " + std::to_string(c.max_frames);
  if (c.hypotheses_per_frame < 1)
    return "hypotheses_per_frame must be >= 1, got " + std::to_string(c.hypotheses_per_frame);
  if (c.neighbours < 0) return "neighbours must be >= 0, got " + std::to_string(c.neighbours);
  if (!(c.lateral_m >= 0.0) || !(c.heading_deg >= 0.0))
    return "lateral_m and heading_deg must be >= 0";
  if (c.lateral_steps < 0 || c.heading_steps < 0 || c.lateral_steps > 10 || c.heading_steps > 10)
    return "lateral_steps and heading_steps must be in [0, 10]";
  if (c.agree_min_inliers < 3)
    return "agree_min_inliers must be >= 3, got " + std::to_string(c.agree_min_inliers);
  if (!(c.agree_m > 0.0) || !(c.agree_deg > 0.0)) return "agree_m and agree_deg must be > 0";
  return std::nullopt;
}

StartSearch::StartSearch(std::vector<StartCandidate> candidates, const geometry::Transform& T_ms_c0,
                         const geometry::Transform& T_v_c, StartSearchConfig config)
    : candidates_(std::move(candidates)), config_(config) {
  if (candidates_.empty() || !candidates_.front().submap)
    throw std::invalid_argument("StartSearch: no start submap");
  if (const auto error = validationError(config_))
    throw std::invalid_argument("start search config: " + *error);
  makeHypotheses(T_ms_c0, T_v_c);
}

void StartSearch::makeHypotheses(const geometry::Transform& T_ms_c0,
                                 const geometry::Transform& T_v_c) {
  const geometry::Transform T_ms_v0 = T_ms_c0 * T_v_c.inverse();
  // The grid of offsets, nearest first.
  std::vector<std::pair<int, int>> steps;
  const int nl = config_.lateral_m > 0.0 ? config_.lateral_steps : 0;
  const int nh = config_.heading_deg > 0.0 ? config_.heading_steps : 0;
  for (int i = -nl; i <= nl; ++i)
    for (int j = -nh; j <= nh; ++j) steps.emplace_back(i, j);
  std::stable_sort(steps.begin(), steps.end(), [](const auto& a, const auto& b) {
    return std::abs(a.first) + std::abs(a.second) < std::abs(b.first) + std::abs(b.second);
  });
  std::vector<std::pair<double, double>> offsets;
  for (const auto& [i, j] : steps)
    offsets.emplace_back(i * config_.lateral_m, j * config_.heading_deg);
  for (std::size_t c = 0; c < candidates_.size(); ++c)
    for (const auto& [dl, dh] : offsets) {
      const geometry::Transform T =
          T_ms_v0 * offsetInVehicle(dl, dh * kDegToRad) * T_v_c;  // T_ms_c0 of the hypothesis
      hypotheses_.push_back({c, T, dl, dh});
    }
}

std::string StartSearch::describe(const Hypothesis& h) const {
  char text[160];
  std::snprintf(text, sizeof text, "submap %lld, prior %+.2f m across, %+.1f deg%s",
                static_cast<long long>(candidates_[h.candidate].submap->id.value), h.lateral_m,
                h.heading_deg, h.lead ? " (refined)" : "");
  return text;
}

std::optional<geometry::Transform> StartSearch::agreeing(const Weak& weak) const {
  for (const Weak& other : weak_)
    if (other.frame != weak.frame && agree(other.T_ms_c0, weak.T_ms_c0, config_))
      return weak.inliers >= other.inliers ? weak.T_ms_c0 : other.T_ms_c0;
  return std::nullopt;
}

StartOutcome StartSearch::step(const TrackedFrame& tracked, MapLocalizer& localizer) {
  if (frames_ > 0) T_c0_c_ = T_c0_c_ * tracked.estimate.T_prev_c;
  ++frames_;
  StartOutcome out;
  const std::size_t n = hypotheses_.size();
  const std::size_t tries = std::min<std::size_t>(n + 1, config_.hypotheses_per_frame);
  for (std::size_t t = 0; t < tries; ++t) {
    // The lead (the best fit so far, an accurate prior) first, then the grid in turn.
    const bool lead = t == 0 && lead_.has_value();
    const Hypothesis h = lead ? *lead_ : hypotheses_[next_];
    if (!lead) next_ = (next_ + 1) % n;
    if (tryHypothesis(h, tracked.frame, localizer, out)) return out;
  }
  out.result = best_;
  if (frames_ >= config_.max_frames) {
    out.state = StartOutcome::State::kRefused;
    out.reason = refusal();
  }
  return out;
}

bool StartSearch::tryHypothesis(const Hypothesis& h, const vision::StereoFrame& frame,
                                MapLocalizer& localizer, StartOutcome& out) {
  const StartCandidate& cand = candidates_[h.candidate];
  localizer.setSubmap(cand.submap);
  const geometry::Transform T_m_c_prior = cand.T_ms_m.inverse() * h.T_ms_c0 * T_c0_c_;
  localization::LocalizationResult r = localizer.search(frame, T_m_c_prior);
  if (r.inliers > best_.inliers || best_where_.empty()) {
    best_ = r;
    best_where_ = describe(h);
  }
  if (r.localized) {
    out.state = StartOutcome::State::kFound;
    out.T_ms_c = cand.T_ms_m * r.T_m_c;
    out.result = std::move(r);
    return true;
  }
  if (!r.fit) return false;
  const Weak weak{frames_, r.inliers, cand.T_ms_m * *r.fit * T_c0_c_.inverse()};
  if (r.inliers > lead_inliers_) {  // follow the best fit: try it first on the next frame
    lead_inliers_ = r.inliers;
    lead_ = Hypothesis{h.candidate, weak.T_ms_c0, h.lateral_m, h.heading_deg, true};
  }
  if (r.inliers < config_.agree_min_inliers) return false;
  if (const auto T_ms_c0 = agreeing(weak)) {
    out.state = StartOutcome::State::kFound;
    out.T_ms_c = *T_ms_c0 * T_c0_c_;
    r.localized = true;
    r.reason.clear();
    r.T_m_c = cand.T_ms_m.inverse() * out.T_ms_c;
    out.result = std::move(r);
    return true;
  }
  weak_.push_back(weak);
  return false;
}

std::string StartSearch::refusal() const {
  std::ostringstream s;
  s << "searched " << frames_ << " frames standing still, " << hypotheses_.size()
    << " start hypotheses on " << candidates_.size() << " submap"
    << (candidates_.size() == 1 ? "" : "s") << "; best: " << best_where_ << ": "
    << (best_.reason.empty() ? "no estimate" : best_.reason);
  if (!weak_.empty()) s << "; " << weak_.size() << " weak fits, no two frames agreeing";
  return s.str();
}

}  // namespace vtr::navigation
