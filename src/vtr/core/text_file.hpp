#pragma once
// The one way vtr reads a small text file a person or a tool wrote: a config, a rig, a world,
// a calibration, a timestamps or trajectory table. Only a regular file is read (a FIFO would
// block forever, /dev/zero never ends, a folder is a mistake), and only up to a cap, so a
// wrong path costs an error message, not the robot's memory.
//
//   const std::string text = readTextFile(file, "rig", kMaxSettingsFileBytes);
//   // throws TextFileError: "calib.yaml: rig file is 2097152 bytes (2 MiB), more than the
//   //                        cap of 1048576 bytes (1 MiB)"
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

namespace vtr {

/// Config, rig, world and calibration files: a few kB each; 1 MiB is far beyond any of them.
inline constexpr std::uintmax_t kMaxSettingsFileBytes = std::uintmax_t{1} << 20;
/// Timestamps, image lists and trajectories: one line per frame or pose; 64 MiB is about
/// 600 000 lines, an hour of ground truth at 200 Hz.
inline constexpr std::uintmax_t kMaxTableFileBytes = std::uintmax_t{64} << 20;

/// Why a text file was not read.
enum class TextFileProblem {
  kNotFound,    ///< nothing at the path
  kNotRegular,  ///< a folder, FIFO, device or socket
  kTooLarge,    ///< over the cap
  kUnreadable,  ///< no permission, an I/O error
};

/// A text file that was not read: what() is "FILE: PROBLEM", problem() the part after the
/// file name, kind() the reason as a value.
class TextFileError : public std::runtime_error {
 public:
  TextFileError(std::filesystem::path file, TextFileProblem kind, std::string problem);

  const std::filesystem::path& file() const { return file_; }
  TextFileProblem kind() const { return kind_; }
  const std::string& problem() const { return problem_; }

 private:
  std::filesystem::path file_;
  TextFileProblem kind_;
  std::string problem_;
};

/// The whole of `file`, a regular file of at most `max_bytes`; `what` names the kind of
/// file in errors ("config" -> "config file not found"). Never blocks on a FIFO and never
/// reads more than max_bytes + 1 bytes, also from a file that grows while it is read.
std::string readTextFile(const std::filesystem::path& file, std::string_view what,
                         std::uintmax_t max_bytes);

/// `text` as it may be quoted in an error: the first 80 characters and "... (N bytes)" when
/// it is longer, so a 50 MB value does not become a 50 MB message.
std::string quoteForError(std::string_view text);

}  // namespace vtr
