#include "bag/bag_image.hpp"

#include <array>
#include <opencv2/imgproc.hpp>

#include "vtr/io/stereo_dataset.hpp"

namespace vtr::rosbag_io {
namespace {

struct Encoding {
  const char* name;
  int channels, bytes_per_channel;
  int to_gray;  ///< cv::cvtColor code, -1: none
};

constexpr std::array<Encoding, 9> kEncodings{{
    {"mono8", 1, 1, -1},
    {"8UC1", 1, 1, -1},
    {"mono16", 1, 2, -1},
    {"16UC1", 1, 2, -1},
    {"bgr8", 3, 1, cv::COLOR_BGR2GRAY},
    {"rgb8", 3, 1, cv::COLOR_RGB2GRAY},
    {"bgra8", 4, 1, cv::COLOR_BGRA2GRAY},
    {"rgba8", 4, 1, cv::COLOR_RGBA2GRAY},
    {"8UC3", 3, 1, cv::COLOR_BGR2GRAY},
}};

const Encoding* findEncoding(const std::string& name) {
  for (const Encoding& e : kEncodings)
    if (name == e.name) return &e;
  return nullptr;
}

}  // namespace

const char* supportedEncodings() {
  return "mono8, 8UC1, mono16, 16UC1, bgr8, rgb8, bgra8, rgba8, 8UC3";
}

bool isSupportedEncoding(const std::string& encoding) { return findEncoding(encoding) != nullptr; }

std::string imageProblem(const ImageHead& head) {
  const Encoding* e = findEncoding(head.encoding);
  if (!e)
    return "image encoding '" + head.encoding + "' is not supported (" + supportedEncodings() + ")";
  if (head.width == 0 || head.height == 0) return "empty image (0 pixels)";
  const std::uint64_t row = std::uint64_t(head.width) * e->channels * e->bytes_per_channel;
  if (head.step < row)
    return "step " + std::to_string(head.step) + " is less than a row of " + head.encoding +
           " pixels (" + std::to_string(row) + " bytes for width " + std::to_string(head.width) +
           ")";
  if (std::uint64_t(head.step) * head.height > head.data_size)
    return "image data is " + std::to_string(head.data_size) + " bytes, " +
           std::to_string(head.width) + "x" + std::to_string(head.height) + " " + head.encoding +
           " needs " + std::to_string(std::uint64_t(head.step) * head.height);
  return {};
}

cv::Mat toGray(const msg::Image& msg, const std::string& where) {
  const ImageHead head{msg.header,
                       msg.height,
                       msg.width,
                       str(msg.encoding),
                       msg.is_bigendian,
                       msg.step,
                       std::uint32_t(msg.data.size())};
  if (const std::string problem = imageProblem(head); !problem.empty())
    throw io::DatasetError(where + ": " + problem);
  const Encoding& e = *findEncoding(head.encoding);
  const int type = CV_MAKETYPE(e.bytes_per_channel == 2 ? CV_16U : CV_8U, e.channels);
  // cv::Mat takes a non-const pointer; the header is only read from.
  const cv::Mat in(int(msg.height), int(msg.width), type,
                   const_cast<std::uint8_t*>(msg.data.data()), msg.step);
  if (e.bytes_per_channel == 2) {  // the high byte of each pixel: value / 256
    cv::Mat gray(in.size(), CV_8UC1);
    const int high = msg.is_bigendian ? 0 : 1;
    for (int r = 0; r < gray.rows; ++r) {
      const std::uint8_t* bytes = in.ptr<std::uint8_t>(r);
      std::uint8_t* out = gray.ptr<std::uint8_t>(r);
      for (int c = 0; c < gray.cols; ++c) out[c] = bytes[2 * c + high];
    }
    return gray;
  }
  // mono8 is copied, not borrowed: the pipeline keeps the previous frame's left image as a
  // reference-counted cv::Mat (vision::StereoFrame::left_image) after the pair is gone.
  if (e.to_gray < 0) return in.clone();
  cv::Mat gray;
  cv::cvtColor(in, gray, e.to_gray);
  return gray;
}

}  // namespace vtr::rosbag_io
