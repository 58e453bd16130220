// The bitmap font and the colour-bar strips of heatmaps and step images.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "measure/color_legend.h"
#include "measure/cost_heatmap.h"
#include "shaders/gpu_types.h"
#include "util/bitmap_font.h"

namespace hart {
namespace {

Rgba8Image blank(std::uint32_t w, std::uint32_t h, std::uint8_t v) {
    return {w, h, std::vector<std::uint8_t>(std::size_t{w} * h * 4, v)};
}

std::array<std::uint8_t, 3> pixel(const Rgba8Image& image, std::uint32_t x, std::uint32_t y) {
    const std::size_t i = (std::size_t{y} * image.width + x) * 4;
    return {image.pixels[i], image.pixels[i + 1], image.pixels[i + 2]};
}

int inked(const Rgba8Image& image, std::uint32_t y0, std::uint32_t y1) {
    int n = 0;
    for (std::uint32_t y = y0; y < y1; ++y)
        for (std::uint32_t x = 0; x < image.width; ++x) n += pixel(image, x, y)[0] < 100 && pixel(image, x, y)[1] < 100;
    return n;
}

TEST(BitmapFont, DrawsDigitsLettersAndTheLegendsPunctuation) {
    for (const char c : std::string_view("0123456789 ABCXYZ abcxyz +-./():")) EXPECT_TRUE(hasGlyph(c)) << c;
    EXPECT_FALSE(hasGlyph('~'));
    EXPECT_EQ(textWidth("", 3), 0);
    EXPECT_EQ(textWidth("1", 1), kGlyphWidth);
    EXPECT_EQ(textWidth("10", 2), 2 * (2 * kGlyphAdvance - 1));
}

TEST(BitmapFont, DrawsExactlyTheGlyphsPixelsAndClipsAtTheEdges) {
    Rgba8Image image = blank(kGlyphWidth, kGlyphHeight, 255);
    drawText(image, 0, 0, "1", 1, {0, 0, 0});
    EXPECT_EQ(inked(image, 0, kGlyphHeight), 10); // " ## " and "###" ends, a stem of five
    EXPECT_EQ(pixel(image, 2, 0), (std::array<std::uint8_t, 3>{0, 0, 0}));
    EXPECT_EQ(pixel(image, 0, 0), (std::array<std::uint8_t, 3>{255, 255, 255}));

    Rgba8Image scaled = blank(40, 20, 255);
    drawText(scaled, -3, -5, "8+8", 3, {0, 0, 0}); // partly off the image: clipped, nothing outside written
    drawText(scaled, 38, 18, "X", 4, {0, 0, 0});
    EXPECT_GT(inked(scaled, 0, 20), 0);
    EXPECT_EQ(scaled.pixels.size(), std::size_t{40} * 20 * 4);
}

TEST(ColorLegend, StepRampIsTheShadersRamp) {
    EXPECT_EQ(stepRampColor(0.0), gpu::kStepRamp0);
    EXPECT_EQ(stepRampColor(0.25), gpu::kStepRamp1);
    EXPECT_EQ(stepRampColor(0.5), gpu::kStepRamp2);
    EXPECT_EQ(stepRampColor(1.0), gpu::kStepRamp4);
    EXPECT_EQ(stepRampColor(7.0), gpu::kStepRamp4); // 1023 steps and more
    const ColorLegend legend = stepsLegend();
    ASSERT_EQ(legend.ticks.size(), 5u);
    EXPECT_EQ(legend.ticks.front().label, "0");
    EXPECT_EQ(legend.ticks.back().label, "1023+");
    EXPECT_DOUBLE_EQ(legend.ticks[2].position, std::log2(11.0) / 10.0);
}

TEST(ColorLegend, StripGoesBelowTheImageWithTheRampAndNumbers) {
    for (const std::uint32_t width : {24u, 200u, 600u, 2000u}) {
        const Rgba8Image image = blank(width, 30, 128);
        const Rgba8Image out = withLegendStrip(image, stepsLegend());
        ASSERT_EQ(out.width, width);
        ASSERT_EQ(out.height, 30 + legendStripHeight(width));
        EXPECT_TRUE(std::equal(image.pixels.begin(), image.pixels.end(), out.pixels.begin())) << width;
        EXPECT_LE(legendStripHeight(width), 4u * 40u);
        EXPECT_GE(legendStripHeight(width), 30u);
        if (width < 200) continue;
        // The bar, a few rows into the strip: its ends are the ramp's ends.
        const std::uint32_t barRow = 30 + legendStripHeight(width) / 6;
        const auto first = pixel(out, width / 8, barRow), last = pixel(out, width - width / 8, barRow);
        EXPECT_LT(first[0], 40) << width; // dark blue at 0 steps
        EXPECT_GT(first[2], 60) << width;
        EXPECT_GT(last[0], 150) << width; // red at 1023+
        EXPECT_LT(last[2], 60) << width;
        EXPECT_GT(inked(out, 30 + legendStripHeight(width) / 2, out.height), 50) << width; // numbers and caption
    }
}

TEST(ColorLegend, HeatmapWithLegendKeepsTheBareHeatmapAbove) {
    std::vector<gpu::PixelCost> costs(16 * 8);
    for (std::size_t i = 0; i < costs.size(); ++i) costs[i].sdfEvals = static_cast<std::uint32_t>(i * 40);
    const Rgba8Image bare = evaluationHeatmap(costs, 16, 8);
    const Rgba8Image framed = evaluationHeatmapWithLegend(costs, 16, 8);
    EXPECT_EQ(bare.height, 8u);
    EXPECT_EQ(framed.width, 16u);
    EXPECT_EQ(framed.height, 8u + legendStripHeight(16));
    EXPECT_TRUE(std::equal(bare.pixels.begin(), bare.pixels.end(), framed.pixels.begin()));
    const ColorLegend legend = evaluationLegend();
    EXPECT_EQ(legend.ticks.back().label, "4095+");
    EXPECT_FALSE(legend.caption.empty());
}

} // namespace
} // namespace hart
