// Loading config files: what is accepted, and that every kind of bad input is refused with
// the file, the line and the full key named.
#include "vtr/config/config_file.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace vtr::config {
namespace {

/// The ConfigError parseConfig(yaml, "my.yaml") throws (fails the test if none).
ConfigError errorOf(const std::string& yaml) {
  try {
    parseConfig(yaml, "my.yaml");
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << yaml;
  return ConfigError("", std::nullopt, "", "");
}

void expectError(const std::string& yaml, const std::string& key, const std::string& problem) {
  const ConfigError e = errorOf(yaml);
  EXPECT_EQ(e.source(), "my.yaml") << yaml;
  EXPECT_EQ(e.key(), key) << yaml;
  EXPECT_NE(e.problem().find(problem), std::string::npos) << e.what();
  const std::string what = e.what();
  EXPECT_EQ(what.rfind("my.yaml", 0), 0u) << what;
  EXPECT_NE(what.find(key), std::string::npos) << what;
}

TEST(ConfigFile, EmptyTextIsTheDefaults) {
  for (const char* yaml : {"", "# only a comment\n", "---\n", "vtr_config: 1\n"}) {
    const runtime::Config c = parseConfig(yaml, "empty.yaml");
    EXPECT_EQ(c.front_end.odometry.min_inliers, 12) << yaml;
    EXPECT_EQ(c.repeat.localization.ransac.threshold_px, 3.0) << yaml;
    EXPECT_EQ(c.runtime.delivery, runtime::FrameDelivery::kNewestWins) << yaml;
  }
}

TEST(ConfigFile, OneSectionChangesOnlyItsKeys) {
  const runtime::Config c = parseConfig(
      "localization:\n  ransac:\n    threshold_px: 2.5\n  gate_m: 0.3\nrepeat: {start: "
      "{max_frames: 9}}\n",
      "one.yaml");
  EXPECT_EQ(c.repeat.localization.ransac.threshold_px, 2.5);
  EXPECT_EQ(c.repeat.localization.gate_m, 0.3);
  EXPECT_EQ(c.repeat.start.max_frames, 9);
  EXPECT_EQ(c.repeat.start.neighbours, 1);
  EXPECT_EQ(c.repeat.localization.ransac.max_iterations, 300);
  EXPECT_EQ(c.repeat.max_start_distance_m, 1.5);
  EXPECT_EQ(c.teach.builder.path_length_m, 5.0);
  EXPECT_EQ(c.front_end.extractor.orb.max_features, 1500);
}

TEST(ConfigFile, EnumsBoolsAndEmptySectionsAreRead) {
  const runtime::Config c = parseConfig(
      "extractor: {method: descriptor}\nodometry: {subpixel_refinement: no}\n"
      "runtime: {delivery: every_frame}\ntracker:\nroute_manager: {}\n",
      "x.yaml");
  EXPECT_EQ(c.front_end.extractor.method, vision::StereoMethod::kDescriptor);
  EXPECT_FALSE(c.front_end.odometry.subpixel_refinement);
  EXPECT_EQ(c.runtime.delivery, runtime::FrameDelivery::kEveryFrame);
  EXPECT_EQ(c.repeat.tracker.nominal_speed, 0.5);
}

TEST(ConfigFile, MisspeltKeysAreNamedWithTheirFullPath) {
  expectError("extracter:\n  pixel_sigma: 1\n", "extracter", "did you mean 'extractor'");
  expectError("odometry:\n  min_inlier: 5\n", "odometry.min_inlier", "did you mean 'min_inliers'");
  expectError("extractor:\n  orb:\n    max_featres: 10\n", "extractor.orb.max_featres",
              "did you mean 'max_features'");
  expectError("localization: {ransac: {treshold_px: 2}}", "localization.ransac.treshold_px",
              "did you mean 'threshold_px'");
  expectError("tracker: {banana: 1}", "tracker.banana", "unknown key; the keys here are");
  expectError("runtime: {delivery: newest}", "runtime.delivery",
              "unknown value 'newest' (did you mean 'newest_wins'?)");
}

TEST(ConfigFile, ErrorsGiveTheLine) {
  const ConfigError e = errorOf("odometry:\n  min_inliers: 12\n  max_depth: 3\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_STREQ(e.what(),
               "my.yaml:3: odometry.max_depth: unknown key (did you mean 'max_depth_m'?)");
}

TEST(ConfigFile, WrongTypesAreRefused) {
  expectError("odometry: {max_depth_m: far}", "odometry.max_depth_m",
              "expected a number, got 'far'");
  expectError("odometry: {max_depth_m: '80'}", "odometry.max_depth_m", "expected a number");
  expectError("odometry: {min_inliers: 12.5}", "odometry.min_inliers", "expected an integer");
  expectError("odometry: {subpixel_refinement: maybe}", "odometry.subpixel_refinement",
              "expected true or false");
  expectError("odometry: {max_depth_m: [1, 2]}", "odometry.max_depth_m", "got a list");
  expectError("odometry: {max_depth_m: }", "odometry.max_depth_m", "has no value");
  expectError("odometry: 5", "odometry", "expected a map of keys, got a scalar");
  expectError("extractor: {orb: [1]}", "extractor.orb", "expected a map of keys, got a list");
  expectError("- odometry\n", "", "expected a map of sections, got a list");
}

TEST(ConfigFile, NonFiniteNumbersAreRefused) {
  for (const char* value : {".nan", ".inf", "-.inf", "nan", "inf", "1e999"}) {
    expectError(std::string("localization: {gate_m: ") + value + "}", "localization.gate_m",
                "must be finite");
  }
}

TEST(ConfigFile, OutOfRangeValuesAreRefused) {
  expectError("localization: {ransac: {threshold_px: -1}}", "localization.ransac.threshold_px",
              "must be in (0, 100], got -1");
  expectError("submap_builder: {overlap: 0.95}", "submap_builder.overlap", "must be in [0, 0.9]");
  expectError("extractor: {patch: {half_window: 8}}", "extractor.patch.half_window",
              "must be in [1, 7], got 8");
  expectError("odometry: {min_inliers: 99999999999}", "odometry.min_inliers", "must be in [");
  expectError("odometry: {random_seed: -1}", "odometry.random_seed", "must be in [0, 4294967295]");
  expectError("tracker: {search_window: 0}", "tracker.search_window",
              "must be in [1, 10000], got 0");
  expectError("runtime: {watchdog_s: -0.1}", "runtime.watchdog_s", "must be in [0, 600], got -0.1");
}

TEST(ConfigFile, CrossFieldRulesOfTheAlgorithmsNameTheKey) {
  expectError("submap_builder: {min_spacing_m: 3}", "submap_builder.path_length_m",
              ">= 2 * min_spacing_m");
  expectError("localization: {ransac: {min_iterations: 400}}", "localization.ransac.min_iterations",
              "in [1, max_iterations]");
  expectError("tracker: {min_speed: 0.9}", "tracker.min_speed", "in [0, nominal_speed]");
  expectError("extractor: {patch: {min_disparity: 200}}", "extractor.patch.max_disparity",
              "(min_disparity, min_disparity + 255]");
  expectError("extractor: {stereo: {max_disparity: 0.25}}", "extractor.stereo.max_disparity",
              "must be > min_disparity (0.5)");
  // The line is that of the key the rule names, when the file has it.
  EXPECT_EQ(errorOf("tracker:\n  nominal_speed: 0.5\n  min_speed: 0.9\n").line(), 3);
}

TEST(ConfigFile, DuplicateKeysAndOtherVersionsAreRefused) {
  expectError("odometry: {min_inliers: 5, min_inliers: 6}", "odometry.min_inliers",
              "duplicate key");
  expectError("vtr_config: 2\n", "vtr_config", "format version 2 is not supported");
}

TEST(ConfigFile, UnparsableTextNamesTheSourceAndLine) {
  const ConfigError e = errorOf("odometry:\n  min_inliers: [1, 2\n");
  EXPECT_TRUE(e.key().empty());
  EXPECT_NE(std::string(e.what()).find("my.yaml:"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("not valid YAML"), std::string::npos) << e.what();
}

TEST(ConfigFile, LoadConfigFileNamesTheFile) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("vtr_config_file_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto missing = dir / "missing.yaml";
  EXPECT_THROW(
      {
        try {
          loadConfigFile(missing);
        } catch (const ConfigError& e) {
          EXPECT_EQ(std::string(e.what()), missing.string() + ": config file does not exist");
          throw;
        }
      },
      ConfigError);
  EXPECT_THROW(loadConfigFile(dir), ConfigError);
  const auto file = dir / "good.yaml";
  std::ofstream(file) << "odometry: {min_inliers: 30}\n";
  EXPECT_EQ(loadConfigFile(file).front_end.odometry.min_inliers, 30);
  std::ofstream(file) << "odometry: {min_inliers: 1.5}\n";
  try {
    loadConfigFile(file);
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()),
              file.string() + ":1: odometry.min_inliers: expected an integer, got '1.5'");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vtr::config
