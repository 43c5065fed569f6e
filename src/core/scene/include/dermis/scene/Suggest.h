#pragma once
// "Did you mean …?" for unknown keys and values in scene files and on the command line.
#include <string>
#include <string_view>
#include <vector>

namespace dermis {

// Optimal-string-alignment distance (restricted Damerau–Levenshtein): insertions,
// deletions, substitutions and swaps of two adjacent characters each cost 1, so
// "albdeo" → "albedo" is 1.
size_t editDistance(std::string_view a, std::string_view b);

// The candidate `typed` most likely meant, or "" when none is close. Case-insensitive.
// Close means an edit distance of at most 1 for words up to 4 characters, 2 up to 8, 3
// beyond; failing that, a candidate that `typed` (3+ characters) is a prefix of, e.g.
// "fov" → "fov_y_deg". Ties go to the earlier candidate.
std::string closestMatch(std::string_view typed, const std::vector<std::string>& candidates);

}  // namespace dermis
