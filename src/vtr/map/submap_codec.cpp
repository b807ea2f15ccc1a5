#include "vtr/map/submap_codec.hpp"

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

namespace vtr::map {
namespace {

static_assert(std::endian::native == std::endian::little, "the map format is little-endian");

using geometry::Transform;

void append(std::vector<std::uint8_t>& out, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  out.insert(out.end(), p, p + bytes);
}

void appendTransform(std::vector<std::uint8_t>& out, const Transform& T) {
  double v[12];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) v[3 * r + c] = T.linear()(r, c);
  for (int i = 0; i < 3; ++i) v[9 + i] = T.translation()(i);
  append(out, v, sizeof(v));
}

std::string kilometres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f km", metres / 1e3);
  return text;
}

[[noreturn]] void bad(const char* column, const std::string& problem) {
  throw std::invalid_argument(std::string(column) + " " + problem);
}

void expectBytes(std::span<const std::uint8_t> blob, std::size_t expected, const char* column,
                 const std::string& why) {
  if (blob.size() != expected)
    bad(column, "has " + std::to_string(blob.size()) + " bytes, expected " +
                    std::to_string(expected) + " (" + why + ")");
}

Transform readTransform(const std::uint8_t* p, const char* column,
                        double max_translation_m = kMaxLocalRangeM) {
  double v[12];
  std::memcpy(v, p, sizeof(v));
  Transform T = Transform::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) T.linear()(r, c) = v[3 * r + c];
  for (int i = 0; i < 3; ++i) T.translation()(i) = v[9 + i];
  if (!T.matrix().allFinite()) bad(column, "holds a non-finite number");
  const double error = (T.linear().transpose() * T.linear() - geometry::Mat3::Identity()).norm();
  if (error > 1e-6) bad(column, "has a rotation that is not orthonormal");
  if (!(T.translation().cwiseAbs().maxCoeff() <= max_translation_m))
    bad(column, "has a translation beyond " + kilometres(max_translation_m));
  return T;
}

void checkCounts(const SubmapRecord& r) {
  if (r.pose_count < 1 || r.pose_count > 100000)
    bad("pose_count", "is " + std::to_string(r.pose_count));
  if (r.landmark_count < 0 || r.landmark_count > kMaxLandmarks)
    bad("landmark_count", "is " + std::to_string(r.landmark_count));
  if (r.descriptor_bytes < 1 || r.descriptor_bytes > 256)
    bad("descriptor_bytes", "is " + std::to_string(r.descriptor_bytes));
  if (r.plane_method < 0 || r.plane_method > 3)
    bad("plane_method", "is " + std::to_string(r.plane_method));
  if (!std::isfinite(r.path_length_m) || r.path_length_m < 0.0) bad("path_length_m", "is invalid");
  const double norm = std::sqrt(r.plane_n[0] * r.plane_n[0] + r.plane_n[1] * r.plane_n[1] +
                                r.plane_n[2] * r.plane_n[2]);
  if (!std::isfinite(norm) || std::abs(norm - 1.0) > 1e-6 || !std::isfinite(r.plane_b))
    bad("plane", "normal is not a finite unit vector");
  // The plane is fitted to every tracked landmark, before the stored ones are chosen: as many
  // as a submap may hold, not at most landmark_count.
  if (r.plane_weighted < 0 || r.plane_weighted > kMaxLandmarks)
    bad("plane_weighted", "is " + std::to_string(r.plane_weighted));
  if (!std::isfinite(r.plane_weight_sum) || r.plane_weight_sum < 0.0)
    bad("plane_weight_sum", "is invalid");
}

void decodePoses(const SubmapRecord& r, Submap& s) {
  const auto L = static_cast<std::size_t>(r.pose_count);
  expectBytes(r.poses, L * kPoseRecordBytes, "poses", std::to_string(L) + " poses x 112");
  s.reference.resize(L);
  for (std::size_t k = 0; k < L; ++k) {
    const std::uint8_t* p = r.poses.data() + k * kPoseRecordBytes;
    s.reference[k].T_p_v = readTransform(p, "poses");
    std::memcpy(&s.reference[k].timestamp, p + 96, 8);
    std::memcpy(&s.reference[k].frame_index, p + 104, 8);
    if (!std::isfinite(s.reference[k].timestamp)) bad("poses", "holds a non-finite timestamp");
  }
}

}  // namespace

LandmarkBlobs encodeLandmarks(const Eigen::Matrix3Xf& landmarks_m, const cv::Mat& descriptors,
                              const std::vector<std::uint16_t>& observations) {
  const auto N = static_cast<std::size_t>(landmarks_m.cols());
  if (descriptors.rows != static_cast<int>(N) || observations.size() != N ||
      (N > 0 && (!descriptors.isContinuous() || descriptors.type() != CV_8U)))
    throw std::invalid_argument("landmark positions, descriptors and observations differ in count");
  LandmarkBlobs b;
  append(b.positions, landmarks_m.data(), N * 12);
  append(b.descriptors, descriptors.data, N * static_cast<std::size_t>(descriptors.cols));
  append(b.observations, observations.data(), N * 2);
  return b;
}

