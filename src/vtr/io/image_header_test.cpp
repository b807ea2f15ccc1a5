// Image sizes are read from the headers of PNG, JPEG, PNM, BMP and TIFF files as OpenCV
// writes them, and an image of the wrong size or over the cap is refused before decoding.
#include "vtr/io/image_header.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <opencv2/imgcodecs.hpp>

#include "vtr/io/dataset_files.hpp"
#include "vtr/io/stereo_dataset.hpp"
#include "vtr/io/test_folder.hpp"

namespace vtr::io {
namespace {

namespace fs = std::filesystem;

/// A PNG of `width` x `height` that is only its signature and IHDR: what a 30000x30000
/// image looks like to a reader before it decodes anything.
void writePngHeader(const fs::path& file, std::uint32_t width, std::uint32_t height) {
  const auto be32 = [](std::uint32_t v) {
    return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16),
                       static_cast<char>(v >> 8), static_cast<char>(v)};
  };
  std::ofstream(file, std::ios::binary)
      << std::string("\x89PNG\r\n\x1a\n", 8) << be32(13) << "IHDR" << be32(width) << be32(height)
      << std::string("\x08\x00\x00\x00\x00", 5) << be32(0);
}

std::string errorOf(const fs::path& file, cv::Size expected) {
  try {
    readGrayImage(file, expected);
  } catch (const DatasetError& e) {
    return e.what();
  }
  return "";
}

TEST(ImageHeader, SizesOfEveryFormatOpenCvWrites) {
  testing::TestFolder dir("image_header");
  const cv::Mat gray(37, 53, CV_8UC1, cv::Scalar(90));
  const cv::Mat colour(37, 53, CV_8UC3, cv::Scalar(10, 90, 200));
  for (const char* name : {"a.png", "a.jpg", "a.pgm", "a.ppm", "a.bmp", "a.tif", "b.png", "b.jpg",
                           "b.bmp", "b.tiff"}) {
    const fs::path file = dir.path() / name;
    const bool gray_file = name[0] == 'a' && std::string(name) != "a.ppm";
    ASSERT_TRUE(cv::imwrite(file.string(), gray_file ? gray : colour)) << name;
    const std::optional<ImageHeaderSize> size = readImageHeaderSize(file);
    ASSERT_TRUE(size.has_value()) << name;
    EXPECT_EQ(size->width, 53) << name;
    EXPECT_EQ(size->height, 37) << name;
  }
}

TEST(ImageHeader, PnmCommentsAndBrokenHeaders) {
  testing::TestFolder dir("image_header");
  testing::writeText(dir.path() / "c.pgm", "P5\n# a comment 9 9\n640 # width\n480\n255\n");
  const auto size = readImageHeaderSize(dir.path() / "c.pgm");
  ASSERT_TRUE(size.has_value());
  EXPECT_EQ(size->width, 640);
  EXPECT_EQ(size->height, 480);
  testing::writeText(dir.path() / "cut.png", "\x89PNG\r\n\x1a\n\x00\x00");
  EXPECT_FALSE(readImageHeaderSize(dir.path() / "cut.png").has_value());
  testing::writeText(dir.path() / "cut.jpg", "\xFF\xD8\xFF\xE0\x00\x10JFIF");
  EXPECT_FALSE(readImageHeaderSize(dir.path() / "cut.jpg").has_value());
  testing::writeText(dir.path() / "text.png", "not an image");
  EXPECT_FALSE(readImageHeaderSize(dir.path() / "text.png").has_value());
  EXPECT_FALSE(readImageHeaderSize(dir.path() / "missing.png").has_value());
}

TEST(ImageHeader, AHugeImageIsRefusedFromItsHeaderNamingBothSizes) {
  testing::TestFolder dir("image_header");
  const fs::path huge = dir.path() / "000000.png";
  writePngHeader(huge, 30000, 30000);  // 33 bytes: decoding would first allocate 900 MB
  EXPECT_EQ(errorOf(huge, {1242, 375}),
            huge.string() + ": image is 30000x30000 but the calibration says 1242x375");
  EXPECT_EQ(errorOf(huge, {}), huge.string() +
                                   ": image is 30000x30000 (900000000 pixels), more than the "
                                   "cap of 50000000");
  EXPECT_EQ(errorOf(huge, {30000, 30000}),
            huge.string() +
                ": image is 30000x30000 (900000000 pixels), more than the cap of "
                "50000000");
}

TEST(ImageHeader, AGoodImageOfTheRightSizeIsDecoded) {
  testing::TestFolder dir("image_header");
  const fs::path file = dir.path() / "good.png";
  cv::imwrite(file.string(), cv::Mat(24, 32, CV_8UC1, cv::Scalar(7)));
  const cv::Mat image = readGrayImage(file, {32, 24});
  EXPECT_EQ(image.cols, 32);
  EXPECT_EQ(image.at<unsigned char>(3, 3), 7);
  EXPECT_EQ(errorOf(file, {64, 48}),
            file.string() + ": image is 32x24 but the calibration says 64x48");
}

}  // namespace
}  // namespace vtr::io
