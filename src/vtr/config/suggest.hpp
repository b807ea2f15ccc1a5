#pragma once
// "Did you mean": the known name closest to a misspelt one (Levenshtein distance, case
// ignored), if it is close enough to be a typo or an abbreviation.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace vtr::config {

/// Edits (insert, delete, substitute one character) from a to b, case ignored.
std::size_t editDistance(std::string_view a, std::string_view b);

/// The closest of `names` to `word` when at most max(1, |word| / 3) edits away or when
/// `word` (3+ characters) begins it.
std::optional<std::string> closestName(std::string_view word,
                                       const std::vector<std::string>& names);

}  // namespace vtr::config
