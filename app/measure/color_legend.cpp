#include "measure/color_legend.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "shaders/gpu_types.h"
#include "util/bitmap_font.h"

namespace hart {
namespace {

constexpr std::array<std::uint8_t, 3> kInk{30, 30, 30};

// Font and bar pixels grow with the image, so a 600-pixel-wide image gets 2× glyphs.
int legendScale(std::uint32_t width) { return std::clamp(static_cast<int>(width / 256), 1, 4); }

// Rows of the strip, in font pixels (× scale): margin, bar, tick, gap, numbers, gap, caption, margin.
constexpr int kMargin = 4, kBar = 8, kTick = 3, kGap = 2;

void fill(Rgba8Image& image, int x0, int y0, int x1, int y1, std::array<std::uint8_t, 3> c) {
    x0 = std::max(x0, 0), y0 = std::max(y0, 0);
    x1 = std::min(x1, static_cast<int>(image.width)), y1 = std::min(y1, static_cast<int>(image.height));
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
            const std::size_t i = (static_cast<std::size_t>(y) * image.width + static_cast<std::size_t>(x)) * 4;
            for (std::size_t k = 0; k < 3; ++k) image.pixels[i + k] = c[k];
            image.pixels[i + 3] = 255;
        }
}

std::array<std::uint8_t, 3> toBytes(glm::vec3 c) {
    std::array<std::uint8_t, 3> out{};
    for (int k = 0; k < 3; ++k)
        out[static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(std::lround(std::clamp(c[k], 0.0f, 1.0f) * 255.0f));
    return out;
}

} // namespace

glm::vec3 stepRampColor(double x) {
    constexpr std::array<glm::vec3, 5> stops{gpu::kStepRamp0, gpu::kStepRamp1, gpu::kStepRamp2, gpu::kStepRamp3,
                                             gpu::kStepRamp4};
    const float s = static_cast<float>(std::clamp(x, 0.0, 1.0)) * 4.0f;
    const int i = std::min(static_cast<int>(s), 3);
    const auto u = static_cast<std::size_t>(i);
    return glm::mix(stops[u], stops[u + 1], s - static_cast<float>(i));
}

ColorLegend stepsLegend() {
    const auto at = [](double steps) { return std::log2(1.0 + steps) / static_cast<double>(gpu::kStepRampLog2Range); };
    return {.color = stepRampColor,
            .ticks = {{at(0), "0"}, {at(1), "1"}, {at(10), "10"}, {at(100), "100"}, {1.0, "1023+"}},
            .caption = "march steps per pixel (log scale)"};
}

std::uint32_t legendStripHeight(std::uint32_t width) {
    return static_cast<std::uint32_t>((2 * kMargin + kBar + kTick + 3 * kGap + 2 * kGlyphHeight) * legendScale(width));
}

Rgba8Image withLegendStrip(const Rgba8Image& image, const ColorLegend& legend) {
    const int s = legendScale(image.width);
    const int w = static_cast<int>(image.width), top = static_cast<int>(image.height);
    Rgba8Image out{image.width, image.height + legendStripHeight(image.width), image.pixels};
    out.pixels.resize(std::size_t{out.width} * out.height * 4);
    fill(out, 0, top, w, static_cast<int>(out.height), {255, 255, 255});

    // The bar leaves room for half of the widest end label on either side.
    const int half = std::max(legend.ticks.empty() ? 0 : textWidth(legend.ticks.back().label, s) / 2, kMargin * s);
    const int left = std::min(half, w / 4), right = std::max(w - half, left + 1);
    const int barTop = top + kMargin * s, barBottom = barTop + kBar * s;
    for (int x = left; x < right; ++x)
        fill(out, x, barTop, x + 1, barBottom, toBytes(legend.color((x - left + 0.5) / (right - left))));

    const int numbers = barBottom + (kTick + kGap) * s;
    int lastEnd = std::numeric_limits<int>::min() / 2;
    for (const LegendTick& tick : legend.ticks) {
        const int x = left + static_cast<int>(std::lround(std::clamp(tick.position, 0.0, 1.0) * (right - left - 1)));
        fill(out, x - s / 2, barBottom, x - s / 2 + s, barBottom + kTick * s, kInk);
        const int width = textWidth(tick.label, s);
        const int start = std::clamp(x - width / 2, 0, std::max(w - width, 0));
        if (start < lastEnd + 2 * s) continue; // would touch the label before it
        drawText(out, start, numbers, tick.label, s, kInk);
        lastEnd = start + width;
    }
    const int captionStart = std::clamp(left, 0, std::max(w - textWidth(legend.caption, s), 0));
    drawText(out, captionStart, numbers + (kGlyphHeight + kGap) * s, legend.caption, s, kInk);
    return out;
}

} // namespace hart
