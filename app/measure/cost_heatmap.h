// A picture of where the work went: SDF evaluations per pixel on a fixed log scale, so heatmaps
// of different configurations compare by eye.
#pragma once

#include <span>

#include "measure/color_legend.h"
#include "shaders/gpu_types.h"
#include "util/image_io.h"

namespace hart {

// Black = 0 evaluations, then dark purple (1) through orange to pale yellow (4095 and more).
// The bare image, one pixel per pixel traced (what hart-demo draws in its window).
Rgba8Image evaluationHeatmap(std::span<const gpu::PixelCost> costs, std::uint32_t width, std::uint32_t height);

// The heatmap's colour bar: 0, 1, 10, 100, 1000 and 4095+ SDF evaluations per pixel.
ColorLegend evaluationLegend();

// The heatmap with its colour bar in a strip below (hart bench's heatmaps/<id>.png).
Rgba8Image evaluationHeatmapWithLegend(std::span<const gpu::PixelCost> costs, std::uint32_t width, std::uint32_t height);

} // namespace hart
