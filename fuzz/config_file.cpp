// Fuzz target: the config reader (config/config_file.hpp), a YAML file to runtime::Config,
// read as `--config FILE` reads it (the size-capped readTextFile, one YAML document). A
// config read back is printed (toYaml) and read again: it must give the same text.
#include "vtr/config/config_file.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using vtr::config::ConfigError;
  const auto file = vtr::fuzz::writeScratchFile("config.yaml", data, size);
  vtr::runtime::Config config;
  if (!vtr::fuzz::readsOrRefuses<ConfigError>([&] { config = vtr::config::loadConfigFile(file); },
                                              file.string()))
    return 0;
  vtr::fuzz::mustSucceed(
      [&] {
        const std::string printed = vtr::config::toYaml(config, false);
        const std::string again = vtr::config::toYaml(vtr::config::parseConfig(printed, "printed"));
        if (again != vtr::config::toYaml(config))
          vtr::fuzz::finding("a config changed in a print and read back");
      },
      "printing and reading back a config that was read");
  return 0;
}
