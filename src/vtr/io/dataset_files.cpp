#include "vtr/io/dataset_files.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <system_error>

#include "vtr/core/text_file.hpp"
#include "vtr/core/yaml_text.hpp"
#include "vtr/io/image_header.hpp"
#include "vtr/io/stereo_dataset.hpp"

namespace vtr::io {

namespace fs = std::filesystem;

namespace {

// The type of what is at `path`; not_found when nothing is. A path the system cannot look
// at (a name too long, no permission) is refused naming it and the reason, where the
// throwing std::filesystem calls would throw filesystem_error.
fs::file_type typeOf(const fs::path& path, const std::string& what) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory)
    throw DatasetError(path.string() + ": cannot look up the " + what + ": " + ec.message());
  return status.type();
}

const char* kindOf(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory:
      return "a folder";
    case fs::file_type::fifo:
      return "a FIFO";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

}  // namespace

void requireDirectory(const fs::path& dir, const std::string& what) {
  if (typeOf(dir, what + " folder") != fs::file_type::directory) {
    throw DatasetError(dir.string() + ": " + what + " folder not found");
  }
}

void requireFile(const fs::path& file, const std::string& what) {
  const fs::file_type type = typeOf(file, what + " file");
  if (type == fs::file_type::regular) return;
  if (type == fs::file_type::not_found)
    throw DatasetError(file.string() + ": " + what + " file not found");
  throw DatasetError(file.string() + ": is " + kindOf(type) + ", not a regular " + what + " file");
}

cv::Mat readGrayImage(const fs::path& file, cv::Size expected) {
  requireFile(file, "image");
  if (const std::optional<std::string> refusal = imageDecodeRefusal(file, expected))
    throw DatasetError(file.string() + ": " + *refusal);
  cv::Mat image;
  try {
    image = cv::imread(file.string(), cv::IMREAD_GRAYSCALE);
  } catch (const cv::Exception& e) {
    throw DatasetError(file.string() + ": cannot decode image: " + e.what());
  }
  if (image.empty()) {
    throw DatasetError(file.string() + ": unreadable or corrupt image");
  }
  if (!expected.empty() && image.size() != expected) {
    std::ostringstream os;
    os << file.string() << ": image is " << image.cols << "x" << image.rows
       << " but the calibration says " << expected.width << "x" << expected.height;
    throw DatasetError(os.str());
  }
  return image;
}

void checkRig(const camera::StereoRig& rig, const std::string& source) {
  try {
    camera::validateOrThrow(rig, source);
  } catch (const std::invalid_argument& e) {
    throw DatasetError(e.what());
  }
}

bool parseNumbers(const std::string& text, std::vector<double>* out) {
  out->clear();
  std::string token;
  std::istringstream is(text);
  while (is >> token) {
    std::size_t start = 0;
    while (start < token.size()) {
      std::size_t end = token.find(',', start);
      if (end == std::string::npos) end = token.size();
      if (end > start) {
        double value = 0.0;
        const char* first = token.data() + start;
        const char* last = token.data() + end;
        auto [ptr, ec] = std::from_chars(first, last, value);
        if (ec != std::errc() || ptr != last || !std::isfinite(value)) return false;
        out->push_back(value);
      }
      start = end + 1;
    }
  }
  return true;
}

std::string folderName(const fs::path& dir) {
  fs::path p = fs::absolute(dir).lexically_normal();
  if (p.filename().empty()) p = p.parent_path();
  return p.filename().string();
}

void checkTimestampOrder(double t, const std::optional<double>& previous, const fs::path& file,
                         std::size_t line) {
  const std::string where = file.string() + ":" + std::to_string(line);
  if (!std::isfinite(t)) throw DatasetError(where + ": timestamp is not a finite number");
  if (previous && !(t > *previous)) {
    char text[96];
    std::snprintf(text, sizeof text, ": timestamp %.9f is not after the one before (%.9f)", t,
                  *previous);
    throw DatasetError(where + text);
  }
}

void checkTimestampCount(std::size_t timestamps, const fs::path& next_frame, const fs::path& file) {
  if (typeOf(next_frame, "image") == fs::file_type::not_found) return;
  throw DatasetError(file.string() + ": has " + std::to_string(timestamps) +
                     " timestamps, but there are more frames (" + next_frame.string() +
                     " has none): one line per frame, in order");
}

std::string readText(const fs::path& file, const std::string& what, std::uintmax_t max_bytes) {
  try {
    return readTextFile(file, what, max_bytes);
  } catch (const TextFileError& e) {
    throw DatasetError(e.what());
  }
}

std::vector<std::string> readLines(const fs::path& file, const std::string& what,
                                   std::uintmax_t max_bytes) {
  const std::string text = readText(file, what, max_bytes);
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string_view line(text.data() + start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.emplace_back(line);
    start = end + 1;
  }
  return lines;
}

YAML::Node parseYaml(const std::string& text, const fs::path& file) {
  try {
    return loadOneYamlDocument(text);
  } catch (const ExtraYamlDocument& e) {
    throw DatasetError(file.string() + ": " + e.what());
  } catch (const YAML::Exception& e) {
    throw DatasetError(file.string() + ": not valid YAML: " + e.what());
  }
}

YAML::Node loadYamlFile(const fs::path& file, const std::string& what) {
  return parseYaml(readText(file, what, kMaxSettingsFileBytes), file);
}

CalibText readCalibText(const fs::path& file) {
  requireFile(file, "calibration");
  CalibText calib;
  for (const std::string& line : readLines(file, "calibration", kMaxSettingsFileBytes)) {
    const std::size_t colon = line.find(':');
    if (colon == std::string::npos) continue;
    const std::string key = line.substr(0, colon);
    std::vector<double> values;
    if (parseNumbers(line.substr(colon + 1), &values))
      calib.numbers[key] = values;
    else
      calib.text[key] = line.substr(colon + 1);
  }
  return calib;
}

std::vector<double> calibValue(const CalibText& calib, const std::string& key, std::size_t count,
                               const fs::path& file) {
  if (const auto bad = calib.text.find(key); bad != calib.text.end()) {
    std::string text = bad->second.substr(0, 80);
    while (!text.empty() && text.front() == ' ') text.erase(0, 1);
    throw DatasetError(file.string() + ": calibration key '" + key +
                       "' does not hold finite numbers ('" + text + "')");
  }
  const auto it = calib.numbers.find(key);
  if (it == calib.numbers.end()) {
    throw DatasetError(file.string() + ": missing calibration key '" + key + "'");
  }
  if (it->second.size() != count) {
    throw DatasetError(file.string() + ": calibration key '" + key + "' has " +
                       std::to_string(it->second.size()) + " numbers, expected " +
                       std::to_string(count));
  }
  return it->second;
}

int imageSidePx(double pixels, const std::string& what, const fs::path& file) {
  if (!(pixels >= 1.0 && pixels <= camera::kMaxImageSidePx && pixels == std::floor(pixels))) {
    std::ostringstream os;
    os << file.string() << ": " << what << " must be a whole number of pixels in [1, "
       << camera::kMaxImageSidePx << "], got " << pixels;
    throw DatasetError(os.str());
  }
  return static_cast<int>(pixels);
}

geometry::Transform transformFromRowMajor(const std::vector<double>& m) {
  geometry::Transform T = geometry::Transform::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) T.matrix()(r, c) = m[static_cast<std::size_t>(r * 4 + c)];
  }
  return T;
}

}  // namespace vtr::io
