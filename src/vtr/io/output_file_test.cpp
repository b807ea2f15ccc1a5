#include "vtr/io/output_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "vtr/io/test_folder.hpp"

namespace vtr::io {
namespace {

namespace fs = std::filesystem;

std::string contentOf(const fs::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t entriesIn(const fs::path& folder) {
  return static_cast<std::size_t>(
      std::distance(fs::directory_iterator(folder), fs::directory_iterator()));
}

TEST(OutputFile, TheOldFileStaysUntilTheNewOneIsCommitted) {
  const testing::TestFolder dir("output_file");
  const fs::path file = dir.path() / "log.csv";
  writeFileAtomically(file, "old\n");
  {
    OutputFile out(file);
    out.stream() << "new\n";
    EXPECT_EQ(contentOf(file), "old\n");  // a run that dies here leaves the old log
    EXPECT_EQ(entriesIn(dir.path()), 2u);
    out.commit();
  }
  EXPECT_EQ(contentOf(file), "new\n");
  EXPECT_EQ(entriesIn(dir.path()), 1u);
}

TEST(OutputFile, WithoutCommitNothingChangesAndNothingIsLeft) {
  const testing::TestFolder dir("output_file");
  const fs::path file = dir.path() / "log.csv";
  writeFileAtomically(file, "old\n");
  {
    OutputFile out(file);
    out.stream() << "a refused run's header\n";
  }
  EXPECT_EQ(contentOf(file), "old\n");
  EXPECT_EQ(entriesIn(dir.path()), 1u);
}

TEST(OutputFile, ThroughASymlinkTheTargetIsReplacedNotTheLink) {
  const testing::TestFolder dir("output_file");
  writeFileAtomically(dir.path() / "target.csv", "old\n");
  fs::create_symlink("target.csv", dir.path() / "link.csv");
  writeFileAtomically(dir.path() / "link.csv", "new\n");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir.path() / "link.csv")));
  EXPECT_EQ(contentOf(dir.path() / "target.csv"), "new\n");
}

TEST(OutputFile, ADeviceIsWrittenInPlaceNeverRenamedOver) {
  writeFileAtomically("/dev/null", "discarded\n");
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(OutputFile, AFolderOrAMissingFolderIsRefusedNamingTheDestination) {
  const testing::TestFolder dir("output_file");
  try {
    OutputFile out(dir.path());
    FAIL() << "a folder was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(dir.path().string() + ": it is a folder"),
              std::string::npos)
        << e.what();
  }
  const fs::path missing = dir.path() / "none" / "log.csv";
  try {
    OutputFile out(missing);
    FAIL() << "a missing folder was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write " + missing.string()), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace vtr::io
