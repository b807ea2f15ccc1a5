#pragma once
// A recording on disk for the dataset fuzz targets: folders and files with valid contents in
// the scratch folder. Each input replaces one file: its first byte picks the file (modulo the
// count), the rest is the file's new content; the next input puts the valid content back.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace vtr::fuzz {

struct RecordingFile {
  std::filesystem::path path;  ///< below the scratch folder: recording/folder/file
  std::string valid;           ///< its content in a valid recording
};

class Recordings {
 public:
  /// Makes `folders`, `files` (the ones inputs replace) and `fixed` (the others), paths
  /// relative to the scratch folder.
  Recordings(std::vector<std::filesystem::path> folders, std::vector<RecordingFile> files,
             const std::vector<RecordingFile>& fixed = {});

  /// Puts the last replaced file back, then writes the input over the file it picks;
  /// returns that file's index. An empty input changes nothing and returns files().size().
  std::size_t replace(const std::uint8_t* data, std::size_t size);
  const std::vector<RecordingFile>& files() const { return files_; }
  std::filesystem::path root(const std::filesystem::path& recording) const;

  /// One seed per file (its index byte and valid content) into `dir`.
  void writeSeeds(const std::filesystem::path& dir) const;

 private:
  std::vector<RecordingFile> files_;
  std::size_t replaced_ = 0;
  bool dirty_ = false;
};

/// In LLVMFuzzerInitialize: with VTR_FUZZ_WRITE_SEEDS=DIR in the environment, writes the
/// seeds of `recordings` to DIR and exits.
void writeSeedsIfAsked(const Recordings& recordings);

}  // namespace vtr::fuzz
