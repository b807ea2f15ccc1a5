#include "image_convert.hpp"

#include <cv_bridge/cv_bridge.h>
#include <sensor_msgs/image_encodings.h>

#include <opencv2/imgproc.hpp>

namespace vtr::ros_edge {
namespace enc = sensor_msgs::image_encodings;

const char* supportedEncodings() { return "mono8, 8UC1, mono16, 16UC1, bgr8, rgb8, bgra8, rgba8"; }

namespace {

std::string sizeError(const sensor_msgs::Image& image) {
  if (image.width == 0 || image.height == 0) return "image is empty (0 x 0)";
  if (image.step * static_cast<std::size_t>(image.height) > image.data.size())
    return "image data is shorter than step x height (" + std::to_string(image.data.size()) +
           " < " + std::to_string(image.step * image.height) + " bytes)";
  return {};
}

}  // namespace

std::variant<GrayImage, std::string> toGray(const sensor_msgs::ImageConstPtr& image) {
  if (!image) return std::string("no image");
  if (std::string e = sizeError(*image); !e.empty()) return e;
  const std::string& e = image->encoding;
  try {
    GrayImage out;
    if (e == enc::MONO8 || e == enc::TYPE_8UC1) {
      cv_bridge::CvImageConstPtr shared = cv_bridge::toCvShare(image);  // no copy
      out.gray = shared->image;
      out.owner = std::shared_ptr<const void>(shared->image.data, [keep = shared](const void*) {});
      return out;
    }
    cv_bridge::CvImageConstPtr shared = cv_bridge::toCvShare(image);
    out.copied = true;
    if (e == enc::MONO16 || e == enc::TYPE_16UC1) {
      shared->image.convertTo(out.gray, CV_8U, 1.0 / 256.0);
    } else if (e == enc::BGR8) {
      cv::cvtColor(shared->image, out.gray, cv::COLOR_BGR2GRAY);
    } else if (e == enc::RGB8) {
      cv::cvtColor(shared->image, out.gray, cv::COLOR_RGB2GRAY);
    } else if (e == enc::BGRA8) {
      cv::cvtColor(shared->image, out.gray, cv::COLOR_BGRA2GRAY);
    } else if (e == enc::RGBA8) {
      cv::cvtColor(shared->image, out.gray, cv::COLOR_RGBA2GRAY);
    } else {
      return "encoding " + (e.empty() ? std::string("(empty)") : e) +
             " is not supported (supported: " + supportedEncodings() + ")";
    }
    return out;
  } catch (const std::exception& ex) {  // cv_bridge::Exception, cv::Exception
    return "cannot read the " + e + " image: " + ex.what();
  }
}

}  // namespace vtr::ros_edge
