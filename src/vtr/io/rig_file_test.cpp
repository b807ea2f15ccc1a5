#include "vtr/io/rig_file.hpp"

#include <gtest/gtest.h>

#include "vtr/io/stereo_dataset.hpp"
#include "vtr/io/test_folder.hpp"

namespace vtr::io {
namespace {

const std::string kGood =
    "vtr_stereo_rig: 1\n"
    "image: {width: 640, height: 480}\n"
    "intrinsics: {fx: 400.0, fy: 401.0, cx: 320.5, cy: 240.25}\n"
    "baseline: 0.24\n";

/// Loads `text` as a rig file and returns the error message ("" if it loaded).
std::string loadError(const std::string& text, const testing::TestFolder& dir) {
  const auto file = dir.path() / "rig.yaml";
  testing::writeText(file, text);
  try {
    loadRigFile(file);
  } catch (const DatasetError& e) {
    return e.what();
  }
  return "";
}

void expectError(const std::string& text, const std::string& key) {
  testing::TestFolder dir("rig");
  const std::string error = loadError(text, dir);
  EXPECT_NE(error.find((dir.path() / "rig.yaml").string()), std::string::npos) << error;
  EXPECT_NE(error.find(key), std::string::npos) << "want '" << key << "' in: " << error;
}

TEST(RigFile, LoadsTheDocumentedExample) {
  testing::TestFolder dir("rig");
  testing::writeText(dir.path() / "rig.yaml", kGood);
  std::optional<geometry::Transform> T_v_c = geometry::Transform::Identity();
  const camera::StereoRig rig = loadRigFile(dir.path() / "rig.yaml", &T_v_c);
  EXPECT_EQ(rig.width, 640);
  EXPECT_EQ(rig.height, 480);
  EXPECT_DOUBLE_EQ(rig.fx, 400.0);
  EXPECT_DOUBLE_EQ(rig.fy, 401.0);
  EXPECT_DOUBLE_EQ(rig.cx, 320.5);
  EXPECT_DOUBLE_EQ(rig.cy, 240.25);
  EXPECT_DOUBLE_EQ(rig.baseline, 0.24);
  EXPECT_FALSE(T_v_c.has_value());
}

TEST(RigFile, ShippedExampleLoads) {
  std::optional<geometry::Transform> T_v_c;
  const camera::StereoRig rig =
      loadRigFile(std::string(VTR_SOURCE_DIR) + "/config/rig-example.yaml", &T_v_c);
  EXPECT_GT(rig.fb(), 0.0);
  ASSERT_TRUE(T_v_c.has_value());
  // Camera looks along the vehicle's x axis.
  EXPECT_NEAR((T_v_c->linear() * geometry::Vec3::UnitZ()).x(), 1.0, 1e-9);
}

TEST(RigFile, SaveLoadRoundTripIsExact) {
  testing::TestFolder dir("rig");
  const camera::StereoRig rig{721.5377, 721.5377, 609.5593, 172.854, 0.53715065, 1242, 375};
  const geometry::Transform T_v_c =
      geometry::expSE3((geometry::Vec6() << 1.1, -0.3, 0.7, 0.1, -1.4, 0.2).finished());
  saveRigFile(dir.path() / "rig.yaml", rig, T_v_c);
  std::optional<geometry::Transform> loaded;
  const camera::StereoRig back = loadRigFile(dir.path() / "rig.yaml", &loaded);
  EXPECT_EQ(back.fx, rig.fx);
  EXPECT_EQ(back.cy, rig.cy);
  EXPECT_EQ(back.baseline, rig.baseline);
  EXPECT_EQ(back.width, rig.width);
  ASSERT_TRUE(loaded.has_value());
  EXPECT_LT((loaded->matrix() - T_v_c.matrix()).norm(), 1e-12);
}

TEST(RigFile, ErrorsNameTheFileAndTheKey) {
  expectError("image: {width: 640, height: 480}\n", "vtr_stereo_rig");
  expectError(
      "vtr_stereo_rig: 1\nimage: {width: 640, height: 480}\n"
      "intrinsics: {fx: 400.0, fy: 400.0, cx: 320.0, cy: 240.0}\n",
      "'baseline': missing");
  expectError(
      "vtr_stereo_rig: 1\nimage: {width: 640}\n"
      "intrinsics: {fx: 400.0, fy: 400.0, cx: 320.0, cy: 240.0}\nbaseline: 0.2\n",
      "image.height");
  expectError(kGood + "T_v_c: [1, 0, 0, 0]\n", "T_v_c");
  expectError(kGood + "T_v_c: [2,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]\n", "not a rigid transform");
  expectError("vtr_stereo_rig: 2\n", "unsupported version");
  expectError("vtr_stereo_rig: [1\n", "not valid YAML");
}

TEST(RigFile, RejectsNegativeFocalLengthZeroBaselineAndWrongTypes) {
  std::string text = kGood;
  expectError(text.replace(text.find("fx: 400.0"), 9, "fx: -400."), "intrinsics.fx");
  text = kGood;
  expectError(text.replace(text.find("baseline: 0.24"), 14, "baseline: 0"), "'baseline'");
  text = kGood;
  expectError(text.replace(text.find("width: 640"), 10, "width: wide"), "image.width");
  text = kGood;
  expectError(text.replace(text.find("cx: 320.5"), 9, "cx: 9999"), "cx (principal point)");
}

TEST(RigFile, MissingFileIsNamed) {
  try {
    loadRigFile("/nonexistent/rig.yaml");
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/rig.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace vtr::io
