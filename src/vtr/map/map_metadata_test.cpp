// Unit tests of the meta rows of a store: an exact round trip, and bad rows refused with
// std::invalid_argument naming the key.
#include "vtr/map/map_metadata.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace vtr::map {
namespace {

MapMetadata sample() {
  MapMetadata m;
  m.rig = {718.856, 718.8561, 607.1928, 185.2157, 0.5371657, 1241, 376};
  m.T_v_c.translation() = geometry::Vec3(1.0 / 3.0, -0.1, 1.65);
  m.config = R"({"min_spacing_m": 0.5})";
  m.created_utc = "2024-05-01T12:00:00Z";
  m.source = "synthetic";
  return m;
}

/// The message of fromKeyValues on the rows of sample() with `key` set to `value`.
std::string errorWith(const std::string& key, const std::string& value) {
  auto rows = toKeyValues(sample());
  rows[key] = value;
  try {
    fromKeyValues(rows);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(MapMetadata, RoundTripIsExact) {
  const MapMetadata m = fromKeyValues(toKeyValues(sample()));
  EXPECT_TRUE(camera::sameRig(m.rig, sample().rig, 0.0));
  EXPECT_EQ(m.T_v_c.matrix(), sample().T_v_c.matrix());
  EXPECT_EQ(m.config, sample().config);
  EXPECT_EQ(m.descriptor_bytes, 32);
  EXPECT_EQ(errorWith("rig.width", "1241"), "");
}

// Found by fuzz/map_store_rows.cpp: a size beyond int was cast to int (undefined behaviour).
TEST(MapMetadata, SizesMustBeWholeNumbersInRange) {
  EXPECT_EQ(errorWith("rig.width", "1e300"),
            "metadata key 'rig.width' must be an integer in [1, 100000], got 1e300");
  EXPECT_EQ(errorWith("rig.height", "375.5"),
            "metadata key 'rig.height' must be an integer in [1, 100000], got 375.5");
  EXPECT_EQ(errorWith("descriptor_bytes", "9.223372036854776e18"),
            "metadata key 'descriptor_bytes' must be an integer in [1, 256], got "
            "9.223372036854776e18");
  EXPECT_EQ(errorWith("descriptor_bytes", "0"),
            "metadata key 'descriptor_bytes' must be an integer in [1, 256], got 0");
}

// Found by fuzz/map_metadata.cpp: a rig no camera has and a mount that is not a pose were read.
TEST(MapMetadata, InvalidRigOrMountIsRefused) {
  EXPECT_EQ(errorWith("rig.fx", "-400"),
            "metadata key 'rig': invalid stereo calibration: fx (focal length) must be > 0, "
            "got -400");
  EXPECT_EQ(errorWith("rig.baseline", "0"),
            "metadata key 'rig': invalid stereo calibration: baseline must be > 0 metres, got 0");
  EXPECT_EQ(errorWith("T_v_c", "2 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1"),
            "metadata key 'T_v_c' is not a rigid transform (rotation not orthonormal or last row "
            "not 0 0 0 1)");
  EXPECT_EQ(errorWith("T_v_c", "1 0 0 0 0 1 0 0 0 0 1 0 0 0 1 1"),
            "metadata key 'T_v_c' is not a rigid transform (rotation not orthonormal or last row "
            "not 0 0 0 1)");
}

}  // namespace
}  // namespace vtr::map
