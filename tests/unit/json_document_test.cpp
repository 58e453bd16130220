// The scene document parse: its fast path builds exactly the document nlohmann's parser builds,
// refusals keep nlohmann's words, and a streamed array reaches its taker element by element.
#include "scene/json_document.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "scene/scene_json.h"
#include "util/message_text.h"

namespace hart {
namespace {

using Json = nlohmann::ordered_json;

// Equal values of equal kinds (nlohmann's == takes 1, 1u and 1.0 for equal), keys in equal order.
::testing::AssertionResult sameDocument(const Json& actual, const Json& expected, const std::string& where = "top level") {
    if (actual.type() != expected.type()) {
        return ::testing::AssertionFailure() << where << ": " << actual.type_name() << " " << actual.dump() << " vs "
                                             << expected.type_name() << " " << expected.dump();
    }
    if (actual.is_object()) {
        if (actual.size() != expected.size()) return ::testing::AssertionFailure() << where << ": sizes differ";
        auto a = actual.items().begin();
        for (const auto& [key, value] : expected.items()) {
            if (a.key() != key) return ::testing::AssertionFailure() << where << ": key " << a.key() << " vs " << key;
            if (auto r = sameDocument(a.value(), value, where + "." + key); !r) return r;
            ++a;
        }
        return ::testing::AssertionSuccess();
    }
    if (actual.is_array()) {
        if (actual.size() != expected.size()) return ::testing::AssertionFailure() << where << ": sizes differ";
        for (std::size_t i = 0; i < actual.size(); ++i) {
            if (auto r = sameDocument(actual[i], expected[i], where + "[" + std::to_string(i) + "]"); !r) return r;
        }
        return ::testing::AssertionSuccess();
    }
    if (actual.is_number_float() && std::signbit(actual.get<double>()) != std::signbit(expected.get<double>())) {
        return ::testing::AssertionFailure() << where << ": signs differ";
    }
    if (actual != expected) return ::testing::AssertionFailure() << where << ": " << actual.dump() << " vs " << expected.dump();
    return ::testing::AssertionSuccess();
}

void expectParsedAsNlohmannParses(const std::string& text) {
    EXPECT_TRUE(sameDocument(parseJsonDocument(text, "t.json"), Json::parse(text))) << text;
}

TEST(JsonDocument, NumbersAreTypedAndRoundedAsNlohmannDoes) {
    for (const char* number : {"0", "-0", "7", "-7", "0.0", "-0.0", "1.5", "-1.5e-3", "1E5", "1e+5", "2.5E-2", "0.1", "3.4028235e38",
                               "18446744073709551615", "18446744073709551616", "9223372036854775807", "-9223372036854775808",
                               "-9223372036854775809", "123456789012345678901234567890", "1e-400", "4.9e-324", "2.2250738585072014e-308",
                               "1.7976931348623157e308", "0.30000000000000004", "1234567.8901234567"}) {
        expectParsedAsNlohmannParses(std::string("[") + number + "]");
        expectParsedAsNlohmannParses(number);
    }
}

TEST(JsonDocument, StringsWhitespaceAndNestingAreReadAsNlohmannReads) {
    for (const std::string& text : std::vector<std::string>{
             R"({"a": "plain", "b": "", "c": "esc\"aped\n", "d": "\u00e9\ud83d\ude00", "e": "é"})",
             "\xEF\xBB\xBF{\"bom\": true}", " \t\r\n[true , false,null ]\n", "{}", "[]", "[[], {}, [[]], {\"x\": {}}]",
             std::string(200, '[') + std::string(200, ']'), std::string(400, '[') + std::string(400, ']')}) {
        expectParsedAsNlohmannParses(text);
    }
}

// Documents of every kind of value, written compact and indented: the two parsers agree.
TEST(JsonDocument, RandomDocumentsAreReadAsNlohmannReads) {
    std::mt19937_64 random(7);
    const auto value = [&](auto&& self, int depth) -> Json {
        switch (random() % (depth > 4 ? 5 : 7)) {
        case 0: return nullptr;
        case 1: return random() % 2 == 0;
        case 2: return static_cast<std::int64_t>(random()) >> (random() % 64);
        case 3: return std::ldexp(static_cast<double>(random()) / 1e19, static_cast<int>(random() % 200) - 100) * (random() % 2 ? 1 : -1);
        case 4: {
            std::string text;
            for (std::uint64_t n = random() % 12; n > 0; --n) text += static_cast<char>(random() % 2 ? 'a' + random() % 26 : random() % 127 + 1);
            return text;
        }
        case 5: {
            Json array = Json::array();
            for (std::uint64_t n = random() % 6; n > 0; --n) array.push_back(self(self, depth + 1));
            return array;
        }
        default: {
            Json object = Json::object();
            for (std::uint64_t n = random() % 6; n > 0; --n) object["k" + std::to_string(object.size())] = self(self, depth + 1);
            return object;
        }
        }
    };
    for (int i = 0; i < 300; ++i) {
        const Json document = value(value, 0);
        expectParsedAsNlohmannParses(document.dump());
        expectParsedAsNlohmannParses(document.dump(2));
    }
}

