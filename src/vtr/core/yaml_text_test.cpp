// loadOneYamlDocument reads one YAML document and refuses a second, naming its line.
#include "vtr/core/yaml_text.hpp"

#include <gtest/gtest.h>

#include <string>

namespace vtr {
namespace {

/// The error for `text` (fails the test when none).
ExtraYamlDocument errorOf(const std::string& text) {
  try {
    loadOneYamlDocument(text);
  } catch (const ExtraYamlDocument& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return ExtraYamlDocument(0, std::nullopt);
}

TEST(YamlText, OneDocumentIsRead) {
  EXPECT_EQ(loadOneYamlDocument("a: 1\n")["a"].as<int>(), 1);
  EXPECT_EQ(loadOneYamlDocument("---\na: 2\n...\n")["a"].as<int>(), 2);
  EXPECT_TRUE(loadOneYamlDocument("").IsNull());
  EXPECT_TRUE(loadOneYamlDocument("# a comment\n").IsNull());
}

TEST(YamlText, ASecondDocumentIsRefusedWithItsLine) {
  const ExtraYamlDocument e = errorOf("a: 1\nb: 2\n---\nc: 3\n");
  EXPECT_EQ(e.documents(), 2u);
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(std::string(e.what()),
            "holds 2 YAML documents (the second starts at line 3, '---'); vtr reads one");
  EXPECT_EQ(errorOf("---\na: 1\n---\nb: 2\n---\nc: 3\n").documents(), 3u);
  EXPECT_EQ(errorOf("---\na: 1\n---\nb: 2\n---\nc: 3\n").line(), 3);
  EXPECT_EQ(errorOf("a: 1\n---\n").documents(), 2u);  // an empty second document too
  EXPECT_EQ(errorOf("a: 1\n---\n").line(), 2);
}

TEST(YamlText, MarkersInsideTheDocumentAndAfterItsEnd) {
  EXPECT_EQ(loadOneYamlDocument("%YAML 1.2\n---\na: |\n  ---\n  text\n")["a"].as<std::string>(),
            "---\ntext\n");  // indented: text of the block scalar, no marker
  EXPECT_EQ(errorOf("a: 1\n...\nb: 2\n").line(), 3);  // a bare document after the end
  EXPECT_EQ(errorOf("a: 1\n...\n---\nb: 2\n").line(), 3);
  EXPECT_EQ(loadOneYamlDocument("a: 1\n...\n# only a comment after the end\n")["a"].as<int>(), 1);
}

// Found by fuzz/rig_file.cpp: yaml-cpp's LoadAll never returned on these (1.5 GB in 10 s).
TEST(YamlText, InputThatHangsYamlCppLoadAllReturns) {
  for (const char* text : {", A raw# ", "\x00,vtr_stereo_rig: 1\n", "# c\nx: , high\n, y\n"}) {
    try {
      loadOneYamlDocument(text);
    } catch (const YAML::Exception&) {
    }
  }
  SUCCEED();
}

TEST(YamlText, BadYamlIsAYamlException) {
  EXPECT_THROW(loadOneYamlDocument("a: [1, 2\n"), YAML::Exception);
}

}  // namespace
}  // namespace vtr
