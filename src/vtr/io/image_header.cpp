#include "vtr/io/image_header.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace vtr::io {
namespace {

using Bytes = std::vector<unsigned char>;

/// Up to `count` bytes of `in` from `offset`; fewer at the end of the file.
Bytes readAt(std::ifstream& in, std::uint64_t offset, std::size_t count) {
  in.clear();
  in.seekg(static_cast<std::streamoff>(offset));
  Bytes out(count);
  in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(count));
  out.resize(in ? count : static_cast<std::size_t>(std::max<std::streamsize>(in.gcount(), 0)));
  return out;
}

std::uint32_t big16(const unsigned char* p) { return (std::uint32_t{p[0]} << 8) | p[1]; }
std::uint32_t big32(const unsigned char* p) { return (big16(p) << 16) | big16(p + 2); }
std::uint32_t little16(const unsigned char* p) { return (std::uint32_t{p[1]} << 8) | p[0]; }
std::uint32_t little32(const unsigned char* p) { return (little16(p + 2) << 16) | little16(p); }

bool starts(const Bytes& b, const char* magic, std::size_t n) {
  return b.size() >= n && std::memcmp(b.data(), magic, n) == 0;
}

std::optional<ImageHeaderSize> png(const Bytes& b) {
  if (b.size() < 24 || std::memcmp(b.data() + 12, "IHDR", 4) != 0) return std::nullopt;
  return ImageHeaderSize{big32(b.data() + 16), big32(b.data() + 20)};
}

/// Walks the marker segments to the first start-of-frame (SOF0-SOF15 but DHT, JPG, DAC).
std::optional<ImageHeaderSize> jpeg(std::ifstream& in) {
  std::uint64_t at = 2;
  for (int segments = 0; segments < 10000; ++segments) {
    Bytes m = readAt(in, at, 2);
    if (m.size() < 2 || m[0] != 0xFF) return std::nullopt;
    const unsigned marker = m[1];
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    if (marker == 0xD8 || marker == 0x01 || (marker >= 0xD0 && marker <= 0xD7)) {
      at += 2;  // no length
      continue;
    }
    if (marker == 0xD9 || marker == 0xDA) return std::nullopt;  // end or scan before a frame
    const Bytes seg = readAt(in, at + 2, 7);
    if (seg.size() < 2) return std::nullopt;
    const bool sof =
        marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) {
      if (seg.size() < 7) return std::nullopt;
      return ImageHeaderSize{big16(seg.data() + 5), big16(seg.data() + 3)};
    }
    const std::uint32_t length = big16(seg.data());
    if (length < 2) return std::nullopt;
    at += 2 + length;
  }
  return std::nullopt;
}

/// "P5\n# comment\n640 480\n255\n...": the two numbers after the magic.
std::optional<ImageHeaderSize> pnm(const Bytes& b) {
  std::string text(b.begin(), b.end());
  std::string cleaned;
  bool comment = false;
  for (std::size_t i = 2; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '#') comment = true;
    if (c == '\n' || c == '\r') comment = false;
    cleaned += comment ? ' ' : c;
  }
  std::istringstream in(cleaned);
  long long width = -1, height = -1;
  if (!(in >> width >> height) || width < 0 || height < 0) return std::nullopt;
  return ImageHeaderSize{width, height};
}

std::optional<ImageHeaderSize> bmp(const Bytes& b) {
  if (b.size() < 26) return std::nullopt;
  if (little32(b.data() + 14) == 12)  // BITMAPCOREHEADER: 16-bit sides
    return ImageHeaderSize{little16(b.data() + 18), little16(b.data() + 20)};
  const auto height = static_cast<std::int32_t>(little32(b.data() + 22));  // < 0: top-down
  return ImageHeaderSize{static_cast<std::int32_t>(little32(b.data() + 18)),
                         height < 0 ? -std::int64_t{height} : height};
}

/// ImageWidth (256) and ImageLength (257) of the first image file directory.
std::optional<ImageHeaderSize> tiff(std::ifstream& in, const Bytes& head) {
  const bool little = head[0] == 'I';
  const auto u16 = [&](const unsigned char* p) { return little ? little16(p) : big16(p); };
  const auto u32 = [&](const unsigned char* p) { return little ? little32(p) : big32(p); };
  const std::uint32_t ifd = u32(head.data() + 4);
  const Bytes count_bytes = readAt(in, ifd, 2);
  if (count_bytes.size() < 2) return std::nullopt;
  const std::uint32_t count = u16(count_bytes.data());
  const Bytes entries = readAt(in, std::uint64_t{ifd} + 2, std::size_t{count} * 12);
  if (entries.size() < std::size_t{count} * 12) return std::nullopt;
  std::int64_t width = -1, height = -1;
  for (std::uint32_t i = 0; i < count; ++i) {
    const unsigned char* e = entries.data() + std::size_t{i} * 12;
    const std::uint32_t tag = u16(e), type = u16(e + 2);
    if (tag != 256 && tag != 257) continue;
    if (type != 3 && type != 4) return std::nullopt;  // SHORT or LONG
    const std::int64_t value = type == 3 ? u16(e + 8) : u32(e + 8);
    (tag == 256 ? width : height) = value;
  }
  if (width < 0 || height < 0) return std::nullopt;
  return ImageHeaderSize{width, height};
}

std::string sizeText(std::int64_t width, std::int64_t height) {
  return std::to_string(width) + "x" + std::to_string(height);
}

}  // namespace

std::optional<ImageHeaderSize> readImageHeaderSize(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  const Bytes head = readAt(in, 0, 256);
  if (starts(head, "\x89PNG\r\n\x1a\n", 8)) return png(head);
  if (starts(head, "\xFF\xD8", 2)) return jpeg(in);
  if (head.size() >= 3 && head[0] == 'P' && head[1] >= '1' && head[1] <= '6' &&
      std::isspace(head[2]))
    return pnm(head);
  if (starts(head, "BM", 2)) return bmp(head);
  if ((starts(head, "II*\0", 4) || starts(head, "MM\0*", 4)) && head.size() >= 8)
    return tiff(in, head);
  return std::nullopt;
}

std::optional<std::string> imageDecodeRefusal(const std::filesystem::path& file,
                                              cv::Size expected) {
  const std::optional<ImageHeaderSize> size = readImageHeaderSize(file);
  if (!size)
    return "unreadable or corrupt image (no PNG, JPEG, PNM, BMP or TIFF header that gives its "
           "size)";
  if (!expected.empty() && (size->width != expected.width || size->height != expected.height)) {
    return "image is " + sizeText(size->width, size->height) + " but the calibration says " +
           sizeText(expected.width, expected.height);
  }
  const std::int64_t pixels = size->width * size->height;
  if (pixels > kMaxImagePixels) {
    return "image is " + sizeText(size->width, size->height) + " (" + std::to_string(pixels) +
           " pixels), more than the cap of " + std::to_string(kMaxImagePixels);
  }
  if (pixels == 0) return "unreadable or corrupt image (its header says it is empty)";
  return std::nullopt;
}

}  // namespace vtr::io
