#include "image_io.h"

#include <memory>
#include <stdexcept>

#include <OpenImageIO/imageio.h>

#include "atomic_file.h"

namespace hart {

void writePng(const std::filesystem::path& path, const Rgba8Image& image) {
    replaceFileAtomically(path, [&](const std::filesystem::path& tmp) {
        std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create(tmp.string());
        if (!out) throw std::runtime_error(path.string() + ": cannot write PNG: " + OIIO::geterror());
        // Channel 4 (alpha) is always 1: write RGB and let the stride skip it.
        const OIIO::ImageSpec spec(static_cast<int>(image.width), static_cast<int>(image.height), 3, OIIO::TypeDesc::UINT8);
        if (!out->open(tmp.string(), spec) ||
            !out->write_image(OIIO::TypeDesc::UINT8, image.pixels.data(), 4) || !out->close()) {
            throw std::runtime_error(path.string() + ": cannot write PNG: " + out->geterror());
        }
    });
}

} // namespace hart
