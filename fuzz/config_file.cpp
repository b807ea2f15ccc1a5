// Fuzz target: the config reader (config/config_file.hpp), YAML text to runtime::Config. A
// config read back is printed (toYaml) and read again: it must give the same text.
#include "vtr/config/config_file.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using vtr::config::ConfigError;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz-config.yaml";
  vtr::runtime::Config config;
  if (!vtr::fuzz::readsOrRefuses<ConfigError>(
          [&] { config = vtr::config::parseConfig(text, source); }, source))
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
