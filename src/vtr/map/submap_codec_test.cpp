// Unit tests of the submap row codec: an exact round trip, the BLOB sizes and byte layout
// of docs/map-format.md, and every corrupt record rejected with std::invalid_argument
// naming the column and the problem.
#include "vtr/map/submap_codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>

#include "vtr/map/testing/synthetic_route.hpp"

namespace vtr::map {
namespace {

using testing::syntheticSubmap;

/// The message of the std::invalid_argument that `f` throws, or "" if none.
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

/// An encoded submap whose BLOBs may be edited: `record` points into the copies.
struct EditableRecord {
  explicit EditableRecord(const Submap& s) : encoded(encodeSubmap(s)) { repoint(); }
  void repoint() {
    SubmapRecord& r = encoded.record;
    r.T_m_p = encoded.T_m_p, r.T_o_m = encoded.T_o_m, r.poses = encoded.poses;
    r.positions = encoded.positions, r.descriptors = encoded.descriptors;
    r.observations = encoded.observations;
  }
  std::string decodeError() {
    repoint();
    return errorOf([&] { decodeSubmap(encoded.record); });
  }
  EncodedSubmap encoded;
};

void putDouble(std::vector<std::uint8_t>& blob, std::size_t offset, double value) {
  std::memcpy(blob.data() + offset, &value, 8);
}

TEST(SubmapCodec, RoundTripIsExact) {
  const Submap s = syntheticSubmap(SubmapId{4}, 250, 7, 3);
  const Submap d = decodeSubmap(encodeSubmap(s).record);
  EXPECT_EQ(d.id, SubmapId{4});
  EXPECT_EQ(d.path_length_m, s.path_length_m);
  EXPECT_EQ(d.T_m_p.matrix(), s.T_m_p.matrix());
  EXPECT_EQ(d.T_o_m.matrix(), s.T_o_m.matrix());
  EXPECT_EQ(d.plane.n, s.plane.n);
  EXPECT_EQ(d.plane.b, s.plane.b);
  EXPECT_EQ(d.plane.method, s.plane.method);
  EXPECT_EQ(d.plane.weighted_landmarks, 250 / 3);
  EXPECT_EQ(d.plane.weight_sum, s.plane.weight_sum);
  ASSERT_EQ(d.reference.size(), 7u);
  for (std::size_t k = 0; k < 7; ++k) {
    EXPECT_EQ(d.reference[k].T_p_v.matrix(), s.reference[k].T_p_v.matrix());
    EXPECT_EQ(d.reference[k].frame_index, 40 + static_cast<std::int64_t>(k));
    EXPECT_EQ(d.reference[k].timestamp, s.reference[k].timestamp);
  }
  EXPECT_EQ(d.landmarks_m, s.landmarks_m);
  ASSERT_EQ(d.descriptors.rows, 250);
  ASSERT_EQ(d.descriptors.cols, 32);
  EXPECT_EQ(cv::norm(d.descriptors, s.descriptors, cv::NORM_L1), 0.0);
  EXPECT_EQ(d.observations, s.observations);
  EXPECT_TRUE(d.edges.empty());  // edges live in their own table
}

TEST(SubmapCodec, BlobSizesAndLayoutFollowTheFormat) {
  Submap s = syntheticSubmap(SubmapId{1}, 10, 3);
  s.T_m_p.translation() = geometry::Vec3(1.5, -2.0, 0.25);
  const EncodedSubmap e = encodeSubmap(s);
  EXPECT_EQ(e.T_m_p.size(), 96u);
  EXPECT_EQ(e.T_o_m.size(), 96u);
  EXPECT_EQ(e.poses.size(), 3u * 112u);
  EXPECT_EQ(e.positions.size(), 10u * 12u);
  EXPECT_EQ(e.descriptors.size(), 10u * 32u);
  EXPECT_EQ(e.observations.size(), 10u * 2u);
  EXPECT_EQ(e.record.pose_count, 3);
  EXPECT_EQ(e.record.landmark_count, 10);
  EXPECT_EQ(e.record.descriptor_bytes, 32);
  double v[12];
  std::memcpy(v, e.T_m_p.data(), 96);  // rotation row-major, then translation
  EXPECT_EQ(v[1], s.T_m_p.linear()(0, 1));
  EXPECT_EQ(v[3], s.T_m_p.linear()(1, 0));
  EXPECT_EQ(v[9], 1.5);
  EXPECT_EQ(v[10], -2.0);
  EXPECT_EQ(v[11], 0.25);
  std::int64_t frame = 0;  // pose 2: transform, timestamp, then the frame index
  std::memcpy(&frame, e.poses.data() + 2 * 112 + 104, 8);
  EXPECT_EQ(frame, 12);
  float y = 0;  // landmark 4, y: column-major 3 x N float32
  std::memcpy(&y, e.positions.data() + (3 * 4 + 1) * 4, 4);
  EXPECT_EQ(y, s.landmarks_m(1, 4));
}

TEST(SubmapCodec, SubmapWithoutLandmarksRoundTrips) {
  Submap s = syntheticSubmap(SubmapId{0}, 0, 2);
  EXPECT_EQ(encodeSubmap(s).record.descriptor_bytes, 32);  // a 0 x 32 descriptor matrix
  s.descriptors = cv::Mat();
  const EncodedSubmap e = encodeSubmap(s);
  EXPECT_EQ(e.record.descriptor_bytes, 1);  // no descriptor width: stored as 1, a valid row
  EXPECT_TRUE(e.positions.empty());
  const Submap d = decodeSubmap(e.record);
  EXPECT_EQ(d.landmarkCount(), 0u);
  EXPECT_EQ(d.reference.size(), 2u);
}

TEST(SubmapCodec, MismatchedLandmarkArraysAreNotEncoded) {
  Submap s = syntheticSubmap(SubmapId{3}, 20);
  s.observations.pop_back();
  EXPECT_EQ(errorOf([&] { encodeSubmap(s); }),
            "submap 3: landmark positions, descriptors and observations differ in count");
}

TEST(SubmapCodec, WrongBlobSizesNameTheColumn) {
  EditableRecord r(syntheticSubmap(SubmapId{2}, 40, 5));
  r.encoded.poses.pop_back();
  EXPECT_EQ(r.decodeError(), "poses has 559 bytes, expected 560 (5 poses x 112)");
  r = EditableRecord(syntheticSubmap(SubmapId{2}, 40, 5));
  r.encoded.positions.resize(12 * 39);
  EXPECT_EQ(r.decodeError(),
            "landmark_positions has 468 bytes, expected 480 (40 landmarks x 3 float32)");
  r = EditableRecord(syntheticSubmap(SubmapId{2}, 40, 5));
  r.encoded.descriptors.push_back(0);
  EXPECT_EQ(r.decodeError(),
            "landmark_descriptors has 1281 bytes, expected 1280 (40 landmarks x 32)");
  r = EditableRecord(syntheticSubmap(SubmapId{2}, 40, 5));
  r.encoded.observations.clear();
  EXPECT_EQ(r.decodeError(),
            "landmark_observations has 0 bytes, expected 80 (40 landmarks x uint16)");
  r = EditableRecord(syntheticSubmap(SubmapId{2}, 40, 5));
  r.encoded.T_o_m.resize(95);
  EXPECT_EQ(r.decodeError(), "T_o_m has 95 bytes, expected 96 (12 float64)");
}

TEST(SubmapCodec, BadNumbersNameTheColumn) {
  const Submap s = syntheticSubmap(SubmapId{2}, 40, 5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EditableRecord r(s);
  putDouble(r.encoded.T_m_p, 9 * 8, nan);
  EXPECT_EQ(r.decodeError(), "T_m_p holds a non-finite number");
  r = EditableRecord(s);
  putDouble(r.encoded.T_m_p, 0, 2.0);
  EXPECT_EQ(r.decodeError(), "T_m_p has a rotation that is not orthonormal");
  r = EditableRecord(s);
  putDouble(r.encoded.poses, 112 + 96, nan);
  EXPECT_EQ(r.decodeError(), "poses holds a non-finite timestamp");
  r = EditableRecord(s);
  const float inf = std::numeric_limits<float>::infinity();
  std::memcpy(r.encoded.positions.data() + 4 * 7, &inf, 4);
  EXPECT_EQ(r.decodeError(), "landmark_positions holds a non-finite number");
  // Finite garbage, as a stray write leaves it: far beyond any landmark or pose.
  r = EditableRecord(s);
  const float far = 3e7f;
  std::memcpy(r.encoded.positions.data() + 4 * 7, &far, 4);
  EXPECT_EQ(r.decodeError(), "landmark_positions holds a coordinate beyond 100 km of the submap");
  r = EditableRecord(s);
  putDouble(r.encoded.poses, 112 + 9 * 8, -2e9);
  EXPECT_EQ(r.decodeError(), "poses has a translation beyond 100 km");
}

TEST(SubmapCodec, BadCountsAndScalarsNameTheColumn) {
  const Submap s = syntheticSubmap(SubmapId{2}, 40, 5);
  const auto error = [&](auto edit) {
    EditableRecord r(s);
    edit(r.encoded.record);
    return r.decodeError();
  };
  EXPECT_EQ(error([](SubmapRecord& r) { r.pose_count = 0; }), "pose_count is 0");
  EXPECT_EQ(error([](SubmapRecord& r) { r.landmark_count = -1; }), "landmark_count is -1");
  EXPECT_EQ(error([](SubmapRecord& r) { r.descriptor_bytes = 300; }), "descriptor_bytes is 300");
  EXPECT_EQ(error([](SubmapRecord& r) { r.plane_method = 4; }), "plane_method is 4");
  EXPECT_EQ(error([](SubmapRecord& r) { r.path_length_m = -1.0; }), "path_length_m is invalid");
  EXPECT_EQ(error([](SubmapRecord& r) { r.plane_n[1] *= 1.01; }),
            "plane normal is not a finite unit vector");
  EXPECT_EQ(error([](SubmapRecord& r) { r.plane_b = std::numeric_limits<double>::infinity(); }),
            "plane normal is not a finite unit vector");
  EXPECT_EQ(error([](SubmapRecord& r) { r.landmark_count = 41; }),
            "landmark_positions has 480 bytes, expected 492 (41 landmarks x 3 float32)");
}

// Found by fuzz/submap_codec.cpp: a plane_weighted beyond int was cut to garbage, a NaN
// plane_weight_sum was accepted.
TEST(SubmapCodec, BadPlaneFitSummaryNamesTheColumn) {
  const Submap s = syntheticSubmap(SubmapId{2}, 40, 5);
  const auto error = [&](auto edit) {
    EditableRecord r(s);
    edit(r.encoded.record);
    return r.decodeError();
  };
  EXPECT_EQ(error([](SubmapRecord& r) { r.plane_weighted = (std::int64_t{7} << 56) + 3; }),
            "plane_weighted is 504403158265495555");
  EXPECT_EQ(error([](SubmapRecord& r) { r.plane_weighted = -1; }), "plane_weighted is -1");
  EXPECT_EQ(error([](SubmapRecord& r) { r.plane_weight_sum = std::nan(""); }),
            "plane_weight_sum is invalid");
  EXPECT_EQ(error([](SubmapRecord& r) { r.plane_weight_sum = -0.5; }),
            "plane_weight_sum is invalid");
  EXPECT_EQ(error([](SubmapRecord& r) { r.plane_weighted = 10000000; }), "");
}

TEST(SubmapCodec, TransformRoundTripAndWrongSize) {
  const geometry::Transform T = syntheticSubmap(SubmapId{5}, 1).T_o_m;
  const std::vector<std::uint8_t> blob = encodeTransform(T);
  ASSERT_EQ(blob.size(), kTransformBytes);
  EXPECT_EQ(decodeTransform(blob, "T_from_to").matrix(), T.matrix());
  const std::vector<std::uint8_t> longer(97, 0);
  EXPECT_EQ(errorOf([&] { decodeTransform(longer, "T_from_to"); }),
            "T_from_to has 97 bytes, expected 96 (12 float64)");
}

}  // namespace
}  // namespace vtr::map
