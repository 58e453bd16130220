// A JSON reader for the common case of a large scene file, about ten times faster than nlohmann's
// lexer (which reads a character at a time through an input adapter and parses each number with
// strtod from a copied token): it feeds the same SAX events to the same handler, so the document
// it builds is the one nlohmann's parser would build. It covers plain JSON only: ASCII strings
// without escapes, nesting to kFastJsonMaxDepth, numbers std::from_chars reads exactly. On
// anything else, or on any error, it declines, and the caller parses the text again with
// nlohmann's parser, which accepts or refuses it and words the refusal as it always has. One
// difference a handler sees: number_float gets an empty string for the number's text.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <system_error>

namespace hart {

inline constexpr std::size_t kFastJsonMaxDepth = 256; // deeper documents take the full parser

namespace fast_json_detail {

inline bool isJsonSpace(char c) { return c == ' ' || c == '\n' || c == '\r' || c == '\t'; }
inline bool isDigit(char c) { return c >= '0' && c <= '9'; }

template <class Handler>
class FastJsonSax {
public:
    FastJsonSax(std::string_view text, Handler& handler) : at_(text.data()), end_(text.data() + text.size()), handler_(handler) {}

    // True: the whole text was one JSON value and every event went to the handler. False: the
    // fast path declined somewhere; the handler may hold part of a document, to be discarded.
    bool run() {
        if (!value(0)) return false;
        skipSpace();
        return at_ == end_;
    }

private:
    const char* at_;
    const char* end_;
    Handler& handler_;
    std::string scratch_; // a string's characters, moved into the handler

    void skipSpace() {
        while (at_ != end_ && isJsonSpace(*at_)) ++at_;
    }

    bool literal(std::string_view word) {
        if (static_cast<std::size_t>(end_ - at_) < word.size() || std::string_view(at_, word.size()) != word) return false;
        at_ += word.size();
        return true;
    }

    bool value(std::size_t depth) {
        skipSpace();
        if (at_ == end_) return false;
        switch (*at_) {
        case '{': return object(depth + 1);
        case '[': return array(depth + 1);
        case '"': return string() && handler_.string(scratch_);
        case 't': return literal("true") && handler_.boolean(true);
        case 'f': return literal("false") && handler_.boolean(false);
        case 'n': return literal("null") && handler_.null();
        default: return number();
        }
    }

    // Skips whitespace, then takes c if it comes next.
    bool consume(char c) {
        skipSpace();
        if (at_ == end_ || *at_ != c) return false;
        ++at_;
        return true;
    }

    bool object(std::size_t depth) {
        if (depth > kFastJsonMaxDepth) return false;
        ++at_; // '{'
        if (!handler_.start_object(static_cast<std::size_t>(-1))) return false;
        if (consume('}')) return handler_.end_object();
        do {
            skipSpace();
            if (at_ == end_ || *at_ != '"' || !string() || !handler_.key(scratch_) || !consume(':') || !value(depth)) return false;
        } while (consume(','));
        return consume('}') && handler_.end_object();
    }

    bool array(std::size_t depth) {
        if (depth > kFastJsonMaxDepth) return false;
        ++at_; // '['
        if (!handler_.start_array(static_cast<std::size_t>(-1))) return false;
        if (consume(']')) return handler_.end_array();
        do {
            if (!value(depth)) return false;
        } while (consume(','));
        return consume(']') && handler_.end_array();
    }

    // Printable ASCII only: an escape, a control character or a byte of a multi-byte UTF-8
    // sequence declines, so that nlohmann's checks of escapes and UTF-8 apply unchanged.
    bool string() {
        ++at_; // '"'
        const char* begin = at_;
        while (at_ != end_) {
            const auto c = static_cast<unsigned char>(*at_);
            if (c == '"') {
                scratch_.assign(begin, at_);
                ++at_;
                return true;
            }
            if (c == '\\' || c < 0x20 || c >= 0x80) return false;
            ++at_;
        }
        return false;
    }

    // JSON's grammar, then nlohmann's typing: an integer without fraction or exponent is unsigned
    // (non-negative) or signed (negative) where it fits 64 bits, else a double, correctly rounded
    // as strtod rounds it. A double out of range (overflow, and underflow, which from_chars also
    // reports) declines: nlohmann refuses the one and keeps the other.
    bool number() {
        const char* begin = at_;
        const char* p = at_;
        if (p != end_ && *p == '-') ++p;
        if (p == end_ || !isDigit(*p)) return false;
        if (*p == '0') {
            ++p;
        } else {
            while (p != end_ && isDigit(*p)) ++p;
        }
        bool integral = true;
        if (p != end_ && *p == '.') {
            integral = false;
            ++p;
            if (p == end_ || !isDigit(*p)) return false;
            while (p != end_ && isDigit(*p)) ++p;
        }
        if (p != end_ && (*p == 'e' || *p == 'E')) {
            integral = false;
            ++p;
            if (p != end_ && (*p == '+' || *p == '-')) ++p;
            if (p == end_ || !isDigit(*p)) return false;
            while (p != end_ && isDigit(*p)) ++p;
        }
        at_ = p;
        if (integral) {
            if (*begin == '-') {
                std::int64_t value = 0;
                const auto [end, error] = std::from_chars(begin, p, value);
                if (error == std::errc{} && end == p) return handler_.number_integer(value);
            } else {
                std::uint64_t value = 0;
                const auto [end, error] = std::from_chars(begin, p, value);
                if (error == std::errc{} && end == p) return handler_.number_unsigned(value);
            }
        }
        double value = 0.0;
        const auto [end, error] = std::from_chars(begin, p, value);
        if (error != std::errc{} || end != p) return false;
        scratch_.clear(); // not the number's text, which nlohmann passes: copying it cost 4% of a load
        return handler_.number_float(value, scratch_);
    }
};

} // namespace fast_json_detail

// Feeds text's events to handler (nlohmann's SAX interface); false where the fast path declined.
template <class Handler>
bool fastJsonSax(std::string_view text, Handler& handler) {
    return fast_json_detail::FastJsonSax<Handler>(text, handler).run();
}

} // namespace hart