std::string refusal(const std::string& text) {
    try {
        parseJsonDocument(text, "t.json");
    } catch (const SceneError& error) {
        return error.what();
    }
    return "accepted";
}

// What nlohmann's parser says of text, as parseJsonDocument quotes it (on one line, bytes that
// are not printable ASCII escaped, at most 200 characters of the parser's words).
std::string nlohmannRefusal(const std::string& text) {
    try {
        const Json parsed = Json::parse(text);
        return "accepted: " + parsed.dump();
    } catch (const Json::exception& error) {
        const std::string message = error.what();
        return oneLine("t.json: not valid JSON: " + truncated(message.substr(message.find("] ") + 2), 200));
    }
    return "accepted";
}

TEST(JsonDocument, RefusalsKeepNlohmannsWords) {
    for (const char* text : {"", "  ", "[1,]", "{\"a\" 1}", "{\"a\": 1,}", "01", "1.", "-", "-a", "1e", "1e+", "tru", "nul", "\"abc",
                             "[1] x", "[1", "{\"a\": [1, 2}", "1e400", "[-1e400]", "\"tab\there\"", "\"\\x\"", "\"\\ud800\"",
                             "{\"\xC3\x28\": 1}", "[\xFF]", "{1: 2}", "[1 2]"}) {
        EXPECT_EQ(refusal(text), nlohmannRefusal(text)) << text;
    }
}

// Collects what it is handed, forgetting it when the array begins again.
class Collected : public StreamedArray {
public:
    using StreamedArray::StreamedArray;
    void begin() override {
        ++begins;
        elements = Json::array();
    }
    void element(Json&& value) override { elements.push_back(std::move(value)); }
    int begins = 0;
    Json elements = Json::array();
};

TEST(JsonDocument, TopLevelArrayIsHandedOverElementByElement) {
    Collected taken("a");
    const std::string text = R"({"a": [1, {"x": [2, {"a": [9]}]}, [3, [4]], "s"], "b": {"a": [5]}, "c": [6]})";
    const Json document = parseJsonDocument(text, "t.json", &taken);
    EXPECT_EQ(taken.begins, 1);
    EXPECT_TRUE(sameDocument(taken.elements, Json::parse(R"([1, {"x": [2, {"a": [9]}]}, [3, [4]], "s"])")));
    EXPECT_TRUE(sameDocument(document, Json::parse(R"({"a": [], "b": {"a": [5]}, "c": [6]})")));
}

TEST(JsonDocument, StreamedKeyHoldingNoArrayStaysInTheDocument) {
    Collected taken("a");
    const Json document = parseJsonDocument(R"({"a": {"a": [1]}, "b": [2]})", "t.json", &taken);
    EXPECT_EQ(taken.begins, 0);
    EXPECT_TRUE(sameDocument(document, Json::parse(R"({"a": {"a": [1]}, "b": [2]})")));
    EXPECT_EQ(parseJsonDocument(R"([{"a": [1]}])", "t.json", &taken).dump(), R"([{"a":[1]}])");
    EXPECT_EQ(taken.begins, 0);
}

// An escape after the array sends the text to nlohmann's parser, which hands the array over anew.
TEST(JsonDocument, ArrayBeginsAgainWhenTheFullParserReadsTheText) {
    Collected taken("a");
    const Json document = parseJsonDocument(R"({"a": [1, 2], "b": "\u00e9"})", "t.json", &taken);
    EXPECT_EQ(taken.begins, 2);
    EXPECT_TRUE(sameDocument(taken.elements, Json::parse("[1, 2]")));
    EXPECT_EQ(document["b"], "\u00e9");
}

TEST(JsonDocument, RepeatedKeyInAStreamedElementNamesItsIndex) {
    Collected taken("a");
    EXPECT_THROW(
        {
            try {
                parseJsonDocument(R"({"a": [{}, [], {"k": 1, "k": 2}]})", "t.json", &taken);
            } catch (const SceneError& error) {
                EXPECT_STREQ(error.what(), "t.json: a[2].k: field given twice");
                throw;
            }
        },
        SceneError);
}

} // namespace
} // namespace hart
