// Fuzz target: the map store's metadata (the `meta` table, map/map_metadata.hpp),
// fromKeyValues on rows made from the input: one "key=value" per line. A refusal is
// std::invalid_argument naming the key; metadata read back must convert to the same rows.
// VTR_FUZZ_WRITE_SEEDS=DIR writes a seed input (the rows of a valid store) to DIR and exits.
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "fuzz_support.hpp"
#include "map_fixtures.hpp"

namespace {

using Rows = std::map<std::string, std::string>;

Rows parse(const std::string& text) {
  Rows rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t equals = line.find('=');
    if (equals == std::string::npos) continue;
    rows[line.substr(0, equals)] = line.substr(equals + 1);
  }
  return rows;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("VTR_FUZZ_WRITE_SEEDS")) {
    std::filesystem::create_directories(dir);
    {
      std::ofstream out(std::filesystem::path(dir) / "meta.txt");
      for (const auto& [key, value] : vtr::map::toKeyValues(vtr::fuzz::fixtureMetadata()))
        if (value.find('\n') == std::string::npos) out << key << "=" << value << "\n";
      out << "format=vtr-map\n";
    }
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Rows rows = parse(std::string(reinterpret_cast<const char*>(data), size));
  vtr::map::MapMetadata metadata;
  if (!vtr::fuzz::readsOrRefuses<std::invalid_argument>(
          [&] { metadata = vtr::map::fromKeyValues(rows); }, "metadata key '"))
    return 0;
  const Rows written = vtr::map::toKeyValues(metadata);
  vtr::fuzz::mustSucceed(
      [&] {
        if (vtr::map::toKeyValues(vtr::map::fromKeyValues(written)) != written)
          vtr::fuzz::finding("metadata changed in a write and read back");
      },
      "reading back metadata that was read");
  return 0;
}
