#pragma once
// Every YAML file vtr reads (config, rig, world, calibration) is one document. yaml-cpp's
// Load silently keeps the first of several ('---' starts another), so a file whose second
// half was meant to count would be half read: loadOneYamlDocument refuses it instead.
#include <yaml-cpp/yaml.h>

#include <optional>
#include <stdexcept>
#include <string>

namespace vtr {

/// A YAML text with more than one document. what() is the problem, e.g.
/// "holds 2 YAML documents (the second starts at line 4, '---'); vtr reads one".
class ExtraYamlDocument : public std::runtime_error {
 public:
  ExtraYamlDocument(std::size_t documents, std::optional<int> line);
  std::size_t documents() const { return documents_; }
  std::optional<int> line() const { return line_; }  ///< 1-based, of the second document

 private:
  std::size_t documents_;
  std::optional<int> line_;
};

/// The one document of `text`: a null node for an empty text. Throws YAML::Exception for
/// text that is not YAML and ExtraYamlDocument for a second document, even an empty one.
YAML::Node loadOneYamlDocument(const std::string& text);

}  // namespace vtr
