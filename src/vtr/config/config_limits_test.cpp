// Every numeric key has a range a 2-core robot runs (values that allocated 60 GB or gave no
// frame in 100 s are refused naming the key), config files are read as regular files of at
// most 1 MiB holding one YAML document, and errors quote long values short.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "vtr/config/config_file.hpp"
#include "vtr/config/testing/config_visitors.hpp"

namespace vtr::config {
namespace {

namespace fs = std::filesystem;

/// The ConfigError parseConfig(yaml, "my.yaml") throws (fails the test if none).
ConfigError errorOf(const std::string& yaml) {
  try {
    parseConfig(yaml, "my.yaml");
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << yaml.substr(0, 200);
  return ConfigError("", std::nullopt, "", "");
}

/// "a.b.c" = v as nested YAML maps: "a: {b: {c: v}}".
std::string nested(const std::string& key, const std::string& value) {
  const std::size_t dot = key.find('.');
  if (dot == std::string::npos) return key + ": " + value;
  return key.substr(0, dot) + ": {" + nested(key.substr(dot + 1), value) + "}";
}

TEST(ConfigLimits, EveryNumericKeyButTheSeedsHasAnUpperBound) {
  testing::NumericRanges table;
  runtime::Config config;
  fields(table, config);
  ASSERT_GT(table.ranges.size(), 140u);
  for (const auto& [key, range] : table.ranges) {
    if (key == "odometry.random_seed" || key == "localization.seed") continue;
    EXPECT_TRUE(std::isfinite(range.hi)) << key << " has no upper bound";
    EXPECT_TRUE(std::isfinite(range.lo)) << key << " has no lower bound";
  }
}

TEST(ConfigLimits, AValueAboveEveryUpperBoundIsRefusedNamingTheKey) {
  testing::NumericRanges table;
  runtime::Config config;
  fields(table, config);
  int refused = 0;
  for (const auto& [key, range] : table.ranges) {
    if (!std::isfinite(range.hi)) continue;
    const std::string above = std::to_string(static_cast<long long>(std::floor(range.hi)) + 1);
    const ConfigError e = errorOf(nested(key, above));
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.problem().find("must be"), std::string::npos) << e.what();
    ++refused;
  }
  EXPECT_GT(refused, 140);
}

TEST(ConfigLimits, TheValuesThatCouldNotRunAreRefused) {
  EXPECT_EQ(std::string(errorOf("odometry: {ransac_iterations: 2147483647}\n").what()),
            "my.yaml:1: odometry.ransac_iterations: must be in [1, 10000], got 2147483647");
  EXPECT_EQ(errorOf("extractor: {orb: {edge_threshold: 100000}}").problem(),
            "must be in [0, 128], got 100000");
  EXPECT_EQ(errorOf("extractor: {orb: {patch_size: 100000}}").key(), "extractor.orb.patch_size");
  EXPECT_EQ(errorOf("extractor: {grid: {cols: 100000, rows: 100000}}").key(),
            "extractor.grid.cols");
  EXPECT_EQ(errorOf("extractor: {grid: {rows: 100000}}").key(), "extractor.grid.rows");
  EXPECT_EQ(errorOf("extractor: {orb: {max_features: 2000000000}}").problem(),
            "must be in [1, 20000], got 2000000000");
  EXPECT_EQ(errorOf("extractor: {orb: {max_features: 2e9}}").key(), "extractor.orb.max_features");
  EXPECT_EQ(errorOf("runtime: {shutdown_timeout_s: 1e9}").problem(),
            "must be in (0, 600], got 1e9");
}

TEST(ConfigLimits, TheGridFillIsBoundedByTheKeypointsAFrameMayHave) {
  const ConfigError e = errorOf("extractor: {grid: {cols: 256, rows: 256, fill_per_cell: 5}}");
  EXPECT_EQ(e.key(), "extractor.grid.fill_per_cell");
  EXPECT_EQ(e.problem(), "must be at most 20000 / (cols x rows) = 0 for a 256x256 grid, got 5");
  EXPECT_EQ(parseConfig("extractor: {grid: {cols: 100, rows: 40, fill_per_cell: 5}}", "ok")
                .front_end.extractor.grid.cols,
            100);
}

TEST(ConfigLimits, LongValuesAreQuotedShort) {
  const std::string long_value(5'000'000, '7');
  const ConfigError e = errorOf("odometry: {min_inliers: " + long_value + "}\n");
  EXPECT_EQ(e.key(), "odometry.min_inliers");
  EXPECT_EQ(e.problem(), "must be in [-2147483648, 2147483647], got " + std::string(80, '7') +
                             "... (5000000 bytes)");
  const std::string long_key(1000, 'k');  // YAML keys end at 1024 characters
  const ConfigError key_error = errorOf("odometry: {" + long_key + ": 1}\n");
  EXPECT_EQ(key_error.key(), "odometry." + std::string(80, 'k') + "... (1000 bytes)");
  const ConfigError choice = errorOf("runtime: {delivery: " + std::string(1000, 'x') + "}\n");
  EXPECT_LT(std::string(choice.what()).size(), 300u) << choice.what();
}

TEST(ConfigLimits, ASecondYamlDocumentIsRefusedNamingTheFile) {
  const ConfigError e = errorOf("odometry: {min_inliers: 30}\n---\nodometry: {min_inliers: 5}\n");
  EXPECT_EQ(
      std::string(e.what()),
      "my.yaml:2: holds 2 YAML documents (the second starts at line 2, '---'); vtr reads one");
  EXPECT_EQ(e.line(), 2);
  EXPECT_TRUE(e.key().empty());
}

class ConfigFileLimits : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("vtr_config_limits_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  /// what() of the ConfigError loadConfigFile(file) throws.
  static std::string loadError(const fs::path& file) {
    try {
      loadConfigFile(file);
    } catch (const ConfigError& e) {
      EXPECT_EQ(e.source(), file.string());
      return e.what();
    }
    ADD_FAILURE() << "no error for " << file;
    return "";
  }
  fs::path dir_;
};

TEST_F(ConfigFileLimits, DevicesFifosAndFoldersAreRefusedWithoutReading) {
  EXPECT_EQ(loadError("/dev/zero"), "/dev/zero: is a character device, not a regular config file");
  const fs::path fifo = dir_ / "fifo.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(loadError(fifo), fifo.string() + ": is a FIFO, not a regular config file");
  EXPECT_EQ(loadError(dir_), dir_.string() + ": is a folder, not a regular config file");
}

TEST_F(ConfigFileLimits, AFileOverOneMebibyteIsRefusedWithItsSize) {
  const fs::path big = dir_ / "big.yaml";
  std::ofstream(big) << "# " << std::string((1 << 20) - 2, 'x') << "\n";  // 1 MiB + 1 byte
  EXPECT_EQ(loadError(big), big.string() +
                                ": config file is 1048577 bytes, more than the cap of 1048576 "
                                "bytes (1 MiB)");
  const fs::path ok = dir_ / "ok.yaml";
  std::ofstream(ok) << "vtr_config: 1\n# " << std::string((1 << 20) - 17, 'x') << "\n";
  EXPECT_EQ(fs::file_size(ok), 1u << 20);
  EXPECT_EQ(loadConfigFile(ok).front_end.odometry.min_inliers, 12);
}

TEST_F(ConfigFileLimits, ASecondDocumentInAFileIsRefusedNamingTheFile) {
  const fs::path file = dir_ / "two.yaml";
  std::ofstream(file) << "vtr_config: 1\n---\nodometry: {min_inliers: 5}\n";
  EXPECT_EQ(loadError(file),
            file.string() +
                ":2: holds 2 YAML documents (the second starts at line 2, '---'); vtr reads one");
}

}  // namespace
}  // namespace vtr::config
