// Fuzz target: the world file reader (sim/world_file.hpp). The input is the world YAML, read
// from a file through the size-capped readTextFile as `--world FILE` reads it.
#include "vtr/sim/world_file.hpp"

#include <stdexcept>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = vtr::fuzz::writeScratchFile("world.yaml", data, size);
  vtr::fuzz::readsOrRefuses<std::invalid_argument>([&] { vtr::sim::loadWorldFile(file.string()); },
                                                   file.string());
  return 0;
}
