// "did you mean ...?" for misspelt names in files: joint names, field names.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sg {

// Levenshtein distance: single-character insertions, deletions and substitutions.
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to name by edit distance (the first in candidates on a tie), if it is
// plausibly a typo: at most 3 edits, and fewer than half the length of the name. Candidates
// equal to name are not suggestions.
std::optional<std::string> closest_name(std::string_view name,
                                        const std::vector<std::string>& candidates);

// " (did you mean \"x\"?)" or "", ready to append to a message.
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace sg