DecodedLandmarks decodeLandmarks(const LandmarkRecord& r) {
  if (r.landmark_count < 0 || r.landmark_count > kMaxLandmarks)
    bad("landmark_count", "is " + std::to_string(r.landmark_count));
  if (r.descriptor_bytes < 1 || r.descriptor_bytes > 256)
    bad("descriptor_bytes", "is " + std::to_string(r.descriptor_bytes));
  const auto N = static_cast<std::size_t>(r.landmark_count);
  const auto D = static_cast<std::size_t>(r.descriptor_bytes);
  const std::string n = std::to_string(N) + " landmarks";
  expectBytes(r.positions, N * 12, "landmark_positions", n + " x 3 float32");
  expectBytes(r.descriptors, N * D, "landmark_descriptors", n + " x " + std::to_string(D));
  expectBytes(r.observations, N * 2, "landmark_observations", n + " x uint16");
  DecodedLandmarks d;
  d.landmarks_m.resize(3, static_cast<Eigen::Index>(N));
  if (N > 0) std::memcpy(d.landmarks_m.data(), r.positions.data(), N * 12);
  if (!d.landmarks_m.allFinite()) bad("landmark_positions", "holds a non-finite number");
  if (N > 0 && !(d.landmarks_m.cwiseAbs().maxCoeff() <= static_cast<float>(kMaxLocalRangeM)))
    bad("landmark_positions",
        "holds a coordinate beyond " + kilometres(kMaxLocalRangeM) + " of the submap");
  d.descriptors.create(static_cast<int>(N), static_cast<int>(D), CV_8U);
  if (N > 0) std::memcpy(d.descriptors.data, r.descriptors.data(), N * D);
  d.observations.resize(N);
  if (N > 0) std::memcpy(d.observations.data(), r.observations.data(), N * 2);
  return d;
}

std::vector<std::uint8_t> encodeTransform(const Transform& T) {
  std::vector<std::uint8_t> out;
  appendTransform(out, T);
  return out;
}

Transform decodeTransform(std::span<const std::uint8_t> blob, const char* column,
                          double max_translation_m) {
  expectBytes(blob, kTransformBytes, column, "12 float64");
  return readTransform(blob.data(), column, max_translation_m);
}

EncodedSubmap encodeSubmap(const Submap& s) {
  EncodedSubmap e;
  SubmapRecord& r = e.record;
  r.id = s.id.value;
  r.path_length_m = s.path_length_m;
  r.pose_count = static_cast<std::int64_t>(s.reference.size());
  r.landmark_count = static_cast<std::int64_t>(s.landmarkCount());
  r.descriptor_bytes = s.descriptors.cols > 0 ? s.descriptors.cols : 1;
  r.plane_method = static_cast<std::int64_t>(s.plane.method);
  for (int i = 0; i < 3; ++i) r.plane_n[i] = s.plane.n(i);
  r.plane_b = s.plane.b;
  r.plane_weighted = s.plane.weighted_landmarks;
  r.plane_weight_sum = s.plane.weight_sum;
  e.T_m_p = encodeTransform(s.T_m_p);
  e.T_o_m = encodeTransform(s.T_o_m);
  for (const ReferencePose& pose : s.reference) {
    appendTransform(e.poses, pose.T_p_v);
    append(e.poses, &pose.timestamp, 8);
    append(e.poses, &pose.frame_index, 8);
  }
  try {
    LandmarkBlobs blobs = encodeLandmarks(s.landmarks_m, s.descriptors, s.observations);
    e.positions = std::move(blobs.positions);
    e.descriptors = std::move(blobs.descriptors);
    e.observations = std::move(blobs.observations);
  } catch (const std::invalid_argument& error) {
    throw std::invalid_argument("submap " + std::to_string(r.id) + ": " + error.what());
  }
  r.T_m_p = e.T_m_p;
  r.T_o_m = e.T_o_m;
  r.poses = e.poses;
  r.positions = e.positions;
  r.descriptors = e.descriptors;
  r.observations = e.observations;
  return e;
}

Submap decodeSubmap(const SubmapRecord& r) {
  checkCounts(r);
  Submap s;
  s.id = SubmapId{r.id};
  s.path_length_m = r.path_length_m;
  s.plane.n = geometry::Vec3(r.plane_n[0], r.plane_n[1], r.plane_n[2]);
  s.plane.b = r.plane_b;
  s.plane.method = static_cast<PlaneMethod>(r.plane_method);
  s.plane.weighted_landmarks = static_cast<int>(r.plane_weighted);
  s.plane.weight_sum = r.plane_weight_sum;
  s.T_m_p = decodeTransform(r.T_m_p, "T_m_p");
  s.T_o_m = decodeTransform(r.T_o_m, "T_o_m", kMaxRouteRangeM);
  decodePoses(r, s);
  DecodedLandmarks d = decodeLandmarks(
      {r.landmark_count, r.descriptor_bytes, r.positions, r.descriptors, r.observations});
  s.landmarks_m = std::move(d.landmarks_m);
  s.descriptors = std::move(d.descriptors);
  s.observations = std::move(d.observations);
  return s;
}

}  // namespace vtr::map
