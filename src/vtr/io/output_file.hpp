#pragma once
// A file written under a temporary name beside its destination and moved into place by
// commit() (rename(2), atomic on one filesystem): until then, and when the writer dies or
// never commits, the destination keeps what it held. A run refused at its start, or killed,
// never leaves a truncated or half-written log in place of the last good one.
#include <filesystem>
#include <fstream>
#include <string>

namespace vtr::io {

class OutputFile {
 public:
  /// Opens the temporary file (".NAME.partial-PID-N" beside `destination`); throws
  /// std::runtime_error naming the destination when it cannot be written.
  explicit OutputFile(std::filesystem::path destination);
  /// Without commit(), removes the temporary file; the destination is left as it was.
  ~OutputFile();
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;

  std::ostream& stream() { return out_; }
  /// Throws std::runtime_error naming the destination when a write failed (a full disk).
  void checkWritten() const;
  /// Flushes, syncs and moves the file into place; throws std::runtime_error naming the
  /// destination when it cannot (the temporary file is then removed). Once only.
  void commit();
  bool committed() const { return committed_; }
  const std::filesystem::path& destination() const { return destination_; }

 private:
  std::filesystem::path destination_, target_, temporary_;
  std::ofstream out_;
  bool direct_ = false;  ///< not a regular file (a device, a FIFO): written in place
  bool committed_ = false;
};

/// Writes `text` to `destination` through an OutputFile: all of it, or nothing changes.
void writeFileAtomically(const std::filesystem::path& destination, const std::string& text);

}  // namespace vtr::io
