#include "vtr/io/vtr_dataset.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "vtr/io/test_folder.hpp"

namespace vtr::io {
namespace {

namespace fs = std::filesystem;

const camera::StereoRig kRig{50.0, 50.0, 32.0, 24.0, 0.2, 64, 48};

cv::Mat pattern(int seed) {
  cv::Mat image(48, 64, CV_8UC1);
  for (int r = 0; r < image.rows; ++r) {
    for (int c = 0; c < image.cols; ++c)
      image.at<uchar>(r, c) = static_cast<uchar>(r * 3 + c + seed);
  }
  return image;
}

geometry::Transform poseAt(double x) {
  return geometry::makeTransform(Eigen::Matrix3d::Identity(), {x, 0.0, 0.0});
}

/// Writes a 3-frame recording with camera ground truth into `dir`.
void writeSmallDataset(const fs::path& dir, const std::optional<geometry::Transform>& T_v_c) {
  VtrDatasetWriter writer(dir, kRig, T_v_c);
  for (int i = 0; i < 3; ++i) writer.add(pattern(i), pattern(i + 7), 0.1 * i, poseAt(i));
  writer.finish();
}

/// The DatasetError message of f(), or "" when it did not throw.
template <typename F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const DatasetError& e) {
    return e.what();
  }
  return "";
}

#define EXPECT_CONTAINS(text, part)                          \
  EXPECT_NE(std::string(text).find(part), std::string::npos) \
      << "want '" << (part) << "' in: " << (text)

