#include "vtr/calibration/side_names.hpp"

#include <algorithm>
#include <cctype>
#include <vector>

#include "vtr/calibration/calibration_error.hpp"

namespace vtr::calibration {
namespace {

struct Word {
  std::size_t at = 0;
  Side side = Side::kLeft;
  std::size_t size() const { return side == Side::kLeft ? 4 : 5; }
};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool isLower(char c) { return std::islower(static_cast<unsigned char>(c)) != 0; }
bool isAlpha(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }
bool isSeparator(char c) { return c == '_' || c == '-' || c == '.' || c == ' '; }

/// A word starts a name, follows a non-letter, or is capitalized after a lower-case letter.
bool startsAWord(const std::string& name, std::size_t at) {
  if (at == 0 || !isAlpha(name[at - 1])) return true;
  return isLower(name[at - 1]) && !isLower(name[at]);
}

std::vector<Word> sideWords(const std::string& stem) {
  const std::string low = lower(stem);
  std::vector<Word> words;
  for (const auto& [text, side] : {std::pair{"left", Side::kLeft}, {"right", Side::kRight}}) {
    for (auto at = low.find(text); at != std::string::npos; at = low.find(text, at + 1)) {
      if (startsAWord(stem, at)) words.push_back({at, side});
    }
  }
  return words;
}

/// The stem without the word and the separators that joined it to the rest.
std::string pairName(const std::string& stem, const Word& w) {
  std::size_t begin = w.at, end = w.at + w.size();
  if (begin == 0) {
    while (end < stem.size() && isSeparator(stem[end])) ++end;
  } else if (end == stem.size()) {
    while (begin > 0 && isSeparator(stem[begin - 1])) --begin;
  } else {
    while (end < stem.size() && isSeparator(stem[end]) && begin > 0 && isSeparator(stem[begin - 1]))
      ++end;
  }
  return stem.substr(0, begin) + stem.substr(end);
}

/// "right" written the way the file wrote "left" (Left -> Right, LEFT -> RIGHT), or back.
std::string otherWord(const std::string& written, Side side) {
  std::string other = side == Side::kLeft ? "right" : "left";
  auto upper = [](char c) {
    return static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  };
  if (std::none_of(written.begin(), written.end(), isLower)) {
    std::transform(other.begin(), other.end(), other.begin(), upper);
  } else if (!isLower(written[0])) {
    other[0] = upper(other[0]);
  }
  return other;
}

}  // namespace

std::optional<SideName> sideOfFileName(const std::string& filename) {
  const auto dot = filename.rfind('.');
  const std::string stem =
      dot == std::string::npos || dot == 0 ? filename : filename.substr(0, dot);
  const std::vector<Word> words = sideWords(stem);
  if (words.empty()) return std::nullopt;
  if (words.size() > 1) {
    throw CalibrationError(filename +
                           ": the name says left or right more than once, so it is not clear "
                           "which camera took it; rename it (e.g. left01.png / right01.png)");
  }
  const Word& w = words.front();
  SideName out;
  out.side = w.side;
  out.key = lower(filename.substr(0, w.at)) + "*" + lower(filename.substr(w.at + w.size()));
  out.name = pairName(stem, w);
  if (out.name.empty()) out.name = out.key;
  out.partner = filename.substr(0, w.at) + otherWord(filename.substr(w.at, w.size()), w.side) +
                filename.substr(w.at + w.size());
  return out;
}

}  // namespace vtr::calibration
