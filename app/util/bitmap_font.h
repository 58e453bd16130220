// A tiny built-in 5×7 bitmap font, for the few words and numbers drawn into images (colour-bar
// legends): no font file to find at run time, the same pixels on every machine.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "util/image_io.h"

namespace hart {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = kGlyphWidth + 1; // one blank column between letters

// Whether the font draws c: digits, letters (lower case drawn as upper case), space and + - . / ( ) :.
// Anything else is drawn as a hollow box.
bool hasGlyph(char c);

// Pixel width of text drawn at scale (each font pixel a scale × scale block); 0 for "".
int textWidth(std::string_view text, int scale);

// Draws text (one glyph per byte) with its top-left corner at (x, y), clipped to the image.
void drawText(Rgba8Image& image, int x, int y, std::string_view text, int scale, std::array<std::uint8_t, 3> color);

} // namespace hart
