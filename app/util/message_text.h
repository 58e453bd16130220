// Error text that stays one readable line, whatever the user's input holds: every executable
// prints its failures through printableMessage, and the scene reader quotes user text with these.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace hart {

// Writes control characters (C0, DEL and C1) and bytes that are not UTF-8 as \xNN, so that a
// message stays one line of text (a flag value or a file may hold a newline or an escape
// sequence; nlohmann's parser quotes the offending bytes of a malformed file raw).
std::string oneLine(std::string_view text);

// Shortens text to at most maxChars bytes, then "...", without splitting a UTF-8 sequence.
std::string truncated(std::string_view text, std::size_t maxChars);

// A failure as printed: one line, and at most about kMaxMessageChars, its middle left out (a
// scene's 10 000-character name or a list of 200 000 cameras must not fill the terminal; the
// start says what failed, the end what was expected).
inline constexpr std::size_t kMaxMessageChars = 1000;
std::string printableMessage(std::string_view text);

// "a, b or c" (lastJoin ", ": "a, b, c"): the choices a message lists.
std::string wordList(const std::vector<std::string>& words, std::string_view lastJoin = " or ");

} // namespace hart
