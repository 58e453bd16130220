// A scene file's text as a JSON document, before any field is read: built in time linear in the
// text, with keys in file order; a repeated key and a NUL byte are refused, which nlohmann's own
// parser would let through (merging the key, or ending the text at the NUL).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

#include <nlohmann/json.hpp>

namespace hart {

// User text (keys, names) quoted back in error messages is cut to this many characters.
inline constexpr std::size_t kMaxEchoedJsonChars = 40;

// Takes the elements of the array under one key of the top-level object as the parse completes
// each, so that a scene's million objects are never all held as JSON values at once (building,
// then freeing, that document took most of the time of loading a large scene).
class StreamedArray {
public:
    explicit StreamedArray(std::string key) : key_(std::move(key)) {}
    virtual ~StreamedArray() = default;
    const std::string& key() const { return key_; }
    // The array opens: forget any elements taken so far (a parse may start over).
    virtual void begin() = 0;
    // Its next element, complete; the document keeps an empty array in its place.
    virtual void element(nlohmann::ordered_json&& value) = 0;

private:
    std::string key_;
};

// Throws SceneError (scene/scene_json.h) as one line starting "sourceName: ": "byte offset N: NUL
// byte ...", "PATH.key: field given twice", or "not valid JSON: " and the parser's own words.
// With streamed, an array under streamed->key() at the top level goes to it element by element;
// a value of any other kind there stays in the document.
nlohmann::ordered_json parseJsonDocument(std::string_view jsonText, const std::string& sourceName, StreamedArray* streamed = nullptr);

} // namespace hart
