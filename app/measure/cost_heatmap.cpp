#include "measure/cost_heatmap.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/glm.hpp>

namespace hart {
namespace {

constexpr double kLogScaleTop = 12.0; // log2(1 + 4095)

// A few stops of an inferno-like ramp: dark to bright, readable in greyscale too.
constexpr std::array<glm::vec3, 6> kStops{{{0.00f, 0.00f, 0.02f}, {0.26f, 0.04f, 0.41f}, {0.58f, 0.15f, 0.40f},
                                          {0.87f, 0.32f, 0.23f}, {0.99f, 0.65f, 0.04f}, {0.99f, 1.00f, 0.64f}}};

double rampPosition(double evaluations) { return std::log2(1.0 + evaluations) / kLogScaleTop; }

glm::vec3 ramp(double x) {
    const double s = std::clamp(x, 0.0, 1.0) * static_cast<double>(kStops.size() - 1);
    const auto i = std::min(static_cast<std::size_t>(s), kStops.size() - 2);
    return glm::mix(kStops[i], kStops[i + 1], static_cast<float>(s - static_cast<double>(i)));
}

} // namespace

Rgba8Image evaluationHeatmap(std::span<const gpu::PixelCost> costs, std::uint32_t width, std::uint32_t height) {
    Rgba8Image image{width, height, std::vector<std::uint8_t>(std::size_t{width} * height * 4)};
    for (std::size_t i = 0; i < costs.size() && i < std::size_t{width} * height; ++i) {
        const double x = rampPosition(static_cast<double>(costs[i].sdfEvals));
        const glm::vec3 c = ramp(x);
        for (int k = 0; k < 3; ++k) image.pixels[i * 4 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(std::lround(c[k] * 255.0f));
        image.pixels[i * 4 + 3] = 255;
    }
    return image;
}

ColorLegend evaluationLegend() {
    return {.color = ramp,
            .ticks = {{0.0, "0"}, {rampPosition(1), "1"}, {rampPosition(10), "10"}, {rampPosition(100), "100"},
                      {rampPosition(1000), "1000"}, {1.0, "4095+"}},
            .caption = "SDF evaluations per pixel (log scale)"};
}

Rgba8Image evaluationHeatmapWithLegend(std::span<const gpu::PixelCost> costs, std::uint32_t width, std::uint32_t height) {
    return withLegendStrip(evaluationHeatmap(costs, width, height), evaluationLegend());
}

} // namespace hart
