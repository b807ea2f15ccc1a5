#pragma once
// The fixture of the runtime tests: a map folder of its own, fake passes (fake_passes.hpp),
// a recording command sink, and textured frames the sensor checks pass.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "vtr/runtime/runtime.hpp"
#include "vtr/runtime/testing/fake_passes.hpp"

namespace vtr::runtime::testing {

class RuntimeTest : public ::testing::Test {
 public:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           ("vtr_runtime_test_" + std::to_string(::getpid()) + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  /// Fake passes made by factory_ (counted), frames every one processed, no watchdog.
  RuntimeSetup setup(FakeBehaviour b = {}, FrameDelivery d = FrameDelivery::kEveryFrame) {
    RuntimeSetup s;
    s.maps = dir_;
    s.config.runtime.delivery = d;
    s.config.runtime.watchdog_s = 0.0;
    s.sink = sink_;
    factory_ = std::make_shared<FakeFactory>(b);
    s.factory = factory_;
    return s;
  }
  /// A textured pair, new noise every frame (so the sensor checks pass it).
  static StereoInput frame(double t) {
    StereoInput in;
    in.pair.left = cv::Mat(4, 4, CV_8U);
    in.pair.right = cv::Mat(4, 4, CV_8U);
    cv::randu(in.pair.left, 0, 256);
    cv::randu(in.pair.right, 0, 256);
    in.pair.stamp = t;
    return in;
  }
  static TeachRequest teach(const std::string& route) {
    TeachRequest r;
    r.route = route;
    return r;
  }
  static RepeatRequest repeat(const std::string& route) {
    RepeatRequest r;
    r.route = route;
    return r;
  }
  static bool has(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
  }

  std::filesystem::path dir_;
  std::shared_ptr<RecordingSink> sink_ = std::make_shared<RecordingSink>();
  std::shared_ptr<FakeFactory> factory_;
};

}  // namespace vtr::runtime::testing
