// Image files through OpenImageIO, in a module loaded the first time an image is read or written.
//
// Why a module: Debian's libOpenImageIO links some 250 shared libraries (OpenCV, FFmpeg, GDAL,
// OpenVDB, ...), and resolving their symbols cost every process that linked it about a second at
// start, in the dynamic loader, before main: `hart --help`, every test and every render that
// writes no image paid it. Only libhart_image_codec.so (image_codec_oiio.cpp) links OpenImageIO;
// imageCodec() loads it with dlopen.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

namespace hart {

// What an image file's header says, before any pixel is read.
struct ImageHeader {
    int width = 0;
    int height = 0;
    int depth = 0; // 1 for a flat image, more for a volume
    int channels = 0;
};

// An image file open for reading.
class ImageFileReader {
public:
    virtual ~ImageFileReader() = default;
    virtual ImageHeader header() const = 0;
    // The first `channels` channels of every pixel as floats (8-bit values scaled to [0,1]), rows
    // top to bottom, as stored: alpha, where read, is never premultiplied into the colour.
    virtual std::vector<float> readFloat(int channels) = 0;
};

// The module's entry points. Errors are std::runtime_error carrying OpenImageIO's own message,
// which callers prefix with the path and what they were doing.
class ImageCodec {
public:
    virtual ~ImageCodec() = default;
    // Any format OpenImageIO reads.
    virtual std::unique_ptr<ImageFileReader> open(const std::filesystem::path& path) const = 0;
    // 8-bit RGB PNG whatever the path's extension (temporaries have none), from 8-bit RGBA pixels
    // (alpha skipped) or from float RGB in [0,1].
    virtual void writePngFromRgba8(const std::filesystem::path& path, int width, int height,
                                   const std::uint8_t* rgba) const = 0;
    virtual void writePngFromRgbFloat(const std::filesystem::path& path, int width, int height,
                                      const float* rgb) const = 0;
};

// Loads the module on the first call: from beside the running executable, else from the build
// tree it was built in. Throws std::runtime_error naming the module and why it did not load.
const ImageCodec& imageCodec();

} // namespace hart

// The one symbol the module exports, looked up by name.
extern "C" const hart::ImageCodec* hartImageCodec();
