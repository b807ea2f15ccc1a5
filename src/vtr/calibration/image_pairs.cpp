#include "vtr/calibration/image_pairs.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "vtr/calibration/calibration_error.hpp"
#include "vtr/io/image_header.hpp"

namespace vtr::calibration {
namespace {

namespace fs = std::filesystem;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool isImage(const fs::path& file) {
  static const std::vector<std::string> kExtensions{".png", ".jpg",  ".jpeg", ".bmp",
                                                    ".tif", ".tiff", ".pgm",  ".ppm"};
  const std::string ext = lower(file.extension().string());
  return fs::is_regular_file(file) &&
         std::find(kExtensions.begin(), kExtensions.end(), ext) != kExtensions.end();
}

std::vector<fs::path> imagesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (isImage(entry.path())) files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

/// Pairs two name -> file maps; a name on one side only is an error.
std::vector<ImagePair> pairUp(const std::map<std::string, fs::path>& left,
                              const std::map<std::string, fs::path>& right) {
  for (const auto& [name, file] : left) {
    if (!right.count(name)) {
      throw CalibrationError(file.string() + ": no right image to pair it with (" +
                             std::to_string(left.size()) + " left images, " +
                             std::to_string(right.size()) + " right)");
    }
  }
  for (const auto& [name, file] : right) {
    if (!left.count(name)) {
      throw CalibrationError(file.string() + ": no left image to pair it with (" +
                             std::to_string(left.size()) + " left images, " +
                             std::to_string(right.size()) + " right)");
    }
  }
  std::vector<ImagePair> pairs;
  for (const auto& [name, file] : left) pairs.push_back({name, file, right.at(name), false});
  return pairs;
}

std::vector<ImagePair> prefixedPairs(const fs::path& dir) {
  std::map<std::string, fs::path> left, right;
  for (const fs::path& file : imagesIn(dir)) {
    const std::string name = lower(file.filename().string());
    if (name.starts_with("left")) left[file.stem().string().substr(4)] = file;
    if (name.starts_with("right")) right[file.stem().string().substr(5)] = file;
  }
  return pairUp(left, right);
}

std::vector<ImagePair> folderPairs(const fs::path& dir) {
  std::map<std::string, fs::path> left, right;
  for (const fs::path& file : imagesIn(dir / "left")) left[file.filename().string()] = file;
  for (const fs::path& file : imagesIn(dir / "right")) right[file.filename().string()] = file;
  return pairUp(left, right);
}

cv::Mat readGray(const fs::path& file) {
  if (const std::optional<std::string> refusal = io::imageDecodeRefusal(file, {}))
    throw CalibrationError(file.string() + ": " + *refusal);
  const cv::Mat image = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
  if (image.empty()) throw CalibrationError(file.string() + ": unreadable or corrupt image");
  return image;
}

std::string sizeText(const cv::Mat& m) {
  return std::to_string(m.cols) + "x" + std::to_string(m.rows);
}

}  // namespace

std::vector<ImagePair> listImagePairs(const fs::path& dir, bool side_by_side) {
  if (!fs::is_directory(dir)) throw CalibrationError(dir.string() + ": folder not found");
  std::vector<ImagePair> pairs;
  if (side_by_side) {
    for (const fs::path& file : imagesIn(dir)) {
      pairs.push_back({file.filename().string(), file, file, true});
    }
  } else if (fs::is_directory(dir / "left") && fs::is_directory(dir / "right")) {
    pairs = folderPairs(dir);
  } else {
    pairs = prefixedPairs(dir);
  }
  if (pairs.empty()) {
    throw CalibrationError(dir.string() + (side_by_side
                                               ? ": no images (png, jpg, ...) for --side-by-side"
                                               : ": no calibration images: expected left*/right* "
                                                 "image files, left/ and right/ folders, or "
                                                 "--side-by-side"));
  }
  return pairs;
}

PairImages loadPair(const ImagePair& pair) {
  PairImages out;
  if (pair.side_by_side) {
    const cv::Mat both = readGray(pair.left);
    if (both.cols % 2 != 0) {
      throw CalibrationError(pair.left.string() + ": side-by-side image is " + sizeText(both) +
                             ", an odd width cannot be split into two halves");
    }
    out.left = both.colRange(0, both.cols / 2).clone();
    out.right = both.colRange(both.cols / 2, both.cols).clone();
    return out;
  }
  out.left = readGray(pair.left);
  out.right = readGray(pair.right);
  if (out.left.size() != out.right.size()) {
    throw CalibrationError(pair.right.string() + ": is " + sizeText(out.right) + " but " +
                           pair.left.filename().string() + " is " + sizeText(out.left) +
                           ": left and right images must have the same size");
  }
  return out;
}

}  // namespace vtr::calibration
