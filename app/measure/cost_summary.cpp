#include "measure/cost_summary.h"

#include <algorithm>

namespace hart {
namespace {
double ratio(std::uint64_t sum, std::uint64_t count) { return count ? static_cast<double>(sum) / static_cast<double>(count) : 0.0; }

// Sum of steps over sum of (pixels in group x the group's most steps), over groupW x groupH tiles.
double stepEfficiency(std::span<const gpu::PixelCost> costs, std::uint32_t width, std::uint32_t groupW, std::uint32_t groupH) {
    if (width == 0 || costs.empty()) return 0.0;
    const std::uint64_t height = costs.size() / width;
    std::uint64_t useful = 0, executed = 0;
    for (std::uint64_t y0 = 0; y0 < height; y0 += groupH) {
        for (std::uint64_t x0 = 0; x0 < width; x0 += groupW) {
            std::uint64_t most = 0, sum = 0, count = 0;
            for (std::uint64_t y = y0; y < std::min<std::uint64_t>(y0 + groupH, height); ++y) {
                for (std::uint64_t x = x0; x < std::min<std::uint64_t>(x0 + groupW, width); ++x) {
                    const std::uint32_t steps = costs[y * width + x].steps;
                    most = std::max<std::uint64_t>(most, steps);
                    sum += steps;
                    ++count;
                }
            }
            useful += sum;
            executed += most * count;
        }
    }
    return executed ? static_cast<double>(useful) / static_cast<double>(executed) : 1.0;
}
} // namespace

CostSummary summarizeCosts(std::span<const gpu::PixelCost> costs, std::uint32_t width) {
    CostSummary s;
    std::uint64_t stepsHit = 0, stepsMiss = 0, evalsHit = 0, evalsMiss = 0, boundEvals = 0, nodesHit = 0, nodesMiss = 0;
    for (const gpu::PixelCost& c : costs) {
        if (c.flags & gpu::kCostHit) {
            ++s.hitPixels;
            stepsHit += c.steps;
            evalsHit += c.sdfEvals;
            nodesHit += c.nodesVisited;
        } else {
            ++s.missPixels;
            stepsMiss += c.steps;
            evalsMiss += c.sdfEvals;
            nodesMiss += c.nodesVisited;
            if (c.flags & gpu::kCostStepLimit) ++s.stepLimitPixels;
            if (c.flags & gpu::kCostNonFinite) ++s.nonFinitePixels;
        }
        boundEvals += c.boundEvals;
    }
    s.pixels = costs.size();
    s.meanStepsHit = ratio(stepsHit, s.hitPixels);
    s.meanStepsMiss = ratio(stepsMiss, s.missPixels);
    s.stepsPerPixel = ratio(stepsHit + stepsMiss, s.pixels);
    s.sdfEvalsPerPixel = ratio(evalsHit + evalsMiss, s.pixels);
    s.sdfEvalsPerPixelHit = ratio(evalsHit, s.hitPixels);
    s.sdfEvalsPerPixelMiss = ratio(evalsMiss, s.missPixels);
    s.boundEvalsPerPixel = ratio(boundEvals, s.pixels);
    s.nodesVisitedPerPixel = ratio(nodesHit + nodesMiss, s.pixels);
    s.nodesVisitedPerPixelHit = ratio(nodesHit, s.hitPixels);
    s.nodesVisitedPerPixelMiss = ratio(nodesMiss, s.missPixels);
    s.simd8StepEfficiency = stepEfficiency(costs, width, 4, 2);
    s.simd32StepEfficiency = stepEfficiency(costs, width, 8, 4);
    return s;
}

nlohmann::json toJson(const CostSummary& s) {
    return {
        {"pixels", s.pixels},
        {"hit_pixels", s.hitPixels},
        {"miss_pixels", s.missPixels},
        {"hit_ratio", s.pixels ? static_cast<double>(s.hitPixels) / static_cast<double>(s.pixels) : 0.0},
        {"step_limit_pixels", s.stepLimitPixels},
        {"non_finite_pixels", s.nonFinitePixels},
        {"mean_steps_hit", s.meanStepsHit},
        {"mean_steps_miss", s.meanStepsMiss},
        {"steps_per_pixel", s.stepsPerPixel},
        {"sdf_evals_per_pixel", s.sdfEvalsPerPixel},
        {"sdf_evals_per_pixel_hit", s.sdfEvalsPerPixelHit},
        {"sdf_evals_per_pixel_miss", s.sdfEvalsPerPixelMiss},
        {"bound_evals_per_pixel", s.boundEvalsPerPixel},
        {"bvh_nodes_per_pixel", s.nodesVisitedPerPixel},
        {"bvh_nodes_per_pixel_hit", s.nodesVisitedPerPixelHit},
        {"bvh_nodes_per_pixel_miss", s.nodesVisitedPerPixelMiss},
        {"simd8_step_efficiency", s.simd8StepEfficiency},
        {"simd32_step_efficiency", s.simd32StepEfficiency},
    };
}

} // namespace hart
