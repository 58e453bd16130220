#include "tools/image_diff.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "util/atomic_file.h"
#include "util/image_codec.h"

namespace hart::imgdiff {

namespace {

constexpr std::array<std::pair<DiffMetric, std::string_view>, 3> kMetricNames{{
    {DiffMetric::Rmse, "rmse"},
    {DiffMetric::MaxAbs, "max_abs"},
    {DiffMetric::BadPixels, "bad_pixels"},
}};

// Dark enough that the bad-pixel colour stands out, light enough to recognise the scene.
constexpr float kVisualizationBrightness = 0.3f;

// OpenImageIO's errors can span lines; ours are one line each.
std::string oneLine(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
    std::replace(text.begin(), text.end(), '\n', ' ');
    return text.empty() ? "unknown error" : text;
}

std::runtime_error readError(const std::filesystem::path& path, std::string why) {
    return std::runtime_error(path.string() + ": cannot read image: " + oneLine(std::move(why)));
}

std::runtime_error writeError(const std::filesystem::path& path, std::string why) {
    return std::runtime_error(path.string() + ": cannot write image: " + oneLine(std::move(why)));
}

std::string sizeText(const FloatImage& image) {
    return std::to_string(image.width) + "x" + std::to_string(image.height);
}

std::size_t pixelCountOf(const FloatImage& image) {
    return static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
}

// FloatImage is a plain struct, so a caller can hand us one whose buffer does not match its size.
void checkShape(const FloatImage& image) {
    if (image.width < 0 || image.height < 0 || image.rgb.size() != pixelCountOf(image) * 3)
        throw std::invalid_argument("malformed image: " + sizeText(image) + " with " +
                                    std::to_string(image.rgb.size()) + " values");
}

void checkComparable(const FloatImage& a, const FloatImage& b, float pixelThreshold) {
    checkShape(a);
    checkShape(b);
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("image sizes differ: " + sizeText(a) + " vs " + sizeText(b));
    if (!(pixelThreshold >= 0.0f))
        throw std::invalid_argument("pixel threshold must be >= 0, got " + std::to_string(pixelThreshold));
}

// Doubles hold the difference of two floats exactly, so "equal to the threshold" means equal.
double channelDifference(const FloatImage& a, const FloatImage& b, std::size_t index) {
    return std::fabs(static_cast<double>(a.rgb[index]) - static_cast<double>(b.rgb[index]));
}

double pixelMaxDifference(const FloatImage& a, const FloatImage& b, std::size_t pixel) {
    return std::max({channelDifference(a, b, pixel * 3), channelDifference(a, b, pixel * 3 + 1),
                     channelDifference(a, b, pixel * 3 + 2)});
}

// Written as !(<=) so a NaN difference counts as bad instead of slipping through.
bool exceedsThreshold(double difference, float pixelThreshold) {
    return !(difference <= static_cast<double>(pixelThreshold));
}

// HDR inputs are clamped so every metric stays in [0,1]; NaN reads as 0 (the comparison is false).
float toUnitRange(float value) {
    return value >= 0.0f ? std::min(value, 1.0f) : 0.0f;
}

// Opens an image and checks its header, before anything is allocated for its pixels: a corrupt or
// hostile header may claim billions of them.
std::unique_ptr<ImageFileReader> openImage(const std::filesystem::path& path) {
    // OpenImageIO's own message for a missing file repeats the path and gives no reason.
    if (std::error_code error; !std::filesystem::exists(path, error) && !error) throw readError(path, "no such file");
    std::unique_ptr<ImageFileReader> input;
    try {
        input = imageCodec().open(path);
    } catch (const std::runtime_error& error) {
        throw readError(path, error.what());
    }
    const ImageHeader header = input->header();
    if (header.depth != 1) throw readError(path, "volume images are not supported");
    if (header.width <= 0 || header.height <= 0 || header.channels <= 0)
        throw readError(path, "empty image (" + std::to_string(header.width) + "x" + std::to_string(header.height) + ", " +
                                  std::to_string(header.channels) + " channels)");
    if (static_cast<std::uint64_t>(header.width) * static_cast<std::uint64_t>(header.height) > kMaxImagePixels)
        throw readError(path, std::to_string(header.width) + "x" + std::to_string(header.height) + " is more than the " +
                                  std::to_string(kMaxImagePixels) + " pixels hart-imgdiff compares");
    return input;
}

} // namespace

ImageSize readImageSize(const std::filesystem::path& path) {
    const ImageHeader header = openImage(path)->header();
    return {header.width, header.height};
}

FloatImage readImage(const std::filesystem::path& path) {
    const auto input = openImage(path);
    const ImageHeader header = input->header();

    // Read only RGB (or only grey): alpha and any extra channels never reach memory.
    const int storedChannels = header.channels >= 3 ? 3 : 1;
    FloatImage image{.width = header.width, .height = header.height, .rgb = {}};
    const std::size_t pixels = pixelCountOf(image);
    std::vector<float> stored;
    try {
        stored = input->readFloat(storedChannels);
    } catch (const std::runtime_error& error) {
        throw readError(path, error.what());
    }

    if (storedChannels == 3) {
        image.rgb = std::move(stored);
        std::transform(image.rgb.begin(), image.rgb.end(), image.rgb.begin(), toUnitRange);
    } else {
        image.rgb.reserve(pixels * 3);
        for (float grey : stored) image.rgb.insert(image.rgb.end(), 3, toUnitRange(grey));
    }
    return image;
}

void writeImage(const std::filesystem::path& path, const FloatImage& image) {
    checkShape(image);
    // atomic_file.h: a temporary beside the target renamed onto it (a device such as /dev/null is
    // written through, not replaced); its messages name path.
    replaceFileAtomically(path, [&](const std::filesystem::path& temporary) {
        try {
            imageCodec().writePngFromRgbFloat(temporary, image.width, image.height, image.rgb.data());
        } catch (const std::runtime_error& error) {
            throw writeError(temporary, error.what());
        }
    });
}

std::optional<DiffMetric> parseMetric(std::string_view name) {
    for (const auto& [metric, metricText] : kMetricNames)
        if (metricText == name) return metric;
    return std::nullopt;
}

std::string_view metricName(DiffMetric metric) {
    for (const auto& [candidate, metricText] : kMetricNames)
        if (candidate == metric) return metricText;
    throw std::invalid_argument("unknown DiffMetric " + std::to_string(static_cast<int>(metric)));
}

DiffStats diffImages(const FloatImage& a, const FloatImage& b, float pixelThreshold) {
    checkComparable(a, b, pixelThreshold);
    DiffStats stats;
    stats.pixelCount = pixelCountOf(a);
    double squaredSum = 0.0;
    for (std::size_t index = 0; index < a.rgb.size(); ++index) {
        const double difference = channelDifference(a, b, index);
        squaredSum += difference * difference;
        stats.maxAbs = std::max(stats.maxAbs, difference);
    }
    for (std::size_t pixel = 0; pixel < stats.pixelCount; ++pixel)
        if (exceedsThreshold(pixelMaxDifference(a, b, pixel), pixelThreshold)) ++stats.badPixels;

    if (stats.pixelCount > 0) {
        stats.rmse = std::sqrt(squaredSum / static_cast<double>(a.rgb.size()));
        stats.badPixelFraction = static_cast<double>(stats.badPixels) / static_cast<double>(stats.pixelCount);
    }
    // std::max skips NaN, but a NaN input must fail max_abs as it fails rmse.
    if (std::isnan(squaredSum)) stats.maxAbs = std::numeric_limits<double>::quiet_NaN();
    return stats;
}

double metricValue(const DiffStats& stats, DiffMetric metric) {
    switch (metric) {
    case DiffMetric::Rmse: return stats.rmse;
    case DiffMetric::MaxAbs: return stats.maxAbs;
    case DiffMetric::BadPixels: return stats.badPixelFraction;
    }
    throw std::invalid_argument("unknown DiffMetric " + std::to_string(static_cast<int>(metric)));
}

bool withinTolerance(const DiffStats& stats, DiffMetric metric, double tolerance) {
    return metricValue(stats, metric) <= tolerance;
}

std::string summaryLine(const DiffStats& stats, DiffMetric metric, double tolerance) {
    const bool pass = withinTolerance(stats, metric, tolerance);
    std::ostringstream line;
    line << "rmse " << stats.rmse << "  max_abs " << stats.maxAbs << "  bad_pixels " << stats.badPixels
         << "/" << stats.pixelCount << " (" << stats.badPixelFraction * 100.0 << "%)  -> "
         << (pass ? "PASS" : "FAIL") << " (" << metricName(metric) << " " << metricValue(stats, metric)
         << (pass ? " <= " : " > ") << tolerance << ")";
    return line.str();
}

FloatImage diffVisualization(const FloatImage& a, const FloatImage& b, float pixelThreshold) {
    checkComparable(a, b, pixelThreshold);
    FloatImage picture{.width = a.width, .height = a.height, .rgb = std::vector<float>(a.rgb.size())};
    for (std::size_t pixel = 0; pixel < pixelCountOf(a); ++pixel) {
        float* out = &picture.rgb[pixel * 3];
        if (exceedsThreshold(pixelMaxDifference(a, b, pixel), pixelThreshold)) {
            out[0] = 1.0f; // magenta: a colour no greyscale background contains
            out[1] = 0.0f;
            out[2] = 1.0f;
            continue;
        }
        const float* in = &a.rgb[pixel * 3];
        const float luminance = 0.2126f * in[0] + 0.7152f * in[1] + 0.0722f * in[2]; // Rec. 709
        std::fill(out, out + 3, kVisualizationBrightness * luminance);
    }
    return picture;
}

} // namespace hart::imgdiff
