#include "scene/json_document.h"

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "scene/json_fast_sax.h"
#include "scene/scene_json.h"
#include "util/message_text.h"

namespace hart {
namespace {

using Json = nlohmann::ordered_json;

constexpr std::size_t kMaxParserMessageChars = 200; // nlohmann quotes the offending token

// Builds the document as nlohmann's own DOM parser would, but appends each key without that
// parser's search of the keys so far (ordered_json's map is a vector): the search made an object
// of n keys cost n^2/2 comparisons, minutes for a million keys. It also merged a repeated key
// into the first silently; here each object is checked once, when it closes, and a repeat is
// refused. Keys are stored and iterated in file order, as ordered_json's are.
class DocumentBuilder {
public:
    using number_integer_t = Json::number_integer_t;
    using number_unsigned_t = Json::number_unsigned_t;
    using number_float_t = Json::number_float_t;
    using string_t = Json::string_t;
    using binary_t = Json::binary_t;
    using Members = Json::object_t::Container; // an object's keys and values, as a vector, in file order

    DocumentBuilder(const std::string& sourceName, StreamedArray* streamed) : source_(sourceName), streamed_(streamed) {}

    Json& document() { return document_; }

    bool null() { return place(nullptr); }
    bool boolean(bool value) { return place(value); }
    bool number_integer(number_integer_t value) { return place(value); }
    bool number_unsigned(number_unsigned_t value) { return place(value); }
    bool number_float(number_float_t value, const string_t&) { return place(value); }
    bool string(string_t& value) { return place(std::move(value)); }
    bool binary(binary_t& value) { return place(Json::binary(std::move(value))); } // not in JSON text
    bool start_object(std::size_t) {
        Json object = Json::object();
        static_cast<Members&>(object.get_ref<Json::object_t&>()).reserve(kReservedMembers);
        return open(std::move(object));
    }
    bool start_array(std::size_t) {
        // The value of the top-level object's latest key: is that key the streamed one?
        const bool streams = streamed_ != nullptr && open_.size() == 1 && open_.back()->is_object() &&
                             open_.back()->get_ref<const Json::object_t&>().back().first == streamed_->key();
        Json array = Json::array();
        array.get_ref<Json::array_t&>().reserve(kReservedElements);
        open(std::move(array));
        if (streams) {
            streaming_ = open_.back();
            handed_ = 0;
            streamed_->begin();
        }
        return true;
    }
    bool end_array() {
        if (open_.back() == streaming_) streaming_ = nullptr;
        return close();
    }

    bool key(string_t& name) {
        Json::object_t& object = open_.back()->get_ref<Json::object_t&>();
        static_cast<Members&>(object).emplace_back(std::move(name), nullptr); // no search: see above
        slot_ = &object.back().second;
        return true;
    }

    bool end_object() {
        const Members& object = open_.back()->get_ref<const Json::object_t&>();
        if (const std::optional<std::size_t> repeat = firstRepeatedKey(object)) {
            const std::string& name = object[*repeat].first;
            const std::string where = pathOfOpenValue();
            throw SceneError(oneLine(source_ + ": " + (where.empty() ? "" : where + ".") + truncated(name, kMaxEchoedJsonChars) +
                                     ": field given twice"));
        }
        return close();
    }

    // The parser's own error (syntax, or out_of_range for 1e400), reported as it words it.
    bool parse_error(std::size_t, const std::string&, const Json::exception& error) { throw error; }

private:
    // Room made in each new object and array up front: a scene object has up to 9 keys, its
    // vectors 3 or 4 numbers, and growing them one at a time from empty cost more than the lexing.
    static constexpr std::size_t kReservedMembers = 9;
    static constexpr std::size_t kReservedElements = 4;

    // Objects at most this big are checked pairwise: scene objects have a few keys, millions of times.
    static constexpr std::size_t kPairwiseKeyCheckLimit = 16;

    std::string source_;
    StreamedArray* streamed_;
    Json document_;
    std::vector<Json*> open_;        // the arrays and objects being filled, outermost first
    Json* slot_ = nullptr;           // the value of the innermost object's latest key
    Json* streaming_ = nullptr;      // the open array whose elements go to streamed_
    std::size_t handed_ = 0;         // elements of it handed over so far

