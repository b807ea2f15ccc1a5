#include "fuzz_support.hpp"

#include <unistd.h>

#include <fstream>
#include <system_error>

namespace vtr::fuzz {
namespace fs = std::filesystem;

namespace {

fs::path makeScratchDir() {
  const fs::path dir = fs::temp_directory_path() / ("vtr-fuzz-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::atexit([] {
    std::error_code ec;
    fs::remove_all(scratchDir(), ec);
  });
  return dir;
}

}  // namespace

const fs::path& scratchDir() {
  static const fs::path dir = makeScratchDir();
  return dir;
}

fs::path writeScratchFile(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const fs::path file = scratchDir() / name;
  fs::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) finding("cannot write the scratch file " + file.string());
  return file;
}

fs::path writeScratchFile(const std::string& name, std::string_view text) {
  return writeScratchFile(name, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

void finding(const std::string& what) {
  std::fprintf(stderr, "\n==FINDING== %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

}  // namespace vtr::fuzz
