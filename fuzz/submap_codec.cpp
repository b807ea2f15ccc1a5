// Fuzz target: the submap row decoder of the map store (map/submap_codec.hpp), decodeSubmap
// on a SubmapRecord made from the input:
//
//   12 little-endian 8-byte scalars (missing ones are 0): id, path_length_m, pose_count,
//   landmark_count, descriptor_bytes, plane_method, plane_n[3], plane_b, plane_weighted,
//   plane_weight_sum; then six BLOBs, each a 4-byte length and its bytes (cut at the end of
//   the input): T_m_p, T_o_m, poses, landmark_positions, landmark_descriptors,
//   landmark_observations.
//
// A refusal is std::invalid_argument naming a column. A decoded submap must hold finite
// numbers only and encode back to the same record (scalars and BLOBs byte for byte).
// VTR_FUZZ_WRITE_SEEDS=DIR writes seed inputs (valid rows) to DIR and exits.
#include "vtr/map/submap_codec.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "fuzz_support.hpp"
#include "map_fixtures.hpp"

namespace {

using vtr::map::SubmapRecord;
using Blob = std::span<const std::uint8_t>;

constexpr std::size_t kScalarCount = 12;

template <class T>
void scalar(T& value, std::size_t index, const std::uint8_t* data, std::size_t size) {
  static_assert(sizeof(T) == 8);
  if ((index + 1) * 8 <= size) std::memcpy(&value, data + index * 8, 8);
}

/// The record of an input (its BLOB spans point into the input).
SubmapRecord parse(const std::uint8_t* data, std::size_t size) {
  SubmapRecord r;
  scalar(r.id, 0, data, size);
  scalar(r.path_length_m, 1, data, size);
  scalar(r.pose_count, 2, data, size);
  scalar(r.landmark_count, 3, data, size);
  scalar(r.descriptor_bytes, 4, data, size);
  scalar(r.plane_method, 5, data, size);
  for (int i = 0; i < 3; ++i) scalar(r.plane_n[i], 6 + static_cast<std::size_t>(i), data, size);
  scalar(r.plane_b, 9, data, size);
  scalar(r.plane_weighted, 10, data, size);
  scalar(r.plane_weight_sum, 11, data, size);
  std::size_t at = kScalarCount * 8;
  for (Blob SubmapRecord::*blob :
       {&SubmapRecord::T_m_p, &SubmapRecord::T_o_m, &SubmapRecord::poses, &SubmapRecord::positions,
        &SubmapRecord::descriptors, &SubmapRecord::observations}) {
    std::uint32_t length = 0;
    if (at + 4 <= size) std::memcpy(&length, data + at, 4);
    at = std::min(size, at + 4);
    const std::size_t bytes = std::min<std::size_t>(length, size - at);
    r.*blob = Blob(data + at, bytes);
    at += bytes;
  }
  return r;
}

std::vector<std::uint8_t> serialize(const SubmapRecord& r) {
  std::vector<std::uint8_t> out;
  const auto put = [&](const void* p, std::size_t n) {
    out.insert(out.end(), static_cast<const std::uint8_t*>(p),
               static_cast<const std::uint8_t*>(p) + n);
  };
  put(&r.id, 8), put(&r.path_length_m, 8), put(&r.pose_count, 8), put(&r.landmark_count, 8);
  put(&r.descriptor_bytes, 8), put(&r.plane_method, 8), put(r.plane_n, 24), put(&r.plane_b, 8);
  put(&r.plane_weighted, 8), put(&r.plane_weight_sum, 8);
  for (const Blob& blob : {r.T_m_p, r.T_o_m, r.poses, r.positions, r.descriptors, r.observations}) {
    const auto length = static_cast<std::uint32_t>(blob.size());
    put(&length, 4);
    put(blob.data(), blob.size());
  }
  return out;
}

void checkFinite(const vtr::map::Submap& s) {
  bool finite = s.T_m_p.matrix().allFinite() && s.T_o_m.matrix().allFinite() &&
                s.plane.n.allFinite() && std::isfinite(s.plane.b) &&
                std::isfinite(s.plane.weight_sum) && std::isfinite(s.path_length_m) &&
                s.landmarks_m.allFinite();
  for (const auto& pose : s.reference)
    finite = finite && pose.T_p_v.matrix().allFinite() && std::isfinite(pose.timestamp);
  if (!finite) vtr::fuzz::finding("a decoded submap holds a non-finite number");
}

void checkReencodes(const SubmapRecord& r, const vtr::map::Submap& s) {
  vtr::map::EncodedSubmap e;
  vtr::fuzz::mustSucceed([&] { e = vtr::map::encodeSubmap(s); }, "encoding a decoded submap");
  if (serialize(e.record) != serialize(r))
    vtr::fuzz::finding("a decoded submap does not encode back to the same row");
}

void writeSeeds(const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  int n = 0;
  for (const auto& submap : vtr::fuzz::fixtureSubmaps()) {
    const std::vector<std::uint8_t> bytes = serialize(vtr::map::encodeSubmap(submap).record);
    std::ofstream(dir / ("submap-" + std::to_string(n++) + ".bin"), std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
  }
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("VTR_FUZZ_WRITE_SEEDS")) {
    writeSeeds(dir);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const SubmapRecord record = parse(data, size);
  vtr::map::Submap submap;
  try {
    submap = vtr::map::decodeSubmap(record);
  } catch (const std::invalid_argument& e) {
    if (std::strlen(e.what()) == 0) vtr::fuzz::finding("an empty error message");
    return 0;
  } catch (const std::exception& e) {
    vtr::fuzz::finding(std::string("unexpected exception ") + typeid(e).name() + ": " + e.what());
  }
  checkFinite(submap);
  checkReencodes(record, submap);
  return 0;
}
