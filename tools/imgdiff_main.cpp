// hart-imgdiff: compares two images with a named metric and a tolerance, as the golden tests do.
// Exit status: 0 within tolerance, 1 not, 2 on any error (so a script can tell "differs" from "broken").
#include "tools/image_diff.h"
#include "util/command_line.h"
#include "util/message_text.h"

#include <cmath>
#include <exception>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>

#include <CLI/CLI.hpp>

namespace {

constexpr int kExitPass = 0;
constexpr int kExitFail = 1;
constexpr int kExitError = hart::kExitUsage; // also for an unreadable image: "broken", not "differs"

using namespace hart::imgdiff;

// CLI11's number checks let NaN through; a NaN tolerance would fail every comparison silently.
void requireNonNegative(const char* flag, double value) {
    if (!std::isfinite(value) || value < 0.0)
        throw CLI::ValidationError(flag, "must be a finite number >= 0, got " + (std::ostringstream{} << value).str());
}

} // namespace

int main(int argc, char** argv) {
    CLI::App app{"Compares two images; exit 0 when the chosen metric is within the tolerance, "
                 "1 when not, 2 on error."};
    hart::setUpCommandLine(app, "hart-imgdiff");
    std::string pathA;
    std::string pathB;
    std::string metricText{metricName(kDefaultMetric)};
    double tolerance = kDefaultBadPixelTolerance;
    float pixelThreshold = kDefaultPixelThreshold;
    std::string diffOut;
    app.add_option("A", pathA, "First image; the diff image is drawn over it")->required();
    app.add_option("B", pathB, "Second image, same size")->required();
    app.add_option("--metric", metricText, "rmse | max_abs | bad_pixels (fraction of pixels)")
        ->capture_default_str();
    app.add_option("--tolerance", tolerance, "Largest passing value of the metric")->capture_default_str();
    app.add_option("--pixel-threshold", pixelThreshold,
                   "A pixel is bad when a channel differs by more than this (values in [0,1])")
        ->capture_default_str();
    app.add_option("--diff-out", diffOut, "Write a PNG: bad pixels in magenta over a dark grey A");

    std::optional<DiffMetric> metric;
    try {
        app.parse(argc, argv);
        metric = parseMetric(metricText);
        if (!metric) throw CLI::ValidationError("--metric", "unknown metric '" + metricText +
                                                                "' (expected rmse, max_abs or bad_pixels)");
        requireNonNegative("--tolerance", tolerance);
        requireNonNegative("--pixel-threshold", static_cast<double>(pixelThreshold));
        if (pixelThreshold > 1.0f) throw CLI::ValidationError("--pixel-threshold", "must be in [0, 1], got " + (std::ostringstream{} << pixelThreshold).str());
    } catch (const CLI::Success& helpRequested) {
        return app.exit(helpRequested);
    } catch (const CLI::ParseError& error) {
        // One line, not CLI11's two; and status 2, not CLI11's own codes, for every bad flag.
        return hart::printFailure("hart-imgdiff", hart::usageErrorText(app, argc, argv, error), kExitError);
    }

    try {
        // Sizes from the headers first: an image of another size is refused before either is read.
        const ImageSize sizeA = readImageSize(pathA), sizeB = readImageSize(pathB);
        if (sizeA != sizeB) {
            std::cerr << hart::printableMessage("hart-imgdiff: " + pathA + " is " + std::to_string(sizeA.width) + "x" + std::to_string(sizeA.height) +
                                                " but " + pathB + " is " + std::to_string(sizeB.width) + "x" + std::to_string(sizeB.height))
                      << "\n";
            return kExitError;
        }
        const FloatImage a = readImage(pathA);
        const FloatImage b = readImage(pathB);
        const DiffStats stats = diffImages(a, b, pixelThreshold);
        if (!diffOut.empty()) writeImage(diffOut, diffVisualization(a, b, pixelThreshold));
        std::cout << summaryLine(stats, *metric, tolerance) << "\n";
        return withinTolerance(stats, *metric, tolerance) ? kExitPass : kExitFail;
    } catch (const std::exception& error) {
        std::cerr << hart::printableMessage(std::string("hart-imgdiff: ") + error.what()) << "\n";
        return kExitError;
    }
}
