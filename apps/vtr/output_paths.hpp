#pragma once
// Output paths are checked before a command does its work: a pass that runs for minutes must
// not fail at the end because its --out cannot be written.
#include <filesystem>
#include <string>

namespace vtr::cli {

/// True when files can be created in `folder` (it exists, is a folder, and a file made in it
/// and removed at once could be made: root and /proc fool access(2)).
bool writableFolder(const std::filesystem::path& folder);

/// Throws std::invalid_argument naming the option and the file, with the reason, unless
/// `file` can be written: a path (not empty) with a file name (not "out/"), an existing
/// writable file, or a new one in a writable folder (with creates_folders, in the nearest
/// existing ancestor the command creates the missing folders in).
void requireWritable(const std::filesystem::path& file, const std::string& option,
                     bool creates_folders = false);

}  // namespace vtr::cli
