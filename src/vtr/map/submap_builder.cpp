#include "vtr/map/submap_builder.hpp"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <string>

#include "vtr/map/projection_frame.hpp"

namespace vtr::map {
namespace {

using geometry::Transform;
using geometry::Vec3;

std::string frameName(const odometry::FrameEstimate& estimate) {
  return "SubmapBuilder: frame " + std::to_string(estimate.frame_index);
}

/// Indices of the landmarks to store: all, or the max_landmarks most observed
/// (ties: nearest the reference path), in their original (track id) order.
std::vector<std::size_t> selectLandmarks(const std::vector<MergedTrack>& tracks,
                                         const std::vector<Vec3>& q_m,
                                         const std::vector<Vec3>& r_m_v, int max_landmarks) {
  std::vector<std::size_t> order(tracks.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (max_landmarks <= 0 || tracks.size() <= static_cast<std::size_t>(max_landmarks)) return order;
  std::vector<double> distance(tracks.size());
  for (std::size_t i = 0; i < tracks.size(); ++i) distance[i] = distanceToPath(q_m[i], r_m_v);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (tracks[a].count != tracks[b].count) return tracks[a].count > tracks[b].count;
    return distance[a] < distance[b];
  });
  order.resize(static_cast<std::size_t>(max_landmarks));
  std::sort(order.begin(), order.end());
  return order;
}

void fillLandmarks(Submap& submap, const std::vector<MergedTrack>& tracks,
                   const std::vector<Vec3>& q_m, const std::vector<std::size_t>& keep,
                   int descriptor_bytes) {
  const int n = static_cast<int>(keep.size());
  submap.landmarks_m.resize(3, n);
  submap.descriptors.create(n, descriptor_bytes, CV_8U);
  submap.observations.resize(keep.size());
  for (int j = 0; j < n; ++j) {
    const std::size_t i = keep[static_cast<std::size_t>(j)];
    submap.landmarks_m.col(j) = q_m[i].cast<float>();
    std::memcpy(submap.descriptors.ptr(j), tracks[i].descriptor, descriptor_bytes);
    submap.observations[static_cast<std::size_t>(j)] =
        static_cast<std::uint16_t>(std::min<std::uint32_t>(tracks[i].count, 65535));
  }
}

}  // namespace

SubmapBuilder::SubmapBuilder(const Transform& T_c_v, const SubmapBuilderConfig& config,
                             SubmapId first_id)
    : T_c_v_(T_c_v), config_(config), first_id_(first_id), next_id_(first_id) {
  if (const auto error = validationError(config))
    throw std::invalid_argument("submap builder config: " + *error);
  if (!T_c_v.matrix().allFinite())
    throw std::invalid_argument("SubmapBuilder: camera mount T_c_v is not finite");
}

void SubmapBuilder::checkInput(const vision::StereoFrame& frame,
                               const odometry::FrameEstimate& estimate) {
  if (estimate.track_ids.size() != frame.size())
    throw std::invalid_argument(frameName(estimate) + " has " + std::to_string(frame.size()) +
                                " features but " + std::to_string(estimate.track_ids.size()) +
                                " track ids");
  if (!estimate.T_o_c.matrix().allFinite())
    throw std::invalid_argument(frameName(estimate) + ": camera pose T_o_c is not finite");
  if (frame.size() == 0) return;
  if (frame.descriptors.rows != static_cast<int>(frame.size()) ||
      frame.descriptors.depth() != CV_8U || frame.descriptors.channels() != 1)
    throw std::invalid_argument(frameName(estimate) +
                                ": descriptors must be one CV_8U row per "
                                "feature");
  if (descriptor_bytes_ == 0) descriptor_bytes_ = frame.descriptors.cols;
  if (frame.descriptors.cols != descriptor_bytes_)
    throw std::invalid_argument(frameName(estimate) + ": descriptors of " +
                                std::to_string(frame.descriptors.cols) + " bytes, earlier " +
                                std::to_string(descriptor_bytes_));
}

