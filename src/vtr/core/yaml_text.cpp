#include "vtr/core/yaml_text.hpp"

#include <cctype>
#include <string_view>

namespace vtr {
namespace {

std::string describe(std::size_t documents, std::optional<int> line) {
  std::string out = "holds " + std::to_string(documents) + " YAML documents";
  if (line) out += " (the second starts at line " + std::to_string(*line) + ", '---')";
  return out + "; vtr reads one";
}

/// `line` is the marker `marker` ("---" or "..."): at column 0, then a space or the end.
bool isMarker(std::string_view line, std::string_view marker) {
  return line.starts_with(marker) &&
         (line.size() == 3 || std::isspace(static_cast<unsigned char>(line[3])));
}

/// A line that is blank or only a comment.
bool isBlank(std::string_view line) {
  const std::size_t first = line.find_first_not_of(" \t\r");
  return first == std::string_view::npos || line[first] == '#';
}

struct DocumentCount {
  std::size_t documents = 0;
  std::optional<int> second_line;  ///< 1-based
};

/// Counts documents from the lines: a "---" at column 0 starts one (in YAML it also ends a
/// block scalar, and quoted scalars may not hold it), text after "..." starts another. Read
/// from the text because yaml-cpp's LoadAll never returns on some malformed input (", A"),
/// which Load refuses or reads as one document.
DocumentCount countDocuments(std::string_view text) {
  DocumentCount count;
  bool in_document = false;  // after a "---" or content, before a "..."
  int line_number = 0;
  const auto startDocument = [&] {
    ++count.documents;
    if (count.documents == 2) count.second_line = line_number;
    in_document = true;
  };
  for (std::size_t at = 0; at < text.size();) {
    std::size_t end = text.find('\n', at);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(at, end - at);
    at = end + 1;
    ++line_number;
    if (isMarker(line, "---")) {
      startDocument();
    } else if (isMarker(line, "...")) {
      in_document = false;
    } else if (!in_document && !isBlank(line) && !line.starts_with('%')) {
      startDocument();
    }
  }
  return count;
}

}  // namespace

ExtraYamlDocument::ExtraYamlDocument(std::size_t documents, std::optional<int> line)
    : std::runtime_error(describe(documents, line)), documents_(documents), line_(line) {}

YAML::Node loadOneYamlDocument(const std::string& text) {
  const DocumentCount count = countDocuments(text);
  if (count.documents > 1) throw ExtraYamlDocument(count.documents, count.second_line);
  return YAML::Load(text);
}

}  // namespace vtr
