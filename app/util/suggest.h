// "Did you mean ...?" for a word the user mistyped: a flag, a command, a scene field, an option
// value or a camera name. One rule everywhere, so every executable suggests alike.
#pragma once

#include <span>
#include <string>
#include <string_view>

namespace hart {

// The number of single-character insertions, deletions, substitutions and swaps of neighbours
// that turn a into b (optimal string alignment distance).
std::size_t editDistance(std::string_view a, std::string_view b);

// The candidate closest to word, if it is close enough to be a typo of it: at most one edit in
// four characters (at least one, at most three), or word, of three characters or more, a prefix
// of exactly one candidate ("--shad" for "--shading"). Empty when none is, or when two are
// equally close.
std::string closestName(std::string_view word, std::span<const std::string> candidates);

// " (did you mean X?)" for closestName's answer, or "" when there is none: for appending to a
// message that already says what was wrong.
std::string didYouMean(std::string_view word, std::span<const std::string> candidates);

} // namespace hart
