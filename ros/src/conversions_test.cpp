// The node's pure parts, without a ROS master: images to gray, camera_info to a rig, the
// runtime's types to messages.
#include <gtest/gtest.h>
#include <sensor_msgs/image_encodings.h>

#include <boost/make_shared.hpp>
#include <opencv2/core.hpp>

#include "camera_info_rig.hpp"
#include "image_convert.hpp"
#include "messages.hpp"
#include "ros_geometry.hpp"

namespace vtr::ros_edge {
namespace {

sensor_msgs::ImagePtr image(const std::string& encoding, int type, int w = 8, int h = 4) {
  auto msg = boost::make_shared<sensor_msgs::Image>();
  msg->encoding = encoding;
  msg->width = w;
  msg->height = h;
  const int elem = CV_ELEM_SIZE(type);
  msg->step = static_cast<std::uint32_t>(w * elem);
  msg->data.assign(static_cast<std::size_t>(w * h * elem), 0);
  for (std::size_t i = 0; i < msg->data.size(); ++i)
    msg->data[i] = static_cast<std::uint8_t>(i % 251);
  return msg;
}

TEST(ImageConvert, Mono8IsWrappedWithoutACopy) {
  const auto msg = image("mono8", CV_8UC1);
  const auto out = toGray(msg);
  ASSERT_TRUE(std::holds_alternative<GrayImage>(out));
  const GrayImage& g = std::get<GrayImage>(out);
  EXPECT_FALSE(g.copied);
  EXPECT_EQ(g.gray.data, msg->data.data());  // the message's own pixels
  EXPECT_EQ(g.gray.type(), CV_8UC1);
  EXPECT_TRUE(g.owner != nullptr);
}

TEST(ImageConvert, ColourAnd16BitAreConvertedToGray) {
  for (const auto& [enc, type] : std::vector<std::pair<std::string, int>>{
           {"bgr8", CV_8UC3}, {"rgb8", CV_8UC3}, {"bgra8", CV_8UC4}, {"mono16", CV_16UC1}}) {
    const auto out = toGray(image(enc, type));
    ASSERT_TRUE(std::holds_alternative<GrayImage>(out)) << enc;
    const GrayImage& g = std::get<GrayImage>(out);
    EXPECT_TRUE(g.copied) << enc;
    EXPECT_EQ(g.gray.type(), CV_8UC1) << enc;
    EXPECT_EQ(g.gray.cols, 8) << enc;
  }
  // mono16: 256 * k becomes k.
  auto m16 = image("mono16", CV_16UC1);
  reinterpret_cast<std::uint16_t*>(m16->data.data())[0] = 256 * 77;
  EXPECT_EQ(std::get<GrayImage>(toGray(m16)).gray.at<std::uint8_t>(0, 0), 77);
}

TEST(ImageConvert, OtherEncodingsAndShortDataAreRefusedWithTheReason) {
  const auto out = toGray(image("32FC1", CV_32FC1));
  ASSERT_TRUE(std::holds_alternative<std::string>(out));
  EXPECT_NE(std::get<std::string>(out).find("32FC1 is not supported"), std::string::npos);
  auto shortData = image("mono8", CV_8UC1);
  shortData->data.resize(5);
  const auto bad = toGray(shortData);
  ASSERT_TRUE(std::holds_alternative<std::string>(bad));
  EXPECT_NE(std::get<std::string>(bad).find("shorter"), std::string::npos);
}

sensor_msgs::CameraInfo info(double fx, double cx, double Tx) {
  sensor_msgs::CameraInfo c;
  c.width = 640;
  c.height = 480;
  c.P = {fx, 0, cx, Tx, 0, fx, 240, 0, 0, 0, 1, 0};
  return c;
}

TEST(CameraInfoRig, RigFromTheRectifiedProjections) {
  const camera::StereoRig rig =
      rigFromCameraInfo(info(400, 320, 0), info(400, 320, -400 * 0.24), "l+r");
  EXPECT_DOUBLE_EQ(rig.fx, 400);
  EXPECT_DOUBLE_EQ(rig.cx, 320);
  EXPECT_DOUBLE_EQ(rig.cy, 240);
  EXPECT_NEAR(rig.baseline, 0.24, 1e-12);
  EXPECT_EQ(rig.width, 640);
}

TEST(CameraInfoRig, RefusesWhatIsNotARectifiedPair) {
  auto expectError = [](const sensor_msgs::CameraInfo& l, const sensor_msgs::CameraInfo& r,
                        const std::string& words) {
    try {
      rigFromCameraInfo(l, r, "/cam/left/camera_info + /cam/right/camera_info");
      ADD_FAILURE() << "accepted, expected: " << words;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("/cam/left/camera_info"), std::string::npos);
    }
  };
  expectError(info(0, 320, 0), info(400, 320, -96), "not calibrated");
  expectError(info(400, 320, 0), info(400, 320, 0), "no positive baseline");
  expectError(info(400, 320, 0), info(410, 320, -96), "differ");
  sensor_msgs::CameraInfo small = info(400, 320, -96);
  small.width = 320;
  expectError(info(400, 320, 0), small, "left is 640 x 480");
}

TEST(Messages, OutcomeAndRefusalCarryTheRuntimesCodes) {
  runtime::PassOutcome o;
  o.pass = runtime::PassId{7};
  o.kind = runtime::PassKind::kRepeat;
  o.route = "r";
  o.outcome = runtime::OutcomeKind::kStopped;
  o.code = runtime::StopCode::kWatchdog;
  o.reason = "no camera frame for 0.5 s";
  o.summary.distance_m = 12.5;
  o.summary.handoffs = 3;
  const vtr_msgs::PassResult m = resultOf(o);
  EXPECT_EQ(m.pass, 7u);
  EXPECT_EQ(m.kind, "repeat");
  EXPECT_EQ(m.outcome, "stopped");
  EXPECT_EQ(m.code, "watchdog");
  EXPECT_DOUBLE_EQ(m.distance_m, 12.5);
  EXPECT_EQ(m.handoffs, 3u);
  const vtr_msgs::PassResult r = refusedResult(
      runtime::refusedResult(runtime::Refusal::kNoSuchRoute, "no route x"), "repeat", "x");
  EXPECT_EQ(r.outcome, "refused");
  EXPECT_EQ(r.code, "no_such_route");
  EXPECT_EQ(r.reason, "no route x");
}

TEST(Messages, StatusOfAnIdleSnapshot) {
  runtime::Snapshot s;
  s.sequence = 4;
  s.stamp = 101.5;
  s.mode = runtime::Mode::kIdle;
  const vtr_msgs::Status m = statusOf(s, "base_link");
  EXPECT_EQ(m.mode, "idle");
  EXPECT_EQ(m.submap, -1);
  EXPECT_EQ(m.sequence, 4u);
  EXPECT_DOUBLE_EQ(m.header.stamp.toSec(), 101.5);
  EXPECT_EQ(m.header.frame_id, "base_link");
  EXPECT_EQ(m.stop_code, "none");
}

TEST(Messages, StatusOfARepeatCarriesTheObstacleCheckAndItsDetour) {
  runtime::Snapshot s;
  s.mode = runtime::Mode::kRepeating;
  auto r = std::make_shared<navigation::RepeatFrame>();
  r->submap = map::SubmapId{12};
  r->obstacle.state = navigation::ObstacleState::kDetouring;
  r->obstacle.stops = 1;
  r->obstacle.detour_offset = -0.8;
  r->obstacle.detours = 2;
  s.repeat = r;
  const vtr_msgs::Status m = statusOf(s, "base_link");
  EXPECT_EQ(m.submap, 12);
  EXPECT_EQ(m.obstacle_state, "detouring");
  EXPECT_DOUBLE_EQ(m.obstacle_distance_m, -1.0);  // none in the way of the detour
  EXPECT_EQ(m.obstacle_stops, 1u);
  EXPECT_DOUBLE_EQ(m.detour_offset_m, -0.8);  // 0.8 m right of the taught path
  EXPECT_EQ(m.detours, 2u);
}

TEST(RosGeometry, PoseRoundTrip) {
  const geometry::Transform T = geometry::makeTransform(
      Eigen::AngleAxisd(0.7, geometry::Vec3(0.2, 0.3, 0.9).normalized()).toRotationMatrix(),
      {1.0, -2.0, 0.5});
  const geometry::Transform back = transformOf(poseMsg(T));
  EXPECT_LT((back.matrix() - T.matrix()).norm(), 1e-12);
  const geometry::Transform back2 = transformOf(transformMsg(T, 1.0, "a", "b").transform);
  EXPECT_LT((back2.matrix() - T.matrix()).norm(), 1e-12);
}

}  // namespace
}  // namespace vtr::ros_edge
