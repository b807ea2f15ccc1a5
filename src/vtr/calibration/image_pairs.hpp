#pragma once
// The stereo image pairs of a calibration folder, in one of three layouts:
//
//   DIR/left01.jpg, DIR/right01.jpg ...   names that differ only by left / right: OpenCV's
//   DIR/0_left.jpg, DIR/left-0000.png     sample, MRPT, ROS camera_calibration (side_names.hpp)
//   DIR/left/NAME, DIR/right/NAME          paired by file name
//   DIR/NAME (side_by_side)                each image holds left | right halves
//
// Images: png, jpg, jpeg, bmp, tif, tiff, pgm, ppm. Every problem throws
// CalibrationError naming the file: no images, a left image without a right
// partner (or the reverse), an unreadable image, left/right sizes that differ,
// a pair whose size differs from the first pair's, an odd side-by-side width.
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace vtr::calibration {

struct ImagePair {
  std::string name;  ///< "01" for left01.jpg/right01.jpg (side_names.hpp), the file name otherwise
  std::filesystem::path left, right;  ///< the same file for a side-by-side image
  bool side_by_side = false;
};

/// Lists and pairs the images of `dir`, sorted by name.
std::vector<ImagePair> listImagePairs(const std::filesystem::path& dir, bool side_by_side);

struct PairImages {
  cv::Mat left, right;  ///< CV_8UC1
};

/// Reads a pair as 8-bit gray, split when side by side.
PairImages loadPair(const ImagePair& pair);

}  // namespace vtr::calibration
