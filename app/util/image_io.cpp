#include "util/image_io.h"

#include "util/usage_error.h"

#include <cctype>
#include <memory>
#include <stdexcept>

#include <OpenImageIO/imageio.h>

#include "util/atomic_file.h"

namespace hart {

void writePngFile(const std::filesystem::path& path, const Rgba8Image& image) {
    // By format name, not the file's extension: PendingFile's temporaries have none.
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("png");
    if (!out) throw std::runtime_error(path.string() + ": cannot write PNG: " + OIIO::geterror());
    // Channel 4 (alpha) is always 1: write RGB and let the stride skip it.
    const OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height), 3, OIIO::TypeDesc::UINT8);
    if (!out->open(path.string(), spec) || !out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data(), 4) || !out->close()) {
        throw std::runtime_error(path.string() + ": cannot write PNG: " + out->geterror());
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
