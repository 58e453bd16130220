// PNG output through OpenImageIO, written atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

namespace hart {

// 8-bit RGBA, rows top to bottom.
struct Rgba8Image {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> pixels; // width * height * 4
};

// Writes a PNG (RGB, alpha dropped). Throws std::runtime_error naming the path.
void writePng(const std::filesystem::path& path, const Rgba8Image& image);

} // namespace hart
