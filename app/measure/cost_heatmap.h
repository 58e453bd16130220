// A picture of where the work went: SDF evaluations per pixel on a fixed log scale, so heatmaps
// of different configurations compare by eye.
#pragma once

#include <span>

#include "shaders/gpu_types.h"
#include "util/image_io.h"

namespace hart {

// Black = 0 evaluations, then dark purple (1) through orange to pale yellow (4095 and more).
Rgba8Image evaluationHeatmap(std::span<const gpu::PixelCost> costs, std::uint32_t width, std::uint32_t height);

} // namespace hart
