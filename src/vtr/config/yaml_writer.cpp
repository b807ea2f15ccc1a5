#include "vtr/config/yaml_writer.hpp"

#include <yaml-cpp/yaml.h>

namespace vtr::config {

std::string YamlWriter::quotedString(const std::string& value) {
  YAML::Emitter emitter;
  emitter << YAML::DoubleQuoted << value;
  return emitter.c_str();
}

void YamlWriter::entry(std::string_view key, const std::string& value, const std::string& comment) {
  const std::string indent(static_cast<std::size_t>(2 * depth_), ' ');
  const bool top_section = depth_ == 0 && value.empty();
  if (top_section && out_.tellp() > 0) out_ << "\n";
  if (comments_ && !comment.empty()) out_ << indent << "# " << comment << "\n";
  out_ << indent << key << ":" << (value.empty() ? "" : " " + value) << "\n";
}

}  // namespace vtr::config
