// The per-pixel cost reduction, on hand-made cost buffers.
#include <vector>

#include <gtest/gtest.h>

#include "measure/cost_summary.h"

namespace hart {
namespace {

std::vector<gpu::PixelCost> withSteps(const std::vector<std::uint32_t>& steps) {
    std::vector<gpu::PixelCost> costs;
    for (std::uint32_t s : steps) {
        gpu::PixelCost c{};
        c.steps = s;
        c.flags = s > 4 ? gpu::kCostHit : 0u;
        c.objectIndex = gpu::kNoObject;
        costs.push_back(c);
    }
    return costs;
}

TEST(CostSummary, CountsHitsMissesAndMeans) {
    const CostSummary s = summarizeCosts(withSteps({1, 2, 3, 4, 5, 6, 7, 8}), 4);
    EXPECT_EQ(s.pixels, 8u);
    EXPECT_EQ(s.hitPixels, 4u);
    EXPECT_DOUBLE_EQ(s.meanStepsHit, 6.5);
    EXPECT_DOUBLE_EQ(s.meanStepsMiss, 2.5);
    EXPECT_DOUBLE_EQ(s.stepsPerPixel, 4.5);
}

TEST(CostSummary, LaneEfficiencyIsUsefulOverExecutedSteps) {
    // One 4x2 group: 36 useful steps, 8 lanes x 8 steps executed.
    EXPECT_DOUBLE_EQ(summarizeCosts(withSteps({1, 2, 3, 4, 5, 6, 7, 8}), 4).simd8StepEfficiency, 36.0 / 64.0);
    // Uniform work diverges nowhere.
    EXPECT_DOUBLE_EQ(summarizeCosts(withSteps(std::vector<std::uint32_t>(64, 3)), 8).simd8StepEfficiency, 1.0);
    EXPECT_DOUBLE_EQ(summarizeCosts(withSteps(std::vector<std::uint32_t>(64, 3)), 8).simd32StepEfficiency, 1.0);
    // A 6x3 image: 4x2, 2x2 (partial), 4x1, 2x1 groups; the lone 9 costs only its own group.
    std::vector<std::uint32_t> steps(18, 1);
    steps[0] = 9;
    const double useful = 17.0 + 9.0, executed = 8 * 9.0 + 4 + 4 + 2;
    EXPECT_DOUBLE_EQ(summarizeCosts(withSteps(steps), 6).simd8StepEfficiency, useful / executed);
}

} // namespace
} // namespace hart
