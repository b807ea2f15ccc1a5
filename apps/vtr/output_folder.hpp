#pragma once
// A command's output FOLDER (--out DIR of sim record, sim preview, demo, map show), checked
// before any work: a recording of 10 frames written over one of 30 must not leave frames
// 10-29 behind, nor a demo overwrite a route without being told.
//   * a new folder (in a writable ancestor) or an empty one is used as it is;
//   * a non-empty one is refused, naming it and --overwrite;
//   * with --overwrite, the files the command writes there are deleted first (others kept).
#include <filesystem>
#include <string>
#include <vector>

namespace vtr::cli {

/// What a command writes in its folder: fnmatch(3) patterns of paths relative to it
/// (FNM_PATHNAME: `*` stays within one folder, e.g. "left/[0-9]*.png"), and the subfolders
/// it makes, removed when clearing leaves them empty (listed deepest first).
struct OwnedFiles {
  std::vector<std::string> files;
  std::vector<std::string> folders;
};

/// Checks `folder` for `option` as above; with `overwrite`, deletes the owned files in it.
/// Throws std::invalid_argument naming the option and the folder.
void prepareOutputFolder(const std::filesystem::path& folder, const OwnedFiles& owned,
                         bool overwrite, const std::string& option = "--out");

/// Whether `relative` (a path inside the folder) is one of `owned.files`.
bool isOwned(const OwnedFiles& owned, const std::filesystem::path& relative);

}  // namespace vtr::cli
