// PNG output, written atomically (the pixels are encoded by image_codec.h's module).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace hart {

// 8-bit RGBA, rows top to bottom.
struct Rgba8Image {
    std::uint32_t width = 0;
    std::uint32_t height = 0;
    std::vector<std::uint8_t> pixels; // width * height * 4
};

// Writes a PNG (RGB, alpha dropped), atomically (atomic_file.h). Throws std::runtime_error naming the path.
void writePng(const std::filesystem::path& path, const Rgba8Image& image);

// The same, into a file not yet in place (PendingFile's temporary): writePng without the rename.
void writePngFile(const std::filesystem::path& path, const Rgba8Image& image);

// Throws "FLAG PATH: expected a file name ending in .png" unless path ends in .png (any case) or
// names an existing device or FIFO (/dev/stdout), which takes the PNG as it is.
void checkPngOutputName(const std::string& flag, const std::filesystem::path& path);

} // namespace hart
