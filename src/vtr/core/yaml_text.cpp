#include "vtr/core/yaml_text.hpp"

#include <string_view>
#include <vector>

namespace vtr {
namespace {

std::string describe(std::size_t documents, std::optional<int> line) {
  std::string out = "holds " + std::to_string(documents) + " YAML documents";
  if (line) out += " (the second starts at line " + std::to_string(*line) + ", '---')";
  return out + "; vtr reads one";
}

/// 0-based start of each line of `text`.
std::vector<std::size_t> lineStarts(std::string_view text) {
  std::vector<std::size_t> starts{0};
  for (std::size_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') starts.push_back(i + 1);
  return starts;
}

/// The 1-based line of the '---' that starts the second document: the last one at or
/// before `content_line` (0-based, the document's first node), or the last one of the text.
std::optional<int> separatorLine(std::string_view text, std::optional<int> content_line) {
  const std::vector<std::size_t> starts = lineStarts(text);
  int last = static_cast<int>(starts.size()) - 1;
  if (content_line && *content_line < last) last = *content_line;
  for (int i = last; i >= 0; --i) {
    if (text.substr(starts[static_cast<std::size_t>(i)]).starts_with("---")) return i + 1;
  }
  return content_line ? std::optional<int>(*content_line + 1) : std::nullopt;
}

}  // namespace

ExtraYamlDocument::ExtraYamlDocument(std::size_t documents, std::optional<int> line)
    : std::runtime_error(describe(documents, line)), documents_(documents), line_(line) {}

YAML::Node loadOneYamlDocument(const std::string& text) {
  std::vector<YAML::Node> documents = YAML::LoadAll(text);
  if (documents.empty()) return YAML::Node();
  if (documents.size() == 1) return documents.front();
  const YAML::Mark mark = documents[1].Mark();
  const std::optional<int> content = mark.is_null() ? std::nullopt : std::optional<int>(mark.line);
  throw ExtraYamlDocument(documents.size(), separatorLine(text, content));
}

}  // namespace vtr
