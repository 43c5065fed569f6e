#include "dermis/scene/Suggest.h"

#include <algorithm>
#include <cctype>

namespace dermis {

size_t editDistance(std::string_view a, std::string_view b) {
    // Three rolling rows of the dynamic programme: d[i][j] needs rows i-1 and i-2 (swaps).
    const size_t n = b.size();
    std::vector<size_t> prev2(n + 1), prev(n + 1), cur(n + 1);
    for (size_t j = 0; j <= n; ++j) prev[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
        cur[0] = i;
        for (size_t j = 1; j <= n; ++j) {
            const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                cur[j] = std::min(cur[j], prev2[j - 2] + 1);
        }
        std::swap(prev2, prev);
        std::swap(prev, cur);
    }
    return prev[n];
}

static std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string closestMatch(std::string_view typed, const std::vector<std::string>& candidates) {
    // Long inputs are not typos of short keys; skip the quadratic work.
    if (typed.empty() || typed.size() > 64) return {};
    const std::string t = lower(typed);
    const size_t maxDistance = t.size() <= 4 ? 1 : t.size() <= 8 ? 2 : 3;
    size_t best = maxDistance + 1;
    std::string bestName;
    for (const auto& c : candidates) {
        const size_t d = editDistance(t, lower(c));
        // A distance as large as the word itself is a replacement, not a typo ("x" → "r").
        if (d < best && d < t.size()) {
            best = d;
            bestName = c;
        }
    }
    if (!bestName.empty() || t.size() < 3) return bestName;
    for (const auto& c : candidates) {
        const std::string lc = lower(c);
        if (lc.size() > t.size() && lc.compare(0, t.size(), t) == 0 &&
            (bestName.empty() || c.size() < bestName.size()))
            bestName = c;
    }
    return bestName;
}

}  // namespace dermis
