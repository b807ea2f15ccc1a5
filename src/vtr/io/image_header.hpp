#pragma once
// The size an image file says it has, read from its header without decoding it, so a
// 30000x30000 PNG in a dataset is refused in microseconds instead of after a gigabyte and
// 20 s of decoding. Knows PNG (IHDR), JPEG (the SOF marker), PNM (P1-P6), BMP and TIFF (the
// first IFD): the formats OpenCV reads that a dataset or a calibration folder holds.
#include <cstdint>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace vtr::io {

/// Largest image decoded: 50 megapixels, 50 MB as 8-bit grey (a side-by-side pair of 4K
/// cameras is 17 megapixels).
inline constexpr std::int64_t kMaxImagePixels = 50'000'000;

/// Width and height in pixels, as the header states them (up to 2^32 - 1 each).
struct ImageHeaderSize {
  std::int64_t width = 0;
  std::int64_t height = 0;
};

/// The size in the header of `file`; nothing when it cannot be opened, is none of the formats
/// above or its header is cut short or damaged.
std::optional<ImageHeaderSize> readImageHeaderSize(const std::filesystem::path& file);

/// Why `file` must not be decoded, without the file name: "unreadable or corrupt image
/// (...)", "image is 30000x30000 but the calibration says 1242x375" (when `expected` is not
/// empty), "image is 30000x30000 (900000000 pixels), more than the cap of 50000000"; nothing
/// when it may be decoded.
std::optional<std::string> imageDecodeRefusal(const std::filesystem::path& file, cv::Size expected);

}  // namespace vtr::io