TEST(VtrDataset, WriterAndReaderRoundTrip) {
  testing::TestFolder dir("vtr");
  const geometry::Transform T_v_c = poseAt(0.5);
  writeSmallDataset(dir.path(), T_v_c);
  const auto ds = openDataset(dir.path());
  EXPECT_EQ(ds->layout(), "vtr");
  ASSERT_EQ(ds->size(), 3u);
  EXPECT_TRUE(camera::sameRig(ds->rig(), kRig, 1e-12));
  EXPECT_NEAR(ds->T_v_c()->translation().x(), 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(ds->timestamp(2), 0.2);
  const camera::StereoPair images = ds->load(1);
  EXPECT_EQ(cv::norm(images.left, pattern(1), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(images.right, pattern(8), cv::NORM_INF), 0.0);
  const auto gt = ds->groundTruth();
  ASSERT_TRUE(gt.has_value());
  EXPECT_NEAR(gt->T_w_c[2]->translation().x(), 2.0, 1e-12);
}

TEST(VtrDataset, VehicleGroundTruthGoesThroughTheMount) {
  testing::TestFolder dir("vtr");
  {
    VtrDatasetWriter writer(dir.path(), kRig, poseAt(0.5));
    for (int i = 0; i < 2; ++i) writer.add(pattern(i), pattern(i), i, std::nullopt, poseAt(i));
    writer.finish();
  }
  const auto gt = openDataset(dir.path())->groundTruth();
  ASSERT_TRUE(gt.has_value());
  EXPECT_NEAR(gt->T_w_c[1]->translation().x(), 1.5, 1e-12);  // T_w_v * T_v_c
}

TEST(VtrDataset, MissingFolderIsNamed) {
  const std::string error = errorOf([] { openDataset("/nonexistent/vtr_dataset"); });
  EXPECT_CONTAINS(error, "/nonexistent/vtr_dataset");
  EXPECT_CONTAINS(error, "not a stereo dataset");
}

TEST(VtrDataset, AFileIsNotADataset) {
  testing::TestFolder dir("vtr");
  testing::writeText(dir.path() / "file.txt", "x");
  EXPECT_CONTAINS(errorOf([&] { openDataset(dir.path() / "file.txt"); }), "not a folder");
}

TEST(VtrDataset, EmptyFolderIsNotADataset) {
  testing::TestFolder dir("vtr");
  EXPECT_CONTAINS(errorOf([&] { openDataset(dir.path()); }), "not a stereo dataset");
}

TEST(VtrDataset, MissingFrameFileIsNamed) {
  testing::TestFolder dir("vtr");
  writeSmallDataset(dir.path(), std::nullopt);
  fs::remove(dir.path() / "left/000001.png");
  fs::remove(dir.path() / "right/000001.png");
  const std::string error = errorOf([&] { openDataset(dir.path()); });
  EXPECT_CONTAINS(error, "left/000001.png");
  EXPECT_CONTAINS(error, "not found");
}

TEST(VtrDataset, LeftRightCountMismatch) {
  testing::TestFolder dir("vtr");
  writeSmallDataset(dir.path(), std::nullopt);
  fs::copy_file(dir.path() / "right/000000.png", dir.path() / "right/000003.png");
  EXPECT_CONTAINS(errorOf([&] { openDataset(dir.path()); }), "left/right count mismatch");
}

TEST(VtrDataset, CorruptImageIsNamedOnLoad) {
  testing::TestFolder dir("vtr");
  writeSmallDataset(dir.path(), std::nullopt);
  testing::writeText(dir.path() / "left/000001.png", "\x89PNG garbage bytes, not an image");
  const auto ds = openDataset(dir.path());
  EXPECT_NO_THROW(ds->load(0));
  const std::string error = errorOf([&] { ds->load(1); });
  EXPECT_CONTAINS(error, "left/000001.png");
  EXPECT_CONTAINS(error, "corrupt");
}

TEST(VtrDataset, WrongImageSizeIsNamedOnLoad) {
  testing::TestFolder dir("vtr");
  writeSmallDataset(dir.path(), std::nullopt);
  cv::Mat small;
  cv::resize(pattern(0), small, {32, 24});
  VtrDatasetWriter(dir.path() / "other", {50, 50, 16, 12, 0.2, 32, 24}).add(small, small, 0);
  fs::copy_file(dir.path() / "other/left/000000.png", dir.path() / "right/000002.png",
                fs::copy_options::overwrite_existing);
  const std::string error = errorOf([&] { openDataset(dir.path())->load(2); });
  EXPECT_CONTAINS(error, "right/000002.png");
  EXPECT_CONTAINS(error, "32x24 but the calibration says 64x48");
}

TEST(VtrDataset, BadRigFileIsNamed) {
  testing::TestFolder dir("vtr");
  writeSmallDataset(dir.path(), std::nullopt);
  const fs::path rig = dir.path() / "rig.yaml";
  testing::writeText(rig,
                     "vtr_stereo_rig: 1\nimage: {width: 64, height: 48}\n"
                     "intrinsics: {fx: -50, fy: 50, cx: 32, cy: 24}\nbaseline: 0.2\n");
  std::string error = errorOf([&] { openDataset(dir.path()); });
  EXPECT_CONTAINS(error, rig.string());
  EXPECT_CONTAINS(error, "intrinsics.fx");
  testing::writeText(rig,
                     "vtr_stereo_rig: 1\nimage: {width: 64, height: 48}\n"
                     "intrinsics: {fx: 50, fy: 50, cx: 32, cy: 24}\nbaseline: 0.0\n");
  error = errorOf([&] { openDataset(dir.path()); });
  EXPECT_CONTAINS(error, rig.string());
  EXPECT_CONTAINS(error, "baseline");
  testing::writeText(rig, "vtr_stereo_rig: 1\nimage: {width: 64, height: 48}\nbaseline: 0.2\n");
  EXPECT_CONTAINS(errorOf([&] { openDataset(dir.path()); }), "'intrinsics'");
}

TEST(VtrDataset, TimestampsMustCoverEveryFrameInOrder) {
  testing::TestFolder dir("vtr");
  writeSmallDataset(dir.path(), std::nullopt);
  // A line missing (at the end, or in the middle: every later stamp would shift).
  testing::writeText(dir.path() / "times.txt", "0\n0.2\n");
  std::string error = errorOf([&] { openDataset(dir.path()); });
  EXPECT_CONTAINS(error, "times.txt: has 2 timestamps, but there are more frames");
  EXPECT_CONTAINS(error, "left/000002.png has none");
  testing::writeText(dir.path() / "times.txt", "0\n0.2\n0.1\n");
  error = errorOf([&] { openDataset(dir.path()); });
  EXPECT_CONTAINS(error, "times.txt:3: timestamp 0.100000000 is not after the one before");
  testing::writeText(dir.path() / "times.txt", "0\n0.1\nnan\n");
  EXPECT_CONTAINS(errorOf([&] { openDataset(dir.path()); }), "times.txt:3");
}

TEST(VtrDataset, ATimestampsFifoOrHugeFileIsRefusedWithoutReadingIt) {
  testing::TestFolder dir("vtr");
  writeSmallDataset(dir.path(), std::nullopt);
  const fs::path times = dir.path() / "times.txt";
  fs::remove(times);
  ASSERT_EQ(::mkfifo(times.c_str(), 0600), 0);  // would block a reader forever
  EXPECT_EQ(errorOf([&] { openDataset(dir.path()); }),
            times.string() + ": is a FIFO, not a regular timestamps file");
  fs::remove(times);
  testing::writeText(times, "0\n0.1\n0.2\n");
  fs::resize_file(times, std::uintmax_t{65} << 20);  // sparse: nothing written to the disk
  EXPECT_EQ(errorOf([&] { openDataset(dir.path()); }),
            times.string() +
                ": timestamps file is 68157440 bytes (65 MiB), more than the cap "
                "of 67108864 bytes (64 MiB)");
}

TEST(VtrDataset, BadTimesAndGroundTruthAreNamed) {
  testing::TestFolder dir("vtr");
  writeSmallDataset(dir.path(), std::nullopt);
  testing::writeText(dir.path() / "times.txt", "0\n0.1\nnoon\n");
  EXPECT_CONTAINS(errorOf([&] { openDataset(dir.path()); }), "times.txt:3");
  testing::writeText(dir.path() / "times.txt", "0\n0.1\n0.2\n");
  testing::writeText(dir.path() / "groundtruth_camera.tum", "0 0 0 0 0 0 0 1\n");
  const std::string error = errorOf([&] { openDataset(dir.path()); });
  EXPECT_CONTAINS(error, "groundtruth_camera.tum");
  EXPECT_CONTAINS(error, "1 poses for 3 frames");
}

/// A smooth random texture of the rig's size (interpolation barely changes it).
cv::Mat texture(cv::Size size, int seed) {
  cv::Mat noise(size, CV_8UC1);
  cv::theRNG().state = static_cast<std::uint64_t>(seed);
  cv::randu(noise, 0, 255);
  cv::Mat smooth;
  cv::GaussianBlur(noise, smooth, {0, 0}, 2.0);
  cv::normalize(smooth, smooth, 0, 255, cv::NORM_MINMAX);
  return smooth;
}

RigFile rawRig() {
  camera::RawStereo raw;
  raw.size = {160, 120};
  raw.left.K = {101, 0, 81, 0, 102, 59, 0, 0, 1};
  raw.left.distortion = {-0.25, 0.06, 0.001, 0.0, 0.0};
  raw.right.K = {99, 0, 79, 0, 99, 61, 0, 0, 1};
  raw.right.distortion = {-0.22, 0.05, 0.0, 0.0};
  raw.T_r_l = geometry::makeTransform(geometry::expSO3({0.01, 0.02, -0.005}), {-0.1, 0.001, 0});
  const camera::RectifiedStereo r = camera::rectify(raw, "test");
  RigFile f(r.rig);
  f.raw = r.raw;
  return f;
}

double meanDifference(const cv::Mat& a, const cv::Mat& b, int margin) {
  const cv::Rect inner(margin, margin, a.cols - 2 * margin, a.rows - 2 * margin);
  cv::Mat diff;
  cv::absdiff(a(inner), b(inner), diff);
  return cv::mean(diff)[0];
}

TEST(VtrDataset, RawRecordingIsRectifiedOnReading) {
  testing::TestFolder dir("vtr");
  const RigFile rig_file = rawRig();
  const cv::Size size(rig_file.rig.width, rig_file.rig.height);
  const cv::Mat left = texture(size, 1), right = texture(size, 2);
  cv::Mat raw_left, raw_right;
  camera::distortMaps(*rig_file.raw, rig_file.rig).apply(left, right, &raw_left, &raw_right);
  VtrDatasetWriter writer(dir.path(), rig_file);
  writer.add(raw_left, raw_right, 0.0);
  EXPECT_CONTAINS(errorOf([&] { writer.add(left(cv::Rect(0, 0, 80, 60)), right, 0.1); }),
                  "160x120 (raw size)");
  writer.finish();
  const auto ds = openDataset(dir.path());
  EXPECT_TRUE(camera::sameRig(ds->rig(), rig_file.rig, 1e-12));
  const camera::StereoPair back = ds->load(0);
  EXPECT_NE(cv::norm(raw_left, left, cv::NORM_L1), 0.0);
  // Distorted and rectified again: the same images up to two interpolations.
  EXPECT_LT(meanDifference(back.left, left, 12), 2.0);
  EXPECT_LT(meanDifference(back.right, right, 12), 2.0);
}

TEST(VtrDataset, SideBySideFramesAreSplit) {
  testing::TestFolder dir("vtr");
  RigFile rig_file(kRig);
  rig_file.frames = FrameLayout::kSideBySide;
  VtrDatasetWriter writer(dir.path(), rig_file);
  for (int i = 0; i < 2; ++i) writer.add(pattern(i), pattern(i + 7), 0.1 * i);
  writer.finish();
  EXPECT_TRUE(fs::exists(dir.path() / "stereo/000001.png"));
  EXPECT_FALSE(fs::exists(dir.path() / "left"));
  const auto ds = openDataset(dir.path());
  ASSERT_EQ(ds->size(), 2u);
  const camera::StereoPair images = ds->load(1);
  EXPECT_EQ(cv::norm(images.left, pattern(1), cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(images.right, pattern(8), cv::NORM_INF), 0.0);
  cv::imwrite((dir.path() / "stereo/000001.png").string(), pattern(1));
  EXPECT_CONTAINS(errorOf([&] { openDataset(dir.path())->load(1); }), "128x48");
  fs::remove_all(dir.path() / "stereo");
  EXPECT_CONTAINS(errorOf([&] { openDataset(dir.path()); }), "stereo");
}

}  // namespace
}  // namespace vtr::io
