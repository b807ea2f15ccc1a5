#include <opencv2/features2d.hpp>

#include "vtr/vision/feature_detector.hpp"

namespace vtr::vision {
namespace {

// ORB from OpenCV: FAST corners ranked by Harris score on an image pyramid,
// oriented rBRIEF descriptors of 32 bytes (Hamming distance).
class OrbDetector final : public FeatureDetector {
 public:
  explicit OrbDetector(const OrbConfig& config)
      : config_(config),
        orb_(cv::ORB::create(config.max_features, static_cast<float>(config.scale_factor),
                             config.levels, config.edge_threshold, 0, 2, cv::ORB::HARRIS_SCORE,
                             config.patch_size, config.fast_threshold)) {}

  void detectAndDescribe(const cv::Mat& image, std::vector<cv::KeyPoint>& keypoints,
                         cv::Mat& descriptors) override {
    orb_->detectAndCompute(image, cv::noArray(), keypoints, descriptors);
  }

  FeatureType type() const override { return FeatureType::kOrb; }
  double scaleFactor() const override { return config_.scale_factor; }

 private:
  OrbConfig config_;
  cv::Ptr<cv::ORB> orb_;
};

}  // namespace

std::unique_ptr<FeatureDetector> makeOrbDetector(const OrbConfig& config) {
  return std::make_unique<OrbDetector>(config);
}

}  // namespace vtr::vision
