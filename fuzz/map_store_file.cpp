// Fuzz target: opening a map store file (map/map_store.hpp). The input is the SQLite file;
// MapStore::open checks it and everything in it is read (readEverything). A corrupt store
// must be refused with a MapStoreError naming the file, never crash.
// VTR_FUZZ_WRITE_SEEDS=DIR writes seed stores (format versions 1 and 2, 512-byte pages) to DIR
// and exits.
#include "fuzz_support.hpp"
#include "map_fixtures.hpp"

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  if (const char* dir = std::getenv("VTR_FUZZ_WRITE_SEEDS")) {
    std::filesystem::create_directories(dir);
    for (const int version : {1, 2})
      vtr::fuzz::makeFixtureStore(
          std::filesystem::path(dir) / ("v" + std::to_string(version) + ".vtrmap"), version, 512);
    std::exit(0);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = vtr::fuzz::writeScratchFile("store.vtrmap", data, size);
  vtr::fuzz::readsOrRefuses<vtr::map::MapStoreError>(
      [&] { vtr::fuzz::readEverything(vtr::map::MapStore::open(file)); }, file.string());
  return 0;
}
