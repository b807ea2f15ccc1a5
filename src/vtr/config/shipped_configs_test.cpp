// Every vtr config shipped in config/ loads, and config/vtr-default.yaml is exactly what
// `vtr config` prints, so it cannot go stale.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "vtr/config/config_file.hpp"

namespace vtr::config {
namespace {

namespace fs = std::filesystem;

const fs::path kConfigDir = fs::path(VTR_SOURCE_DIR) / "config";

std::string readText(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ShippedConfigs, EveryVtrConfigInTheConfigFolderLoads) {
  int configs = 0;
  for (const auto& entry : fs::directory_iterator(kConfigDir)) {
    if (entry.path().extension() != ".yaml") continue;  // worlds/ is a folder of world files
    const YAML::Node root = YAML::LoadFile(entry.path().string());
    if (root.IsMap() && root["vtr_stereo_rig"]) continue;  // a rig file, docs/data-formats.md
    ASSERT_TRUE(root.IsMap() && root["vtr_config"])
        << entry.path() << " is neither a rig file nor a vtr config (no vtr_config key)";
    EXPECT_NO_THROW(loadConfigFile(entry.path())) << entry.path();
    ++configs;
  }
  EXPECT_GE(configs, 1);
}

TEST(ShippedConfigs, TheShippedDefaultIsWhatVtrConfigPrints) {
  const fs::path file = kConfigDir / "vtr-default.yaml";
  ASSERT_TRUE(fs::exists(file)) << file;
  EXPECT_EQ(readText(file), defaultConfigYaml())
      << file << " is stale: regenerate it with `vtr config > config/vtr-default.yaml`";
}

}  // namespace
}  // namespace vtr::config
