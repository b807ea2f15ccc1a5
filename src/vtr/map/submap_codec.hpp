#pragma once
// The row layout of a submap in the store (docs/map-format.md): scalar columns
// and little-endian BLOBs. decodeSubmap checks every size against the counts
// and every number for finiteness, and throws std::invalid_argument naming
// the column and the problem; the store adds the file and the submap id.
#include <cstdint>
#include <span>
#include <vector>

#include "vtr/map/submap.hpp"

namespace vtr::map {

/// Bytes per reference pose in `poses`: T_p_v (12 float64: row-major C, then r),
/// timestamp (float64), frame index (int64).
inline constexpr std::size_t kPoseRecordBytes = 14 * 8;
/// Bytes of a transform BLOB (T_m_p, T_o_m, T_from_to): 12 float64.
inline constexpr std::size_t kTransformBytes = 12 * 8;
/// Range checks that catch garbage (a stray write) in finite numbers: a landmark, a reference
/// pose, T_m_p and an edge lie within 100 km of their submap; T_o_m (the submap in the
/// teach's odometry frame) within 100,000 km.
inline constexpr double kMaxLocalRangeM = 1e5;
inline constexpr double kMaxRouteRangeM = 1e8;
/// Most landmarks a submap (or an experience) holds.
inline constexpr std::int64_t kMaxLandmarks = 10000000;

struct SubmapRecord {
  std::int64_t id = 0;
  double path_length_m = 0.0;
  std::int64_t pose_count = 0;
  std::int64_t landmark_count = 0;
  std::int64_t descriptor_bytes = 0;
  std::int64_t plane_method = 0;
  double plane_n[3] = {0.0, 0.0, 1.0};
  double plane_b = 0.0;
  std::int64_t plane_weighted = 0;
  double plane_weight_sum = 0.0;
  std::span<const std::uint8_t> T_m_p, T_o_m, poses, positions, descriptors, observations;
};

/// A record and the buffers its spans point into.
struct EncodedSubmap {
  SubmapRecord record;
  std::vector<std::uint8_t> T_m_p, T_o_m, poses, positions, descriptors, observations;
};

EncodedSubmap encodeSubmap(const Submap& submap);

/// The landmark BLOBs of a submap or an experience (landmark_positions, _descriptors,
/// _observations): N float32 triples, N x descriptor_bytes, N uint16.
struct LandmarkBlobs {
  std::vector<std::uint8_t> positions, descriptors, observations;
};

/// Throws std::invalid_argument when the three differ in count or the descriptors are not
/// continuous CV_8U.
LandmarkBlobs encodeLandmarks(const Eigen::Matrix3Xf& landmarks_m, const cv::Mat& descriptors,
                              const std::vector<std::uint16_t>& observations);

/// Landmark BLOBs as read from a row, with the row's counts.
struct LandmarkRecord {
  std::int64_t landmark_count = 0;
  std::int64_t descriptor_bytes = 0;
  std::span<const std::uint8_t> positions, descriptors, observations;
};

struct DecodedLandmarks {
  Eigen::Matrix3Xf landmarks_m;
  cv::Mat descriptors;
  std::vector<std::uint16_t> observations;
};

/// Checks every BLOB size against the counts and the positions for finiteness and range
/// (kMaxLocalRangeM); throws std::invalid_argument naming the column.
DecodedLandmarks decodeLandmarks(const LandmarkRecord& record);

/// Decodes and validates a record (edges are not part of it).
Submap decodeSubmap(const SubmapRecord& record);

std::vector<std::uint8_t> encodeTransform(const geometry::Transform& T);
/// Throws std::invalid_argument (naming `column`) for a wrong size, non-finite
/// numbers, a rotation that is not orthonormal or a translation beyond max_translation_m.
geometry::Transform decodeTransform(std::span<const std::uint8_t> blob, const char* column,
                                    double max_translation_m = kMaxLocalRangeM);

}  // namespace vtr::map
