#include "vtr/config/suggest.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace vtr::config {

std::size_t editDistance(std::string_view a, std::string_view b) {
  const auto same = [](char x, char y) {
    return std::tolower(static_cast<unsigned char>(x)) ==
           std::tolower(static_cast<unsigned char>(y));
  };
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];  // distance(a[0, i-1), b[0, j-1))
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] =
          std::min({row[j] + 1, row[j - 1] + 1, diagonal + (same(a[i - 1], b[j - 1]) ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

std::optional<std::string> closestName(std::string_view word,
                                       const std::vector<std::string>& names) {
  // Names are short: a long word is no typo of one, and its edit distance would cost
  // word length x name length.
  constexpr std::size_t kLongestWord = 64;
  if (word.size() > kLongestWord) return std::nullopt;
  const std::size_t limit = std::max<std::size_t>(1, word.size() / 3);
  std::optional<std::string> best;
  std::size_t best_distance = limit + 1;
  for (const std::string& name : names) {
    // A word of 3+ characters that begins a name is an abbreviation of it ("newest").
    const bool prefix = word.size() >= 3 && name.size() > word.size() &&
                        editDistance(word, std::string_view(name).substr(0, word.size())) == 0;
    const std::size_t d =
        prefix ? std::min(editDistance(word, name), limit) : editDistance(word, name);
    if (d < best_distance) {
      best_distance = d;
      best = name;
    }
  }
  return best;
}

}  // namespace vtr::config
