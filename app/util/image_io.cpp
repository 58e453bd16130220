#include "util/image_io.h"

#include "util/usage_error.h"

#include <cctype>
#include <stdexcept>

#include "util/atomic_file.h"
#include "util/image_codec.h"

namespace hart {

void writePngFile(const std::filesystem::path& path, const Rgba8Image& image) {
    try {
        imageCodec().writePngFromRgba8(path, static_cast<int>(image.width), static_cast<int>(image.height), image.pixels.data());
    } catch (const std::runtime_error& error) {
        throw std::runtime_error(path.string() + ": cannot write PNG: " + error.what());
    }
}

void writePng(const std::filesystem::path& path, const Rgba8Image& image) {
    replaceFileAtomically(path, [&](const std::filesystem::path& tmp) { writePngFile(tmp, image); });
}

void checkPngOutputName(const std::string& flag, const std::filesystem::path& path) {
    std::string extension = path.extension().string();
    for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (extension == ".png" && path.stem() != "") return;
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(path, ec);
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) && !std::filesystem::is_directory(status)) return;
    throw UsageError(flag + " " + path.string() + ": expected a file name ending in .png");
}

} // namespace hart
