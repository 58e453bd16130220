// Per-pixel march costs reduced to the statistics every report prints. Counted on the device,
// never re-derived from the image.
#pragma once

#include <cstdint>
#include <span>

#include <nlohmann/json.hpp>

#include "shaders/gpu_types.h"

namespace hart {

struct CostSummary {
    std::uint64_t pixels = 0;
    std::uint64_t hitPixels = 0;
    std::uint64_t missPixels = 0;       // everything not a hit, including the two below
    std::uint64_t stepLimitPixels = 0;  // ran out of march steps
    std::uint64_t nonFinitePixels = 0;  // met a NaN or infinite distance
    double meanStepsHit = 0.0;          // 0 when there are no hits
    double meanStepsMiss = 0.0;
    double stepsPerPixel = 0.0;
    double sdfEvalsPerPixel = 0.0;
    double sdfEvalsPerPixelHit = 0.0;
    double sdfEvalsPerPixelMiss = 0.0;
    double boundEvalsPerPixel = 0.0;
    double nodesVisitedPerPixel = 0.0;
    double nodesVisitedPerPixelHit = 0.0;
    double nodesVisitedPerPixelMiss = 0.0;
    // SIMD lane efficiency of the march loop: useful steps / steps the lanes execute, when a group
    // of pixels runs in lockstep until its slowest lane ends (1 = no divergence). Groups: 4x2
    // pixels for lavapipe's 8 lanes, 8x4 for the 32 lanes of most GPUs (the true shapes are the
    // driver's; these are the usual ones).
    double simd8StepEfficiency = 0.0;
    double simd32StepEfficiency = 0.0;
};

// costs: row-major, width pixels per row.
CostSummary summarizeCosts(std::span<const gpu::PixelCost> costs, std::uint32_t width);

nlohmann::json toJson(const CostSummary& summary);

} // namespace hart