    // Stores value where the parser is: the document, the next array element, or the latest key's
    // value. Pointers on open_ stay valid: only the innermost container grows.
    Json* put(Json&& value) {
        if (open_.empty()) {
            document_ = std::move(value);
            return &document_;
        }
        Json& container = *open_.back();
        if (container.is_array()) {
            container.get_ref<Json::array_t&>().push_back(std::move(value));
            return &container.get_ref<Json::array_t&>().back();
        }
        *slot_ = std::move(value);
        return slot_;
    }

    bool place(Json&& value) {
        put(std::move(value));
        handOverCompleteElement();
        return true;
    }

    bool open(Json&& container) {
        open_.push_back(put(std::move(container)));
        return true;
    }

    bool close() {
        open_.pop_back();
        handOverCompleteElement();
        return true;
    }

    // After a value completes: where it is an element of the streamed array, it goes to streamed_.
    void handOverCompleteElement() {
        if (open_.empty() || open_.back() != streaming_) return;
        Json::array_t& elements = streaming_->get_ref<Json::array_t&>();
        streamed_->element(std::move(elements.back()));
        elements.pop_back();
        ++handed_;
    }

    // Index of the first key (in file order) that repeats an earlier key of the object.
    static std::optional<std::size_t> firstRepeatedKey(const Members& object) {
        if (object.size() <= kPairwiseKeyCheckLimit) {
            for (std::size_t j = 1; j < object.size(); ++j) {
                for (std::size_t i = 0; i < j; ++i) {
                    if (object[i].first == object[j].first) return j;
                }
            }
            return std::nullopt;
        }
        // Sorted by key, then position: each repeat directly follows an equal key.
        std::optional<std::size_t> first;
        std::vector<std::size_t> order(object.size());
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
            const int byKey = object[a].first.compare(object[b].first);
            return byKey != 0 ? byKey < 0 : a < b;
        });
        for (std::size_t i = 1; i < order.size(); ++i) {
            if (object[order[i]].first == object[order[i - 1]].first && (!first || order[i] < *first)) first = order[i];
        }
        return first;
    }

    // "objects[3]" for the innermost open container: each open container is the last element or
    // the latest key's value of the one around it. Spelt as JsonPath spells it.
    std::string pathOfOpenValue() const {
        std::string path;
        for (std::size_t depth = 0; depth + 1 < open_.size(); ++depth) {
            const Json& container = *open_[depth];
            if (container.is_array()) {
                const std::size_t before = &container == streaming_ ? handed_ : 0; // elements no longer held
                path += "[" + std::to_string(before + container.size() - 1) + "]";
            } else {
                const std::string& name = container.get_ref<const Json::object_t&>().back().first;
                path += (path.empty() ? "" : ".") + truncated(name, kMaxEchoedJsonChars);
            }
        }
        return path;
    }
};

// The first NUL byte, which nlohmann's parser takes for the end of the input: what follows it
// would be ignored, and one inside a value reads as "unexpected end of input".
void refuseNulBytes(std::string_view jsonText, const std::string& sourceName) {
    const std::size_t at = jsonText.find('\0');
    if (at != std::string_view::npos) {
        throw SceneError(oneLine(sourceName + ": byte offset " + std::to_string(at) + ": NUL byte (expected JSON text)"));
    }
}

// The parser's message without its "[json.exception...] " tag, on one line and bounded.
std::string parserMessage(const nlohmann::json::exception& error) {
    std::string_view message = error.what();
    if (const auto tagEnd = message.find("] "); message.starts_with("[json.exception.") && tagEnd != std::string_view::npos) {
        message.remove_prefix(tagEnd + 2);
    }
    return truncated(message, kMaxParserMessageChars);
}

} // namespace

Json parseJsonDocument(std::string_view jsonText, const std::string& sourceName, StreamedArray* streamed) {
    refuseNulBytes(jsonText, sourceName);
    {
        DocumentBuilder builder(sourceName, streamed);
        if (fastJsonSax(jsonText, builder)) return std::move(builder.document());
    } // declined: nlohmann's parser reads the text again (the streamed array begins again), and
      // words any refusal its own way
    DocumentBuilder builder(sourceName, streamed);
    try {
        Json::sax_parse(jsonText, &builder);
    } catch (const nlohmann::json::exception& error) { // parse_error, and out_of_range for 1e400
        throw SceneError(oneLine(sourceName + ": not valid JSON: " + parserMessage(error)));
    }
    return std::move(builder.document());
}

} // namespace hart
