#include "vtr/io/rig_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <iterator>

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

TEST(RigFile, ShippedRawExampleLoads) {
  const RigFile f = readRigFile(std::string(VTR_SOURCE_DIR) + "/config/rig-sim-raw.yaml");
  ASSERT_TRUE(f.raw.has_value());
  EXPECT_EQ(f.frames, FrameLayout::kSeparate);
  EXPECT_DOUBLE_EQ(f.rig.fx, 400.0);  // the simulator's camera
  EXPECT_DOUBLE_EQ(f.rig.baseline, 0.24);
  EXPECT_EQ(f.raw->left.distortion.size(), 5u);
  EXPECT_FALSE(f.T_v_c.has_value());
}

/// A raw pair as vtr calibrate writes it: two distorted cameras, rectified.
RigFile rawRigFile() {
  camera::RawStereo raw;
  raw.size = {640, 480};
  raw.left.K = {410, 0, 322, 0, 412, 238, 0, 0, 1};
  raw.left.distortion = {-0.28, 0.08, 0.0005, -0.0003, 0.01};
  raw.right.K = {405, 0, 318, 0, 405, 243, 0, 0, 1};
  raw.right.distortion = {-0.27, 0.07, 0.0, 0.0};
  raw.T_r_l = geometry::makeTransform(geometry::expSO3({0.009, 0.017, -0.004}), {-0.12, 0.002, 0});
  const camera::RectifiedStereo r = camera::rectify(raw, "test");
  RigFile f(r.rig);
  f.raw = r.raw;
  return f;
}

TEST(RigFile, RawSectionRoundTripsExactly) {
  testing::TestFolder dir("rig");
  RigFile f = rawRigFile();
  f.frames = FrameLayout::kSideBySide;
  writeRigFile(dir.path() / "rig.yaml", f);
  const RigFile back = readRigFile(dir.path() / "rig.yaml");
  ASSERT_TRUE(back.raw.has_value());
  EXPECT_EQ(back.frames, FrameLayout::kSideBySide);
  EXPECT_TRUE(camera::sameRig(back.rig, f.rig, 1e-15));
  EXPECT_EQ(back.raw->size, f.raw->size);
  EXPECT_EQ(back.raw->left.distortion, f.raw->left.distortion);
  EXPECT_EQ(back.raw->right.distortion.size(), 4u);
  EXPECT_EQ(back.raw->right.K(1, 2), 243.0);
  EXPECT_LT((back.raw->T_r_l.matrix() - f.raw->T_r_l.matrix()).norm(), 1e-15);
  EXPECT_LT((back.raw->C_rr_r - f.raw->C_rr_r).norm(), 1e-15);
  EXPECT_EQ(back.storedImageSize(), cv::Size(640, 480));
  // The old reader's view of the same file: the rectified rig.
  EXPECT_TRUE(camera::sameRig(loadRigFile(dir.path() / "rig.yaml"), f.rig, 1e-15));
}

TEST(RigFile, BadRawSectionIsNamed) {
  testing::TestFolder dir("rig");
  const auto file = dir.path() / "rig.yaml";
  writeRigFile(file, rawRigFile());
  std::ifstream in(file);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  expectError(replaced("    distortion:", "    distortion_coeffs:"),
              "raw.left.distortion_coeffs': unknown key");
  expectError(replaced("  T_r_l: [", "  T_r_l: [7, "), "raw.T_r_l': needs 16 numbers, has 17");
  expectError(replaced("baseline: 0.12", "baseline: 0.13"), "'raw': rectified right camera at");
  expectError(replaced("  image: {width: 640, height: 480}\n  left",
                       "  image: {width: 640, height: 490}\n  left"),
              "'raw': rectified size 640x480 differs from the raw size 640x490");
  expectError(replaced("    C_rect_raw: [0.", "    C_rect_raw: [2."),
              "raw.left.C_rect_raw': not a rotation");
  expectError(good + "frames: interleaved\n", "'frames': must be 'separate' or 'side-by-side'");
  std::string no_right = good.substr(0, good.find("  right:"));
  expectError(no_right, "'raw.right': missing");
  // Found by fuzz/rig_file.cpp: a key that is not a plain name (a YAML complex key) escaped
  // as YAML::TypedBadConversion.
  expectError(replaced("  left:\n    intrinsics", "  left:\n    ? {a: 1}\n    : 2\n    intrinsics"),
              "'raw.left.?': a key must be a plain name");
  expectError(replaced("  left:\n", "  ? [left]\n  : 1\n  left:\n"),
              "'raw.?': a key must be a plain name");
}

TEST(RigFile, MissingFileIsNamed) {
  try {
    loadRigFile("/nonexistent/rig.yaml");
    FAIL();
  } catch (const DatasetError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/rig.yaml"), std::string::npos);
  }
}

TEST(RigFile, ASecondYamlDocumentIsRefused) {
  testing::TestFolder dir("rig");
  EXPECT_EQ(loadError(kGood + "---\nbaseline: 0.5\n", dir),
            (dir.path() / "rig.yaml").string() +
                ": holds 2 YAML documents (the second starts at line 5, '---'); vtr reads one");
}

TEST(RigFile, FifosDevicesAndHugeFilesAreRefusedWithoutReadingThem) {
  testing::TestFolder dir("rig");
  const auto fifo = dir.path() / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto errorOf = [](const std::filesystem::path& file) -> std::string {
    try {
      readRigFile(file);
    } catch (const DatasetError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(errorOf(fifo), fifo.string() + ": is a FIFO, not a regular rig file");
  EXPECT_EQ(errorOf("/dev/zero"), "/dev/zero: is a character device, not a regular rig file");
  const auto big = dir.path() / "big.yaml";
  testing::writeText(big, kGood + "# " + std::string(std::size_t{2} << 20, 'x') + "\n");
  EXPECT_EQ(errorOf(big), big.string() + ": rig file is " +
                              std::to_string(std::filesystem::file_size(big)) +
                              " bytes, more than the cap of 1048576 bytes (1 MiB)");
}

}  // namespace
}  // namespace vtr::io
