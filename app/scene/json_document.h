// A scene file's text as a JSON document, before any field is read: built in time linear in the
// text, with keys in file order; a repeated key and a NUL byte are refused, which nlohmann's own
// parser would let through (merging the key, or ending the text at the NUL).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace hart {

// User text (keys, names) quoted back in error messages is cut to this many characters.
inline constexpr std::size_t kMaxEchoedJsonChars = 40;

// Throws SceneError (scene/scene_json.h) as one line starting "sourceName: ": "byte offset N: NUL
// byte ...", "PATH.key: field given twice", or "not valid JSON: " and the parser's own words.
nlohmann::ordered_json parseJsonDocument(std::string_view jsonText, const std::string& sourceName);

} // namespace hart
