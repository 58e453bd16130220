// Colour bars for the images that colour pixels by a count (heatmaps of SDF evaluations, step
// images): a strip below the image with the ramp, tick marks and their numbers in the built-in
// bitmap font (util/bitmap_font.h), and a caption saying what is counted.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "util/image_io.h"

namespace hart {

struct LegendTick {
    double position; // along the bar, 0 = left end, 1 = right end
    std::string label;
};

struct ColorLegend {
    std::function<glm::vec3(double)> color; // position in [0, 1] -> RGB in [0, 1]
    std::vector<LegendTick> ticks;          // left to right; a label that would overlap the one before is left out
    std::string caption;
};

// The colour of a steps-shaded pixel (--shading steps) at x = log2(1 + steps) / kStepRampLog2Range,
// the same ramp as shadeSteps in shading.glsl (both read gpu_types.h's kStepRamp*).
glm::vec3 stepRampColor(double x);

// --shading steps' legend: 0, 1, 10, 100 and 1023+ march steps per pixel.
ColorLegend stepsLegend();

// Height in pixels of the strip withLegendStrip adds below an image this wide.
std::uint32_t legendStripHeight(std::uint32_t width);

// The image with the legend's strip below it (white, the full width of the image); the image's
// own pixels are unchanged.
Rgba8Image withLegendStrip(const Rgba8Image& image, const ColorLegend& legend);

} // namespace hart
