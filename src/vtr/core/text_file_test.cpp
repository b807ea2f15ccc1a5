// readTextFile reads regular files up to a cap and refuses everything else with the file
// named, without blocking on a FIFO or reading a device that never ends.
#include "vtr/core/text_file.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <string>

namespace vtr {
namespace {

namespace fs = std::filesystem;

class TextFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("vtr_text_file_" + std::to_string(rd()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path write(const std::string& name, const std::string& text) {
    const fs::path file = dir_ / name;
    std::ofstream(file, std::ios::binary) << text;
    return file;
  }
  fs::path dir_;
};

/// The error readTextFile throws (fails the test when none).
TextFileError errorOf(const fs::path& file, std::uintmax_t max_bytes) {
  try {
    readTextFile(file, "rig", max_bytes);
  } catch (const TextFileError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << file;
  return TextFileError(file, TextFileProblem::kUnreadable, "");
}

TEST_F(TextFileTest, ReadsARegularFileUpToTheCap) {
  EXPECT_EQ(readTextFile(write("a.yaml", "a: 1\n"), "rig", 5), "a: 1\n");
  EXPECT_EQ(readTextFile(write("empty.yaml", ""), "rig", 5), "");
  const std::string big(100000, 'x');
  EXPECT_EQ(readTextFile(write("big.txt", big), "rig", 100000).size(), 100000u);
}

TEST_F(TextFileTest, AFileOverTheCapIsRefusedWithItsSizeAndTheCap) {
  const fs::path file = write("six.yaml", "a: 12\n");
  const TextFileError e = errorOf(file, 5);
  EXPECT_EQ(e.kind(), TextFileProblem::kTooLarge);
  EXPECT_EQ(std::string(e.what()),
            file.string() + ": rig file is 6 bytes, more than the cap of 5 bytes");
  const fs::path two_mib = write("big.yaml", std::string(std::size_t{2} << 20, '#'));
  EXPECT_EQ(errorOf(two_mib, kMaxSettingsFileBytes).problem(),
            "rig file is 2097152 bytes (2 MiB), more than the cap of 1048576 bytes (1 MiB)");
}

TEST_F(TextFileTest, FoldersFifosAndDevicesAreRefusedWithoutReading) {
  EXPECT_EQ(errorOf(dir_, 100).problem(), "is a folder, not a regular rig file");
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const TextFileError from_fifo = errorOf(fifo, 100);  // returns at once: no writer needed
  EXPECT_EQ(from_fifo.kind(), TextFileProblem::kNotRegular);
  EXPECT_EQ(std::string(from_fifo.what()), fifo.string() + ": is a FIFO, not a regular rig file");
  EXPECT_EQ(errorOf("/dev/zero", kMaxSettingsFileBytes).problem(),
            "is a character device, not a regular rig file");
}

TEST_F(TextFileTest, AFileThatSaysItIsEmptyIsStillReadToItsCap) {
  // Files under /proc report size 0 and have text; the cap holds on what is read.
  EXPECT_NE(readTextFile("/proc/self/status", "status", 1 << 20).find("Name:"), std::string::npos);
  EXPECT_EQ(errorOf("/proc/self/status", 10).problem(),
            "rig file is larger than the cap of 10 bytes");
}

TEST_F(TextFileTest, AMissingFileIsNamed) {
  const TextFileError e = errorOf(dir_ / "none.yaml", 100);
  EXPECT_EQ(e.kind(), TextFileProblem::kNotFound);
  EXPECT_EQ(std::string(e.what()), (dir_ / "none.yaml").string() + ": rig file not found");
  EXPECT_EQ(errorOf(dir_ / "none" / "x.yaml", 100).kind(), TextFileProblem::kNotFound);
}

TEST(QuoteForError, LongTextIsCutAt80CharactersWithItsLength) {
  EXPECT_EQ(quoteForError("short"), "short");
  EXPECT_EQ(quoteForError(std::string(80, 'a')), std::string(80, 'a'));
  EXPECT_EQ(quoteForError(std::string(50'000'000, 'b')),
            std::string(80, 'b') + "... (50000000 bytes)");
}

}  // namespace
}  // namespace vtr
