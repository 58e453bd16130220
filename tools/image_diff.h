// Image comparison shared by the golden-image tests and hart-imgdiff: named metrics, one verdict.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hart::imgdiff {

// Pixel values as stored in the file (no colour-space conversion), 3 channels in [0,1],
// rows top to bottom.
struct FloatImage {
    int width = 0;
    int height = 0;
    std::vector<float> rgb; // width * height * 3
};

enum class DiffMetric { Rmse, MaxAbs, BadPixels };

// Golden-image defaults. The software rasterizer is deterministic on one Mesa version, but
// another LLVM version or CPU vector width can move a few silhouette pixels; a broken renderer
// changes far more than 0.1% of the pixels by more than 0.1.
inline constexpr DiffMetric kDefaultMetric = DiffMetric::BadPixels;
inline constexpr float kDefaultPixelThreshold = 0.1f;
inline constexpr double kDefaultBadPixelTolerance = 0.001; // a fraction of the pixels

struct DiffStats {
    double rmse = 0.0;              // over every channel of every pixel
    double maxAbs = 0.0;            // largest difference in any channel
    std::size_t badPixels = 0;      // pixels with some channel differing by more than the threshold
    double badPixelFraction = 0.0;  // badPixels / pixelCount; 0 for an empty image
    std::size_t pixelCount = 0;
};

// The most pixels an image may have (16384 x 16384, hart's largest render): a header that claims
// more is refused before anything is allocated for it.
inline constexpr std::uint64_t kMaxImagePixels = 16384ull * 16384ull;

struct ImageSize {
    int width = 0;
    int height = 0;
    bool operator==(const ImageSize&) const = default;
};

// Reads only an image's header (the checks readImage makes before reading pixels), so that two
// images of different sizes are told apart before either is read.
ImageSize readImageSize(const std::filesystem::path& path);

// Reads any format OpenImageIO knows; drops alpha (RGB kept as stored, not premultiplied),
// expands grey to RGB, clamps to [0,1]. Throws std::runtime_error "PATH: cannot read image: why".
FloatImage readImage(const std::filesystem::path& path);

// Writes an 8-bit RGB PNG whatever the extension, through a temporary file renamed onto path
// (atomic_file.h: a device is written through), so a reader never sees half an image. Creates
// missing parent directories.
// Throws std::runtime_error "PATH: cannot write image: why" (std::invalid_argument when the
// FloatImage's buffer does not match its size).
void writeImage(const std::filesystem::path& path, const FloatImage& image);

// Names as the command line spells them: rmse, max_abs, bad_pixels.
std::optional<DiffMetric> parseMetric(std::string_view name);
std::string_view metricName(DiffMetric metric);

// A pixel is bad when some channel differs by more than pixelThreshold (equal is not bad).
// Throws std::invalid_argument when the sizes differ (the message gives both) or the
// threshold is negative or NaN.
DiffStats diffImages(const FloatImage& a, const FloatImage& b, float pixelThreshold);

// The number a tolerance applies to: rmse, maxAbs, or badPixelFraction.
double metricValue(const DiffStats& stats, DiffMetric metric);

// The one pass rule: metricValue(stats, metric) <= tolerance.
bool withinTolerance(const DiffStats& stats, DiffMetric metric, double tolerance);

// One line with every metric and the verdict, printed by hart-imgdiff and by failing tests:
// "rmse 0.00123  max_abs 0.0392  bad_pixels 3/40000 (0.0075%)  -> PASS (bad_pixels 7.5e-05 <= 0.001)"
std::string summaryLine(const DiffStats& stats, DiffMetric metric, double tolerance);

// For people: bad pixels in magenta over a darkened greyscale of a. Same preconditions
// and exceptions as diffImages.
FloatImage diffVisualization(const FloatImage& a, const FloatImage& b, float pixelThreshold);

} // namespace hart::imgdiff
