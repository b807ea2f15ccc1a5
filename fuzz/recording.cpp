#include "recording.hpp"

#include <cstdlib>
#include <fstream>

#include "fuzz_support.hpp"

namespace vtr::fuzz {
namespace fs = std::filesystem;

Recordings::Recordings(std::vector<fs::path> folders, std::vector<RecordingFile> files,
                       const std::vector<RecordingFile>& fixed)
    : files_(std::move(files)) {
  for (const fs::path& folder : folders) fs::create_directories(scratchDir() / folder);
  for (const RecordingFile& file : files_) writeScratchFile(file.path.string(), file.valid);
  for (const RecordingFile& file : fixed) writeScratchFile(file.path.string(), file.valid);
}

std::size_t Recordings::replace(const std::uint8_t* data, std::size_t size) {
  if (dirty_) writeScratchFile(files_[replaced_].path.string(), files_[replaced_].valid);
  dirty_ = false;
  if (size == 0) return files_.size();
  replaced_ = data[0] % files_.size();
  writeScratchFile(files_[replaced_].path.string(), data + 1, size - 1);
  dirty_ = true;
  return replaced_;
}

fs::path Recordings::root(const fs::path& recording) const { return scratchDir() / recording; }

void Recordings::writeSeeds(const fs::path& dir) const {
  fs::create_directories(dir);
  for (std::size_t i = 0; i < files_.size(); ++i) {
    std::ofstream out(dir / (std::to_string(i) + "-" + files_[i].path.filename().string()),
                      std::ios::binary);
    out << static_cast<char>(i) << files_[i].valid;
  }
}

void writeSeedsIfAsked(const Recordings& recordings) {
  if (const char* dir = std::getenv("VTR_FUZZ_WRITE_SEEDS")) {
    recordings.writeSeeds(dir);
    std::exit(0);
  }
}

}  // namespace vtr::fuzz