void SubmapBuilder::maybeAddReference(const odometry::FrameEstimate& estimate) {
  const Transform T_o_v = estimate.T_o_c * T_c_v_;
  double step = 0.0;
  if (window_.size() > 0) {
    step = (T_o_v.translation() - window_.segments().back().T_o_v.translation()).norm();
    if (step < config_.min_spacing_m) return;
  }
  Segment segment;
  segment.T_o_c = estimate.T_o_c;
  segment.T_o_v = T_o_v;
  segment.frame_index = static_cast<std::int64_t>(estimate.frame_index);
  segment.timestamp = estimate.timestamp;
  window_.startSegment(std::move(segment));
  path_length_m_ += step;
  ++poses_since_emit_;
}

std::optional<Submap> SubmapBuilder::add(const vision::StereoFrame& frame,
                                         const odometry::FrameEstimate& estimate) {
  checkInput(frame, estimate);
  maybeAddReference(estimate);
  for (std::size_t i = 0; i < frame.size(); ++i) {
    const Vec3& p_c = frame.features[i].p_c;
    if (!p_c.allFinite()) continue;
    window_.observe(estimate.track_ids[i], estimate.T_o_c * p_c,
                    frame.descriptors.ptr(static_cast<int>(i)), descriptor_bytes_);
  }
  if (path_length_m_ < config_.path_length_m) return std::nullopt;
  Submap submap = finish();
  keepOverlap();
  return submap;
}

std::optional<Submap> SubmapBuilder::flush() {
  if (window_.size() < 2 || poses_since_emit_ == 0) return std::nullopt;
  Submap submap = finish();
  window_.dropFront(window_.size());
  path_length_m_ = 0.0;
  return submap;
}

Submap SubmapBuilder::finish() {
  const auto& segments = window_.segments();
  Submap submap;
  submap.id = next_id_;
  next_id_.value += 1;
  submap.T_o_m = segments.front().T_o_c;
  const Transform T_m_o = submap.T_o_m.inverse();

  std::vector<Transform> T_m_v;
  std::vector<Vec3> r_m_v;
  for (const Segment& s : segments) {
    T_m_v.push_back(T_m_o * s.T_o_v);
    r_m_v.push_back(T_m_v.back().translation());
  }
  const std::vector<MergedTrack> tracks = window_.merge(config_.min_track_frames);
  std::vector<Vec3> q_m;
  q_m.reserve(tracks.size());
  for (const MergedTrack& t : tracks) q_m.push_back(T_m_o * t.mean_p_o);

  submap.plane = fitGroundPlane(q_m, T_m_v, config_.plane);
  submap.T_m_p = projectionFrame(submap.plane.n, T_m_v.front());
  for (std::size_t k = 0; k < segments.size(); ++k) {
    submap.reference.push_back({toProjectionFrame(submap.T_m_p, T_m_v[k]), segments[k].frame_index,
                                segments[k].timestamp});
    if (k > 0) submap.path_length_m += (r_m_v[k] - r_m_v[k - 1]).norm();
  }
  fillLandmarks(submap, tracks, q_m, selectLandmarks(tracks, q_m, r_m_v, config_.max_landmarks),
                std::max(descriptor_bytes_, 1));
  if (previous_)
    submap.edges.push_back(
        {previous_->first, submap.id, previous_->second.inverse() * submap.T_o_m});
  previous_ = std::make_pair(submap.id, submap.T_o_m);
  poses_since_emit_ = 0;
  return submap;
}

void SubmapBuilder::keepOverlap() {
  // Keep from the last reference pose at or before (1 - overlap) of the path,
  // so the overlap is at least `overlap`: the middle of this submap's path
  // (where the repeat pass hands over) then lies inside the next submap.
  const auto& segments = window_.segments();
  const double cut = (1.0 - config_.overlap) * path_length_m_;
  std::size_t first_kept = 1;
  double s = 0.0;
  for (std::size_t k = 1; k < segments.size(); ++k) {
    s += (segments[k].T_o_v.translation() - segments[k - 1].T_o_v.translation()).norm();
    if (s > cut + 1e-9) break;
    first_kept = k;
  }
  double kept_length = 0.0;
  for (std::size_t k = first_kept + 1; k < segments.size(); ++k)
    kept_length += (segments[k].T_o_v.translation() - segments[k - 1].T_o_v.translation()).norm();
  window_.dropFront(first_kept);
  path_length_m_ = kept_length;
}

}  // namespace vtr::map
