#include "util/message_text.h"

#include <algorithm>

namespace hart {

namespace {

bool isControl(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }

// Length of the well-formed UTF-8 sequence (RFC 3629: no overlongs, surrogates or code points
// past U+10FFFF) that starts text, or 0 when its first byte starts none.
std::size_t utf8SequenceLength(std::string_view text) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    const unsigned char lead = byte(0);
    if (lead < 0x80) return 1;
    std::size_t length = 0;
    unsigned char secondLow = 0x80, secondHigh = 0xBF; // the lead byte narrows the second byte's range
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        if (lead == 0xE0) secondLow = 0xA0;  // overlong
        if (lead == 0xED) secondHigh = 0x9F; // surrogates
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        if (lead == 0xF0) secondLow = 0x90;  // overlong
        if (lead == 0xF4) secondHigh = 0x8F; // past U+10FFFF
    } else {
        return 0;
    }
    if (text.size() < length || byte(1) < secondLow || byte(1) > secondHigh) return 0;
    for (std::size_t i = 2; i < length; ++i) {
        if ((byte(i) & 0xC0) != 0x80) return 0;
    }
    return length;
}

void appendEscapedByte(std::string& out, char c) {
    constexpr char kHex[] = "0123456789ABCDEF";
    const auto byte = static_cast<unsigned char>(c);
    out += "\\x";
    out += kHex[byte >> 4];
    out += kHex[byte & 0xF];
}

// The first cut bytes of text, less a UTF-8 sequence the cut would split.
std::size_t characterBoundaryBefore(std::string_view text, std::size_t cut) {
    while (cut > 0 && cut < text.size() && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
    return cut;
}

} // namespace

std::string oneLine(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t at = 0; at < text.size();) {
        const std::size_t length = utf8SequenceLength(text.substr(at));
        const bool c1Control = length == 2 && text[at] == '\xC2' && static_cast<unsigned char>(text[at + 1]) < 0xA0;
        if (length == 0 || (length == 1 && isControl(text[at])) || c1Control) {
            const std::size_t escaped = std::max<std::size_t>(length, 1);
            for (std::size_t i = 0; i < escaped; ++i) appendEscapedByte(out, text[at + i]);
            at += escaped;
        } else {
            out.append(text.substr(at, length));
            at += length;
        }
    }
    return out;
}

std::string truncated(std::string_view text, std::size_t maxChars) {
    if (text.size() <= maxChars) return std::string(text);
    return std::string(text.substr(0, characterBoundaryBefore(text, maxChars))) + "...";
}

std::string printableMessage(std::string_view text) {
    const std::string line = oneLine(text);
    if (line.size() <= kMaxMessageChars) return line;
    const std::string_view view = line;
    const std::size_t head = characterBoundaryBefore(view, kMaxMessageChars * 3 / 4);
    const std::size_t tail = characterBoundaryBefore(view, view.size() - kMaxMessageChars / 4);
    return std::string(view.substr(0, head)) + " [... " + std::to_string(tail - head) + " bytes left out ...] " + std::string(view.substr(tail));
}

std::string wordList(const std::vector<std::string>& words, std::string_view lastJoin) {
    std::string text;
    for (std::size_t i = 0; i < words.size(); ++i) {
        if (i > 0) text += i + 1 == words.size() ? std::string(lastJoin) : std::string(", ");
        text += words[i];
    }
    return text;
}

} // namespace hart
