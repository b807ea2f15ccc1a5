#include "vtr/observers/resident_memory.hpp"

#include <fstream>
#include <sstream>

namespace vtr::observers {

std::optional<double> statusFieldMb(const std::string& status_text, const std::string& key) {
  std::istringstream in(status_text);
  std::string line;
  const std::string prefix = key + ":";
  while (std::getline(in, line)) {
    if (line.rfind(prefix, 0) != 0) continue;
    std::istringstream fields(line.substr(prefix.size()));
    double kb = 0.0;
    std::string unit;
    if (!(fields >> kb >> unit) || unit != "kB") return std::nullopt;
    return kb * 1024.0 / 1e6;
  }
  return std::nullopt;
}

std::optional<double> residentMb() {
  std::ifstream in("/proc/self/status");
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return statusFieldMb(text.str(), "VmRSS");
}

}  // namespace vtr::observers
