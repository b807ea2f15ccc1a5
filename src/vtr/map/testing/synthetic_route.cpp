#include "vtr/map/testing/synthetic_route.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "vtr/geometry/rotations.hpp"
#include "vtr/map/projection_frame.hpp"

namespace vtr::map::testing {
namespace {

using geometry::Mat3;
using geometry::Transform;
using geometry::Vec3;

std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

double unit(std::uint64_t i, std::uint64_t salt) {
  return static_cast<double>(splitmix(i * 8 + salt) >> 11) * (1.0 / 9007199254740992.0);
}

}  // namespace

Transform SyntheticRouteConfig::defaultMount() {
  Mat3 C_v_c;
  C_v_c.col(0) = Vec3(0, -1, 0);  // camera x (right) = vehicle -y
  C_v_c.col(1) = Vec3(0, 0, -1);  // camera y (down)  = vehicle -z
  C_v_c.col(2) = Vec3(1, 0, 0);   // camera z (ahead) = vehicle x
  return geometry::makeTransform(C_v_c, Vec3(0.0, 0.0, 1.2));
}

SyntheticRoute::SyntheticRoute(const SyntheticRouteConfig& config) : config_(config) {
  T_o_w_ = (T_w_v(0.0) * config_.T_v_c).inverse();
}

std::size_t SyntheticRoute::frameCount() const {
  return static_cast<std::size_t>(std::floor(config_.length_m / config_.step_m)) + 1;
}

Transform SyntheticRoute::T_w_v(double s) const {
  const double kc = 2.0 * std::numbers::pi / config_.curve_wavelength_m;
  const double kh = 2.0 * std::numbers::pi / config_.hill_wavelength_m;
  const Vec3 r(s, config_.curve_amplitude_m * std::sin(kc * s),
               config_.hill_amplitude_m * std::sin(kh * s));
  const Vec3 t = Vec3(1.0, config_.curve_amplitude_m * kc * std::cos(kc * s),
                      config_.hill_amplitude_m * kh * std::cos(kh * s))
                     .normalized();
  geometry::YawPitchRoll ypr;
  ypr.yaw = std::atan2(t.y(), t.x());
  ypr.pitch = -std::asin(t.z());
  return geometry::makeTransform(geometry::fromYawPitchRoll(ypr), r);
}

bool SyntheticRoute::isGround(std::uint64_t i) const {
  return unit(i, 1) < config_.ground_fraction;
}

Vec3 SyntheticRoute::landmark_w(std::uint64_t i) const {
  const Transform T = T_w_v(static_cast<double>(i) * config_.landmark_spacing_m);
  double lateral = (2.0 * unit(i, 2) - 1.0) * config_.lateral_extent_m;
  if (!isGround(i)) {  // clutter stands beside the drivable corridor, not on it
    const double clear = std::min(config_.clear_corridor_m, config_.lateral_extent_m);
    lateral =
        (lateral < 0 ? -1.0 : 1.0) *
        (clear + (config_.lateral_extent_m - clear) * std::abs(lateral) / config_.lateral_extent_m);
  }
  const double height = isGround(i) ? 0.0 : 0.3 + 3.7 * unit(i, 3);
  return T * Vec3(0.0, lateral, height);
}

void SyntheticRoute::descriptor(std::uint64_t i, std::uint8_t* out) const {
  for (int j = 0; j < config_.descriptor_bytes; ++j)
    out[j] = static_cast<std::uint8_t>(splitmix(i * 1024 + static_cast<std::uint64_t>(j)) >> 56);
}

SyntheticFrame SyntheticRoute::observedFrame(std::size_t k, const camera::StereoRig& rig) const {
  SyntheticFrame f = frame(k);
  vision::StereoFrame out = f.frame;
  // frame() gives one track id per feature.
  out.features.clear();
  std::vector<int> keep;
  for (std::size_t j = 0; j < f.frame.features.size(); ++j) {
    vision::StereoFeature feature = f.frame.features[j];
    feature.obs = camera::project(rig, feature.p_c);
    if (feature.obs.u < 0 || feature.obs.v < 0 || feature.obs.u >= rig.width ||
        feature.obs.v >= rig.height)
      continue;
    out.features.push_back(feature);
    keep.push_back(static_cast<int>(j));
  }
  out.descriptors = cv::Mat(static_cast<int>(keep.size()), f.frame.descriptors.cols, CV_8U);
  for (std::size_t j = 0; j < keep.size(); ++j)
    f.frame.descriptors.row(keep[j]).copyTo(out.descriptors.row(static_cast<int>(j)));
  f.frame = std::move(out);
  std::vector<odometry::TrackId> ids;  // one per kept feature, as the front end gives
  ids.reserve(keep.size());
  for (int j : keep) ids.push_back(f.estimate.track_ids.at(static_cast<std::size_t>(j)));
  f.estimate.track_ids = std::move(ids);
  return f;
}

SyntheticFrame SyntheticRoute::frame(std::size_t k) const {
  SyntheticFrame out;
  const double s = static_cast<double>(k) * config_.step_m;
  out.T_w_v = T_w_v(s);
  const Transform T_w_c = out.T_w_v * config_.T_v_c;
  const Transform T_c_w = T_w_c.inverse();
  std::mt19937_64 rng(config_.seed * 1000003ULL + k);
  std::normal_distribution<double> noise(0.0, config_.noise_m > 0 ? config_.noise_m : 1.0);
  const auto first = static_cast<std::uint64_t>(std::max(0.0, s / config_.landmark_spacing_m));
  const auto last =
      static_cast<std::uint64_t>((s + config_.far_m + 1.0) / config_.landmark_spacing_m);
  std::vector<std::uint64_t> ids;
  for (std::uint64_t i = first; i <= last; ++i) {
    Vec3 p_c = T_c_w * landmark_w(i);
    if (p_c.z() < config_.near_m || p_c.z() > config_.far_m) continue;
    if (std::abs(p_c.x()) > config_.half_fov_tan * p_c.z() ||
        std::abs(p_c.y()) > config_.half_fov_tan * p_c.z())
      continue;
    if (config_.noise_m > 0) p_c += Vec3(noise(rng), noise(rng), noise(rng));
    vision::StereoFeature feature;
    feature.p_c = p_c;
    feature.cov_c = geometry::Mat3::Identity() * std::max(config_.noise_m * config_.noise_m, 1e-6);
    out.frame.features.push_back(feature);
    ids.push_back(i);
    if (config_.max_features > 0 && static_cast<int>(ids.size()) >= config_.max_features) break;
  }
  out.frame.timestamp = 0.1 * static_cast<double>(k);
  out.frame.descriptors.create(static_cast<int>(ids.size()), config_.descriptor_bytes, CV_8U);
  for (std::size_t j = 0; j < ids.size(); ++j)
    descriptor(ids[j], out.frame.descriptors.ptr(static_cast<int>(j)));
  out.estimate.frame_index = k;
  out.estimate.timestamp = out.frame.timestamp;
  out.estimate.T_o_c = T_o_w_ * T_w_c;
  out.estimate.status =
      k == 0 ? odometry::TrackingStatus::kFirstFrame : odometry::TrackingStatus::kTracked;
  for (std::uint64_t i : ids) out.estimate.track_ids.push_back(odometry::TrackId{i});
  return out;
}

Submap syntheticSubmap(SubmapId id, int landmarks, int poses, unsigned seed) {
  std::mt19937_64 rng(seed * 7919ULL + static_cast<std::uint64_t>(id.value));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Submap s;
  s.id = id;
  s.T_o_m = geometry::expSE3((geometry::Vec6() << 50 * u(rng), 50 * u(rng), 5 * u(rng),
                              0.1 * u(rng), 0.1 * u(rng), 3 * u(rng))
                                 .finished());
  s.plane.n = Vec3(0.1 * u(rng), -1.0, 0.1 * u(rng)).normalized();
  s.plane.b = 1.2 + 0.1 * u(rng);
  s.plane.weighted_landmarks = landmarks / 3;
  s.plane.weight_sum = 100.0 * (1.5 + u(rng));
  const Transform T_m_v0 = geometry::makeTransform(
      SyntheticRouteConfig::defaultMount().linear().transpose(), Vec3(0.0, 1.2, 0.0));
  s.T_m_p = projectionFrame(s.plane.n, T_m_v0);
  for (int k = 0; k < poses; ++k) {
    const Transform T_p_v =
        geometry::expSE3((geometry::Vec6() << 0.5 * k, 0.05 * u(rng), 0.02 * u(rng), 0.01 * u(rng),
                          0.01 * u(rng), k == 0 ? 0.0 : 0.05 * u(rng))
                             .finished());
    s.reference.push_back({k == 0 ? Transform::Identity() : T_p_v, 10 * id.value + k, 0.7 * k});
    if (k > 0) s.path_length_m += 0.5;
  }
  s.landmarks_m.resize(3, landmarks);
  for (int j = 0; j < landmarks; ++j)
    s.landmarks_m.col(j) = Vec3(15 * u(rng), 3 * u(rng), 15 + 15 * u(rng)).cast<float>();
  s.descriptors.create(landmarks, 32, CV_8U);
  for (int j = 0; j < landmarks * 32; ++j) s.descriptors.data[j] = static_cast<std::uint8_t>(rng());
  for (int j = 0; j < landmarks; ++j)
    s.observations.push_back(static_cast<std::uint16_t>(2 + rng() % 30));
  if (id.value > 0)
    s.edges.push_back({SubmapId{id.value - 1}, id,
                       geometry::expSE3((geometry::Vec6() << 2.5, 0.1 * u(rng), 0.1 * u(rng),
                                         0.01 * u(rng), 0.01 * u(rng), 0.05 * u(rng))
                                            .finished())});
  return s;
}

SubmapExperience syntheticExperience(SubmapId submap, PassId pass, int landmarks, unsigned seed) {
  std::mt19937_64 rng(seed * 104729ULL + static_cast<std::uint64_t>(pass.value) * 7919ULL +
                      static_cast<std::uint64_t>(submap.value));
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  SubmapExperience e;
  e.pass = pass;
  e.submap = submap;
  e.landmarks_m.resize(3, landmarks);
  for (int j = 0; j < landmarks; ++j)
    e.landmarks_m.col(j) = Vec3(15 * u(rng), 3 * u(rng), 15 + 15 * u(rng)).cast<float>();
  e.descriptors.create(landmarks, 32, CV_8U);
  for (int j = 0; j < landmarks * 32; ++j) e.descriptors.data[j] = static_cast<std::uint8_t>(rng());
  for (int j = 0; j < landmarks; ++j)
    e.observations.push_back(static_cast<std::uint16_t>(2 + rng() % 30));
  e.first_frame = 100 * pass.value + 10 * submap.value;
  e.frame_count = 20 + static_cast<std::int64_t>(rng() % 40);
  e.localized_fraction = 0.5 + 0.5 * std::abs(u(rng));
  return e;
}

}  // namespace vtr::map::testing
