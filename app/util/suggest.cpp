#include "util/suggest.h"

#include <algorithm>
#include <vector>

namespace hart {

std::size_t editDistance(std::string_view a, std::string_view b) {
    // Three rows of the dynamic programme: the one before last is needed for swaps.
    std::vector<std::size_t> before(b.size() + 1), last(b.size() + 1), row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) last[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substitution = last[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
            row[j] = std::min({last[j] + 1, row[j - 1] + 1, substitution});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) row[j] = std::min(row[j], before[j - 2] + 1);
        }
        std::swap(before, last);
        std::swap(last, row);
    }
    return last[b.size()];
}

std::string closestName(std::string_view word, std::span<const std::string> candidates) {
    if (word.empty()) return {};
    const std::size_t allowed = std::clamp<std::size_t>(word.size() / 4, 1, 3);
    std::string best;
    std::size_t bestDistance = allowed + 1;
    bool tie = false;
    for (const std::string& candidate : candidates) {
        const std::size_t d = editDistance(word, candidate);
        if (d < bestDistance) {
            best = candidate;
            bestDistance = d;
            tie = false;
        } else if (d == bestDistance && candidate != best) {
            tie = true;
        }
    }
    if (!best.empty() && !tie) return best;
    // A unique prefix: the start of a long name, typed short (two letters or one are no word).
    if (word.size() < 3) return {};
    std::string prefixed;
    for (const std::string& candidate : candidates) {
        if (candidate.size() > word.size() && candidate.compare(0, word.size(), word) == 0) {
            if (!prefixed.empty() && prefixed != candidate) return {};
            prefixed = candidate;
        }
    }
    return prefixed;
}

std::string didYouMean(std::string_view word, std::span<const std::string> candidates) {
    const std::string name = closestName(word, candidates);
    return name.empty() ? std::string() : " (did you mean " + name + "?)";
}

} // namespace hart
