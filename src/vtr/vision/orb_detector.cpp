#include <opencv2/features2d.hpp>
#include <stdexcept>
#include <string>

#include "vtr/vision/feature_detector.hpp"

namespace vtr::vision {
namespace {

// ORB from OpenCV: FAST corners ranked by Harris score on an image pyramid,
// rBRIEF descriptors of 32 bytes (Hamming distance), steered by each keypoint's
// orientation or, upright, all at angle 0 (the provided keypoints keep their angle in
// compute()).
class OrbDetector final : public FeatureDetector {
 public:
  OrbDetector(const OrbConfig& config, bool upright)
      : config_(config),
        upright_(upright),
        orb_(cv::ORB::create(config.max_features, static_cast<float>(config.scale_factor),
                             config.levels, config.edge_threshold, 0, 2, cv::ORB::HARRIS_SCORE,
                             config.patch_size, config.fast_threshold)) {}

  void detectAndDescribe(const cv::Mat& image, std::vector<cv::KeyPoint>& keypoints,
                         cv::Mat& descriptors) override {
    keypoints = detect(image);
    descriptors = describe(image, keypoints);
  }

  std::vector<cv::KeyPoint> detect(const cv::Mat& image) override {
    std::vector<cv::KeyPoint> keypoints;
    orb_->detect(image, keypoints);
    if (upright_)
      for (cv::KeyPoint& k : keypoints) k.angle = 0.0f;
    return keypoints;
  }

  cv::Mat describe(const cv::Mat& image, std::vector<cv::KeyPoint>& keypoints) override {
    cv::Mat descriptors;
    orb_->compute(image, keypoints, descriptors);  // provided keypoints keep their angle
    return descriptors;
  }

  FeatureType type() const override {
    return upright_ ? FeatureType::kOrbUpright : FeatureType::kOrb;
  }
  double scaleFactor() const override { return config_.scale_factor; }
  void setFastThreshold(int threshold) override {
    if (threshold != orb_->getFastThreshold()) orb_->setFastThreshold(threshold);
  }

 private:
  OrbConfig config_;
  bool upright_;
  cv::Ptr<cv::ORB> orb_;
};

}  // namespace

std::unique_ptr<FeatureDetector> makeOrbDetector(const OrbConfig& config, FeatureType type) {
  if (type != FeatureType::kOrb && type != FeatureType::kOrbUpright)
    throw std::invalid_argument(std::string("makeOrbDetector: not an ORB feature type: ") +
                                toString(type));
  return std::make_unique<OrbDetector>(config, type == FeatureType::kOrbUpright);
}

}  // namespace vtr::vision
