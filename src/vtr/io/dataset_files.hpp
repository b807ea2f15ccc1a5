#pragma once
// Small checked file helpers shared by the dataset readers: each throws
// DatasetError naming the file and the problem.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "vtr/camera/stereo_rig.hpp"
#include "vtr/core/text_file.hpp"
#include "vtr/geometry/se3.hpp"

namespace vtr::io {

/// Throws unless `dir` is an existing directory ("<dir>: <what> folder not found").
void requireDirectory(const std::filesystem::path& dir, const std::string& what);
/// Throws unless `file` is an existing regular file.
void requireFile(const std::filesystem::path& file, const std::string& what);

/// Reads an 8-bit gray image; throws when it is missing, unreadable, not `expected` pixels in
/// size (an empty size skips the size check) or over kMaxImagePixels (image_header.hpp). The
/// size is checked from the file's header, before decoding.
cv::Mat readGrayImage(const std::filesystem::path& file, cv::Size expected);

/// validateOrThrow() of the rig, as a DatasetError naming `source`.
void checkRig(const camera::StereoRig& rig, const std::string& source);

/// All whitespace- or comma-separated numbers of `text`; false when a token is not a
/// finite number (nan, inf and overflowing ones are refused).
bool parseNumbers(const std::string& text, std::vector<double>* out);

/// KITTI-style calibration text ("key: n1 n2 ..."): the numeric values, and the text of
/// the others (calib_time, or a damaged entry), so a key that is asked for but does not
/// hold numbers is named as such.
struct CalibText {
  std::map<std::string, std::vector<double>> numbers;
  std::map<std::string, std::string> text;
  bool has(const std::string& key) const { return numbers.contains(key) || text.contains(key); }
};
CalibText readCalibText(const std::filesystem::path& file);
/// The `count` finite numbers of `key`; throws naming the file, the key and the problem.
std::vector<double> calibValue(const CalibText& calib, const std::string& key, std::size_t count,
                               const std::filesystem::path& file);

/// `pixels` (an image width or height from a calibration file) as an int: a whole number in
/// [1, camera::kMaxImageSidePx]; throws DatasetError "<file>: <what> must be ..." otherwise.
int imageSidePx(double pixels, const std::string& what, const std::filesystem::path& file);

/// Transform from a row-major 3x4 or 4x4 matrix (12 or 16 numbers).
geometry::Transform transformFromRowMajor(const std::vector<double>& m);

/// Last component of a folder path ("a/b/" -> "b").
std::string folderName(const std::filesystem::path& dir);

/// A timestamp read from `file` at `line` (1-based): throws DatasetError naming both unless
/// it is after `previous` (the timestamp before it, if any).
void checkTimestampOrder(double t, const std::optional<double>& previous,
                         const std::filesystem::path& file, std::size_t line);
/// Throws DatasetError when `file` gave fewer timestamps than there are frames, i.e. when
/// `next_frame` (the frame after the last one with a timestamp) exists: a short file would
/// drop frames, a line missing in the middle shift every later timestamp.
void checkTimestampCount(std::size_t timestamps, const std::filesystem::path& next_frame,
                         const std::filesystem::path& file);

/// readTextFile (vtr/core/text_file.hpp) of a dataset's file: a regular file of at most
/// `max_bytes`, refused as a DatasetError naming it otherwise.
std::string readText(const std::filesystem::path& file, const std::string& what,
                     std::uintmax_t max_bytes);

/// Lines of a text table (timestamps, image lists, trajectories): a regular file of at most
/// `max_bytes`; throws DatasetError naming it otherwise ("<file>: <what> file is ...").
std::vector<std::string> readLines(const std::filesystem::path& file,
                                   const std::string& what = "text",
                                   std::uintmax_t max_bytes = kMaxTableFileBytes);

/// The one YAML document of `text` read from `file` (rig, calibration); throws DatasetError
/// naming the file for YAML that does not parse or holds a second document.
YAML::Node parseYaml(const std::string& text, const std::filesystem::path& file);
/// parseYaml of readText(file, what, kMaxSettingsFileBytes).
YAML::Node loadYamlFile(const std::filesystem::path& file, const std::string& what);

}  // namespace vtr::io
