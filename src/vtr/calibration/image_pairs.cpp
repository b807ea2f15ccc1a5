#include "vtr/calibration/image_pairs.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <opencv2/imgcodecs.hpp>

#include "vtr/calibration/calibration_error.hpp"
#include "vtr/calibration/side_names.hpp"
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

/// One image of a pair, under the key it shares with its partner.
struct SideFile {
  fs::path file;
  std::string name;     ///< the pair's name
  std::string partner;  ///< the partner's file name, for the message when it is missing
};
using SideFiles = std::map<std::string, SideFile>;

/// Pairs left and right images by key; an image on one side only is an error.
std::vector<ImagePair> pairUp(const SideFiles& left, const SideFiles& right) {
  const std::string counts =
      std::to_string(left.size()) + " left images, " + std::to_string(right.size()) + " right";
  auto check = [&](const SideFiles& side, const SideFiles& other, const char* missing) {
    for (const auto& [key, f] : side) {
      if (!other.count(key)) {
        throw CalibrationError(f.file.string() + ": no " + missing + " image to pair it with (no " +
                               f.partner + "; " + counts + ")");
      }
    }
  };
  check(left, right, "right");
  check(right, left, "left");
  std::vector<ImagePair> pairs;
  std::map<std::string, int> names;
  for (const auto& [key, f] : left) {
    pairs.push_back({f.name, f.file, right.at(key).file, false});
    ++names[f.name];
  }
  for (ImagePair& p : pairs) {  // names that collapse to one ("a_1", "a-1"): the file name
    if (names[p.name] > 1) p.name = p.left.filename().string();
  }
  return pairs;
}

void add(SideFiles& side, const std::string& key, SideFile f, const char* which) {
  const auto [it, fresh] = side.emplace(key, f);
  if (!fresh) {
    throw CalibrationError(it->second.file.string() + " and " + f.file.filename().string() +
                           " are both the " + which + " image of pair " + f.name);
  }
}

std::vector<ImagePair> namedPairs(const fs::path& dir) {
  SideFiles left, right;
  for (const fs::path& file : imagesIn(dir)) {
    const std::optional<SideName> n = sideOfFileName(file.filename().string());
    if (!n) continue;  // neither left nor right: not a calibration image
    const bool is_left = n->side == Side::kLeft;
    add(is_left ? left : right, n->key, {file, n->name, n->partner}, is_left ? "left" : "right");
  }
  return pairUp(left, right);
}

std::vector<ImagePair> folderPairs(const fs::path& dir) {
  SideFiles left, right;
  for (const fs::path& file : imagesIn(dir / "left")) {
    const std::string name = file.filename().string();
    left[name] = {file, name, (fs::path("right") / name).string()};
  }
  for (const fs::path& file : imagesIn(dir / "right")) {
    const std::string name = file.filename().string();
    right[name] = {file, name, (fs::path("left") / name).string()};
  }
  return pairUp(left, right);
}

cv::Mat readGray(const fs::path& file) {
  if (const std::optional<std::string> refusal = io::imageDecodeRefusal(file, {}))
    throw CalibrationError(file.string() + ": " + *refusal);
  // imread throws when a header claims more than CV_IO_MAX_IMAGE_PIXELS.
  const cv::Mat image = orCalibrationError(
      file.string(), [&] { return cv::imread(file.string(), cv::IMREAD_GRAYSCALE); });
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
    pairs = namedPairs(dir);
  }
  if (pairs.empty()) {
    throw CalibrationError(dir.string() + (side_by_side
                                               ? ": no images (png, jpg, ...) for --side-by-side"
                                               : ": no calibration images: expected pairs of "
                                                 "image files named left/right (left01.png, "
                                                 "0_left.jpg, left-0000.png, ...), left/ and "
                                                 "right/ folders, or --side-by-side"));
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
