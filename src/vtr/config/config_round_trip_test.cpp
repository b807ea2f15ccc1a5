// Round trips through the YAML text and completeness of the key table.
#include <gtest/gtest.h>

#include "vtr/config/config_file.hpp"
#include "vtr/config/testing/config_visitors.hpp"

namespace vtr::config {
namespace {

using testing::flatFields;
using testing::memberCount;
using testing::tableEntries;

void expectSameFields(const runtime::Config& expected, const runtime::Config& actual) {
  const auto want = flatFields(expected);
  const auto got = flatFields(actual);
  ASSERT_EQ(want.size(), got.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(want[i].first, got[i].first);
    EXPECT_EQ(want[i].second, got[i].second) << want[i].first;
  }
}

TEST(ConfigRoundTrip, DefaultsReadBackToTheDefaults) {
  const runtime::Config defaults;
  expectSameFields(defaults, parseConfig(defaultConfigYaml(), "defaults"));
  expectSameFields(defaults, parseConfig(toYaml(defaults, false), "defaults"));
}

TEST(ConfigRoundTrip, KeysAreFullPathsWithExactDefaults) {
  const auto flat = flatFields(runtime::Config{});
  EXPECT_EQ(flat.front().first, "extractor.feature_type");
  const auto find = [&](const std::string& key) {
    for (const auto& [k, v] : flat)
      if (k == key) return v;
    return std::string("missing");
  };
  EXPECT_EQ(find("localization.ransac.threshold_px"), "3.0");
  EXPECT_EQ(find("submap_builder.plane.min_spread_ratio"), "0.001");
  EXPECT_EQ(find("route_manager.max_heading_error"), "0.5235987755982988");
  EXPECT_EQ(find("extractor.patch.max_disparity"), "160");
}

TEST(ConfigRoundTrip, EveryFieldKeepsANonDefaultValue) {
  runtime::Config changed;
  testing::Perturber perturb;
  fields(perturb, changed);
  EXPECT_EQ(perturb.unchanged, 0);  // every field, the feature type too (orb, orb-upright)
  const auto defaults = flatFields(runtime::Config{});
  const auto moved = flatFields(changed);
  int same = 0;
  for (std::size_t i = 0; i < defaults.size(); ++i)
    if (defaults[i].second == moved[i].second) ++same;
  EXPECT_EQ(same, perturb.unchanged);
  for (bool comments : {true, false})
    expectSameFields(changed, parseConfig(toYaml(changed, comments), "changed"));
}

TEST(ConfigRoundTrip, DoublesSurviveExactly) {
  runtime::Config c;
  c.repeat.tracker.k_heading = 0.1 + 0.2;  // 0.30000000000000004
  c.repeat.localization.gate_deg = 1e-300;
  c.front_end.odometry.max_depth_m = 9876.0078125;
  const runtime::Config back = parseConfig(toYaml(c), "exact");
  EXPECT_EQ(back.repeat.tracker.k_heading, 0.1 + 0.2);
  EXPECT_EQ(back.repeat.localization.gate_deg, 1e-300);
  EXPECT_EQ(back.front_end.odometry.max_depth_m, 9876.0078125);
}

// A field added to a config struct but not to config_fields.hpp could not be configured:
// each struct's table must have as many entries as the struct has members.
TEST(ConfigTable, EveryMemberOfEveryStructIsInTheTable) {
  EXPECT_EQ(tableEntries<vision::OrbConfig>(), memberCount<vision::OrbConfig>());
  EXPECT_EQ(tableEntries<vision::GridConfig>(), memberCount<vision::GridConfig>());
  EXPECT_EQ(tableEntries<vision::PatchStereoConfig>(), memberCount<vision::PatchStereoConfig>());
  EXPECT_EQ(tableEntries<vision::StereoMatchConfig>(), memberCount<vision::StereoMatchConfig>());
  EXPECT_EQ(tableEntries<vision::StereoExtractorConfig>(),
            memberCount<vision::StereoExtractorConfig>());
  EXPECT_EQ(tableEntries<odometry::OdometryConfig>(), memberCount<odometry::OdometryConfig>());
  EXPECT_EQ(tableEntries<map::GroundPlaneConfig>(), memberCount<map::GroundPlaneConfig>());
  EXPECT_EQ(tableEntries<map::SubmapBuilderConfig>(), memberCount<map::SubmapBuilderConfig>());
  EXPECT_EQ(tableEntries<localization::LandmarkMatchConfig>(),
            memberCount<localization::LandmarkMatchConfig>());
  EXPECT_EQ(tableEntries<localization::LandmarkRansacConfig>(),
            memberCount<localization::LandmarkRansacConfig>());
  EXPECT_EQ(tableEntries<localization::LocalizationConfig>(),
            memberCount<localization::LocalizationConfig>());
  EXPECT_EQ(tableEntries<control::PathTrackerConfig>(), memberCount<control::PathTrackerConfig>());
  EXPECT_EQ(tableEntries<navigation::RouteManagerConfig>(),
            memberCount<navigation::RouteManagerConfig>());
  EXPECT_EQ(tableEntries<runtime::RuntimeConfig>(), memberCount<runtime::RuntimeConfig>());
  EXPECT_EQ(tableEntries<runtime::SensorFaultConfig>(), memberCount<runtime::SensorFaultConfig>());
  // RepeatConfig's tracker, route and localization are top-level sections of their own.
  EXPECT_EQ(tableEntries<navigation::RepeatConfig>() + 3, memberCount<navigation::RepeatConfig>());
  // The file's sections: extractor + odometry (front end), submap_builder (teach),
  // localization + tracker + route_manager + repeat (repeat), runtime.
  EXPECT_EQ(memberCount<navigation::FrontEndConfig>(), 2u);
  EXPECT_EQ(memberCount<navigation::TeachConfig>(), 1u);
  EXPECT_EQ(memberCount<runtime::Config>(), 4u);
  EXPECT_EQ(tableEntries<runtime::Config>(), 2u + 1u + 4u + 1u);
}

}  // namespace
}  // namespace vtr::config
