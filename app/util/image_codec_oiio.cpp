// libhart_image_codec.so: ImageCodec over OpenImageIO, the only code that includes its headers
// (image_codec.h says why it is a module of its own).
#include "util/image_codec.h"

#include <stdexcept>
#include <string>

#include <OpenImageIO/imageio.h>

namespace hart {

namespace {

class OiioFileReader final : public ImageFileReader {
public:
    explicit OiioFileReader(std::unique_ptr<OIIO::ImageInput> input) : input_(std::move(input)) {}

    ImageHeader header() const override {
        const OIIO::ImageSpec& spec = input_->spec();
        return {.width = spec.width, .height = spec.height, .depth = spec.depth, .channels = spec.nchannels};
    }

    std::vector<float> readFloat(int channels) override {
        const OIIO::ImageSpec& spec = input_->spec();
        std::vector<float> pixels(static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height) *
                                  static_cast<std::size_t>(channels));
        if (!input_->read_image(0, 0, 0, channels, OIIO::TypeDesc::FLOAT, pixels.data()))
            throw std::runtime_error(input_->geterror());
        return pixels;
    }

private:
    std::unique_ptr<OIIO::ImageInput> input_;
};

void writePng(const std::filesystem::path& path, int width, int height, OIIO::TypeDesc type, const void* pixels,
              OIIO::stride_t pixelStride) {
    // By format name, not the file's extension: atomic writes go through temporaries without one.
    std::unique_ptr<OIIO::ImageOutput> out = OIIO::ImageOutput::create("png");
    if (!out) throw std::runtime_error(OIIO::geterror());
    const OIIO::ImageSpec spec(width, height, 3, OIIO::TypeDesc::UINT8);
    if (!out->open(path.string(), spec) || !out->write_image(type, pixels, pixelStride) || !out->close())
        throw std::runtime_error(out->geterror());
}

class OiioCodec final : public ImageCodec {
public:
    std::unique_ptr<ImageFileReader> open(const std::filesystem::path& path) const override {
        // Without this OpenImageIO premultiplies RGBA files on read, and dropping alpha would darken them.
        OIIO::ImageSpec config;
        config.attribute("oiio:UnassociatedAlpha", 1);
        auto input = OIIO::ImageInput::open(path.string(), &config);
        if (!input) throw std::runtime_error(OIIO::geterror());
        return std::make_unique<OiioFileReader>(std::move(input));
    }

    void writePngFromRgba8(const std::filesystem::path& path, int width, int height, const std::uint8_t* rgba) const override {
        writePng(path, width, height, OIIO::TypeDesc::UINT8, rgba, 4); // the stride skips alpha
    }

    void writePngFromRgbFloat(const std::filesystem::path& path, int width, int height, const float* rgb) const override {
        writePng(path, width, height, OIIO::TypeDesc::FLOAT, rgb, OIIO::AutoStride);
    }
};

} // namespace

} // namespace hart

extern "C" __attribute__((visibility("default"))) const hart::ImageCodec* hartImageCodec() {
    static const hart::OiioCodec codec;
    return &codec;
}
