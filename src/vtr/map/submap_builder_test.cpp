#include "vtr/map/submap_builder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>

#include "vtr/geometry/rotations.hpp"
#include "vtr/map/projection_frame.hpp"
#include "vtr/map/testing/synthetic_route.hpp"

namespace vtr::map {
namespace {

using testing::SyntheticFrame;
using testing::SyntheticRoute;
using testing::SyntheticRouteConfig;

using geometry::Transform;
using geometry::Vec3;

SyntheticRouteConfig straightFlat(double length_m) {
  SyntheticRouteConfig c;
  c.length_m = length_m;
  c.curve_amplitude_m = 0.0;
  c.hill_amplitude_m = 0.0;
  c.step_m = 0.3;
  return c;
}

std::vector<Submap> teach(const SyntheticRoute& route, const SubmapBuilderConfig& config = {}) {
  SubmapBuilder builder(route.config().T_v_c.inverse(), config);
  std::vector<Submap> out;
  for (std::size_t k = 0; k < route.frameCount(); ++k) {
    const SyntheticFrame f = route.frame(k);
    if (auto s = builder.add(f.frame, f.estimate)) out.push_back(std::move(*s));
  }
  if (auto s = builder.flush()) out.push_back(std::move(*s));
  return out;
}

double distance(const Submap& s, std::size_t a, std::size_t b) {
  return (s.reference[a].T_p_v.translation() - s.reference[b].T_p_v.translation()).norm();
}

TEST(SubmapBuilder, SpacingFiveMetreCutAndHalfOverlap) {
  const SyntheticRoute route(straightFlat(30.0));
  const std::vector<Submap> submaps = teach(route);
  // 0.3 m per frame: a reference pose every 2 frames (0.6 m >= 0.5 m), the cut at
  // 9 steps = 5.4 m, and the poses kept from the last one at or before 2.7 m
  // (2.4 m): overlap 3.0 of 5.4 m >= 50%, one submap per 2.4 m.
  ASSERT_GE(submaps.size(), 9u);
  for (std::size_t i = 0; i + 1 < submaps.size(); ++i) {
    const Submap& s = submaps[i];
    ASSERT_EQ(s.reference.size(), 10u) << "submap " << i;
    EXPECT_NEAR(s.path_length_m, 5.4, 1e-9);
    for (std::size_t k = 1; k < s.reference.size(); ++k) {
      EXPECT_NEAR(distance(s, k - 1, k), 0.6, 1e-9);
      EXPECT_EQ(s.reference[k].frame_index - s.reference[k - 1].frame_index, 2);
    }
    // The next submap starts at the last pose at or before the middle (2.4 m <= 2.7 m).
    const Submap& next = submaps[i + 1];
    EXPECT_EQ(next.reference.front().frame_index, s.reference[4].frame_index);
    for (std::size_t k = 0; k < 6; ++k)
      EXPECT_EQ(next.reference[k].frame_index, s.reference[4 + k].frame_index);
    // The handoff point (middle of this path) lies within the next submap's path.
    const double middle = s.path_length_m / 2;
    EXPECT_LE(s.reference[4].T_p_v.translation().x(), middle);
    EXPECT_EQ(next.id.value, s.id.value + 1);
  }
}

TEST(SubmapBuilder, OneSubmapPerTwoAndAHalfMetresAtFineSpacing) {
  SyntheticRouteConfig c = straightFlat(100.0);
  c.step_m = 0.05;  // a reference pose every 10 frames, exactly 0.5 m
  c.landmark_spacing_m = 0.1;
  const std::vector<Submap> submaps = teach(SyntheticRoute(c));
  // 100 m: the first submap ends at 5 m, then one per 2.5 m (last one flushed).
  EXPECT_NEAR(static_cast<double>(submaps.size()), (100.0 - 5.0) / 2.5 + 1, 1.0);
  for (std::size_t i = 0; i + 1 < submaps.size(); ++i) {
    EXPECT_GE(submaps[i].path_length_m, 5.0 - 1e-9);
    EXPECT_LT(submaps[i].path_length_m, 5.5);
  }
}

TEST(SubmapBuilder, ReferencePathStartsAtTheOriginWithHeadingZero) {
  SyntheticRouteConfig c;
  c.length_m = 40.0;
  const SyntheticRoute route(c);
  for (const Submap& s : teach(route)) {
    EXPECT_LT(s.reference.front().T_p_v.translation().norm(), 1e-9);
    EXPECT_NEAR(toPose2(s.reference.front().T_p_v).theta, 0.0, 1e-9);
    EXPECT_LT((s.T_m_p.linear().col(2) - s.plane.n).norm(), 1e-12);
    // m is the camera frame of the first reference pose.
    const Transform T_m_v0 = s.T_m_v(0);
    EXPECT_LT((T_m_v0.matrix() - route.config().T_v_c.inverse().matrix()).norm(), 1e-9);
  }
}

TEST(SubmapBuilder, LandmarksAreMeanPositionsInMOfTrackedFeaturesOnly) {
  SyntheticRouteConfig c = straightFlat(12.0);
  const SyntheticRoute route(c);
  SubmapBuilder builder(c.T_v_c.inverse());
  std::optional<Submap> first;
  for (std::size_t k = 0; k < route.frameCount() && !first; ++k) {
    SyntheticFrame f = route.frame(k);
    // One extra feature per frame with a fresh track id: never tracked.
    vision::StereoFeature once;
    once.p_c = Vec3(0.1, 0.2, 3.0);
    once.cov_c = geometry::Mat3::Identity();
    f.frame.features.push_back(once);
    cv::Mat row(1, 32, CV_8U, cv::Scalar(7));
    f.frame.descriptors.push_back(row);
    f.estimate.track_ids.push_back(odometry::TrackId{1000000000ULL + k});
    first = builder.add(f.frame, f.estimate);
  }
  ASSERT_TRUE(first.has_value());
  const Submap& s = *first;
  ASSERT_GT(s.landmarkCount(), 100u);
  const Transform T_m_w = s.T_o_m.inverse() * route.T_o_w();
  for (std::size_t j = 0; j < s.landmarkCount(); ++j) {
    EXPECT_GE(s.observations[j], 2);
    // Exact odometry and no noise: the mean is the true landmark, to float precision.
    const Vec3 q_m = s.landmarks_m.col(static_cast<Eigen::Index>(j)).cast<double>();
    bool found = false;
    for (std::uint64_t i = 0; i < 2000 && !found; ++i)
      found = (T_m_w * route.landmark_w(i) - q_m).norm() < 1e-5;
    ASSERT_TRUE(found) << "landmark " << j << " at " << q_m.transpose();
    EXPECT_GT(cv::countNonZero(s.descriptors.row(static_cast<int>(j)) != 7), 0);
  }
}

TEST(SubmapBuilder, FitsTheLocalGroundOnAHillyCurvedRoute) {
  SyntheticRouteConfig c;
  c.length_m = 60.0;
  c.hill_amplitude_m = 3.0;  // grades up to 9 degrees, curving 2.4 degrees per 5 m
  c.hill_wavelength_m = 120.0;
  c.noise_m = 0.01;
  const SyntheticRoute route(c);
  const std::vector<Submap> submaps = teach(route);
  ASSERT_GT(submaps.size(), 15u);
  for (const Submap& s : submaps) {
    EXPECT_EQ(s.plane.method, PlaneMethod::kWeightedLandmarks);
    // True ground normal at the middle of the submap (vehicle z at mid path), in m.
    const std::size_t mid = s.reference.size() / 2;
    const double s_mid = c.step_m * static_cast<double>(s.reference[mid].frame_index);
    const Transform T_m_w = s.T_o_m.inverse() * route.T_o_w();
    const Vec3 n_true = T_m_w.linear() * route.T_w_v(s_mid).linear().col(2);
    const double angle =
        std::acos(std::clamp(s.plane.n.dot(n_true), -1.0, 1.0)) * 180 / std::numbers::pi;
    EXPECT_LT(angle, 1.5) << "submap " << s.id.value;  // the ground curves within 5 m
  }
}

TEST(SubmapBuilder, LinksEachSubmapToThePreviousOne) {
  const std::vector<Submap> submaps = teach(SyntheticRoute(straightFlat(20.0)));
  ASSERT_GE(submaps.size(), 3u);
  EXPECT_TRUE(submaps[0].edges.empty());
  for (std::size_t i = 1; i < submaps.size(); ++i) {
    ASSERT_EQ(submaps[i].edges.size(), 1u);
    const SubmapEdge& e = submaps[i].edges[0];
    EXPECT_EQ(e.from, submaps[i - 1].id);
    EXPECT_EQ(e.to, submaps[i].id);
    const Transform expected = submaps[i - 1].T_o_m.inverse() * submaps[i].T_o_m;
    EXPECT_LT((e.T_from_to.matrix() - expected.matrix()).norm(), 1e-12);
    EXPECT_NEAR(e.T_from_to.translation().norm(), 2.4, 1e-9);  // 4 steps of 0.6 m
  }
}

TEST(SubmapBuilder, FlushEmitsOnlyANewPartialSubmap) {
  SyntheticRouteConfig c = straightFlat(7.0);  // first cut at 5.4 m, then 1.6 m more
  SyntheticRoute route(c);
  std::vector<Submap> submaps = teach(route);
  ASSERT_EQ(submaps.size(), 2u);
  EXPECT_EQ(submaps[1].reference.size(), 6u + 2u);  // 6 kept + 2 new poses (6.0, 6.6 m)
  // Stopping right after a cut: nothing new to flush.
  SubmapBuilder builder(c.T_v_c.inverse());
  int emitted = 0;
  for (std::size_t k = 0; k <= 18; ++k) {
    const SyntheticFrame f = route.frame(k);
    emitted += builder.add(f.frame, f.estimate).has_value();
  }
  EXPECT_EQ(emitted, 1);
  EXPECT_FALSE(builder.flush().has_value());
}

TEST(SubmapBuilder, CapsLandmarksKeepingTheMostObserved) {
  SubmapBuilderConfig config;
  config.max_landmarks = 100;
  const std::vector<Submap> submaps = teach(SyntheticRoute(straightFlat(12.0)), config);
  ASSERT_FALSE(submaps.empty());
  SubmapBuilderConfig uncapped;
  uncapped.max_landmarks = 0;
  const std::vector<Submap> all = teach(SyntheticRoute(straightFlat(12.0)), uncapped);
  ASSERT_GT(all[0].landmarkCount(), 100u);
  EXPECT_EQ(submaps[0].landmarkCount(), 100u);
  std::vector<std::uint16_t> sorted = all[0].observations;
  std::sort(sorted.rbegin(), sorted.rend());
  const std::uint16_t min_kept =
      *std::min_element(submaps[0].observations.begin(), submaps[0].observations.end());
  EXPECT_EQ(min_kept, sorted[99]);
}

TEST(SubmapBuilder, ZeroOverlapSharesOnlyTheLastPose) {
  SubmapBuilderConfig config;
  config.overlap = 0.0;
  const std::vector<Submap> submaps = teach(SyntheticRoute(straightFlat(20.0)), config);
  ASSERT_GE(submaps.size(), 3u);
  for (std::size_t i = 0; i + 1 < submaps.size(); ++i)
    EXPECT_EQ(submaps[i + 1].reference.front().frame_index,
              submaps[i].reference.back().frame_index);
}

TEST(SubmapBuilder, RejectsMismatchedInputAndBadConfig) {
  const SyntheticRoute route(straightFlat(5.0));
  SubmapBuilder builder(route.config().T_v_c.inverse());
  SyntheticFrame f = route.frame(0);
  f.estimate.track_ids.pop_back();
  EXPECT_THROW(builder.add(f.frame, f.estimate), std::invalid_argument);
  SubmapBuilderConfig bad;
  bad.overlap = 1.2;
  try {
    SubmapBuilder b(Transform::Identity(), bad);
    FAIL() << "accepted overlap 1.2";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("overlap"), std::string::npos);
  }
}

}  // namespace
}  // namespace vtr::map
