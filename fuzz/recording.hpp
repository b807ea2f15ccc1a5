#pragma once
// A recording on disk for the dataset fuzz targets: folders and files with valid contents in
// the scratch folder. Each input replaces one file: its first byte picks the file (modulo the
// count), the rest is the file's new content; the next input puts the valid content back.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "vtr/io/stereo_dataset.hpp"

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

/// The dataset targets' one input: writes it over the file it picks, opens the recording that
/// file belongs to (`other` when its first folder is not `main`) with `open` and reads every
/// timestamp and the ground truth; the reader must return or refuse with a DatasetError
/// naming the recording.
template <class Open>
int fuzzRecording(Recordings& r, const std::uint8_t* data, std::size_t size,
                  const std::string& main, const std::string& other, Open&& open) {
  const std::size_t index = r.replace(data, size);
  const bool in_other = index < r.files().size() && r.files()[index].path.begin()->string() != main;
  const auto root = r.root(in_other ? other : main);
  readsOrRefuses<io::DatasetError>(
      [&] {
        const auto dataset = open(root);
        for (std::size_t i = 0; i < dataset->size(); ++i) dataset->timestamp(i);
        dataset->groundTruth();
      },
      root.string());
  return 0;
}

}  // namespace vtr::fuzz
