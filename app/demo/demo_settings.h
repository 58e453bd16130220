// What the demo's controls set, and which changes need the scene prepared again.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "options/option_values.h"
#include "render/scene_setup.h"
#include "render/trace_pipeline.h"

namespace hart {

// The renderer's three shadings plus the evaluation heatmap (its counting variant, cost_heatmap).
enum class DemoShading { Paper, Lit, Steps, Evaluations };

template <>
struct OptionTable<DemoShading> {
    static constexpr std::array<OptionValue<DemoShading>, 4> values{{
        {DemoShading::Paper, "paper", "the paper's flat colour and step tint"},
        {DemoShading::Lit, "lit", "Lambert and ambient"},
        {DemoShading::Steps, "steps", "a heatmap of march steps"},
        {DemoShading::Evaluations, "evaluations", "a heatmap of SDF evaluations per pixel"},
    }};
};

struct DemoSettings {
    AccelerationOptions acceleration;      // traversal applies at once; the rest needs prepareScene
    DemoShading shading = DemoShading::Paper;
    std::optional<TracePath> path;         // applies at once; none: auto (chooseTracePath, every frame)
    float resolutionScale = 1.0f;          // trace size = window size x this
    std::optional<float> hitEpsilon;       // override the scene's march settings, read every frame
    std::optional<std::uint32_t> maxSteps;
    float motion = 0.0f;                   // the CSG leaves' amplitude (--motion); bounds and grids are built for it
};

inline constexpr float kMinResolutionScale = 0.05f;
inline constexpr float kMaxResolutionScale = 2.0f;
// The motion slider's top: a reach of 0.03 already doubles the trees' evaluations per pixel.
inline constexpr float kMaxDemoMotion = 0.25f;

// True when a and b give different bounds or BVH (everything but the traversal and the threshold,
// which the renderer reads every frame), or when one culls rays and the other does not (culling
// needs every object's bounds).
bool needsPrepare(const AccelerationOptions& a, const AccelerationOptions& b);

// The renderer's variant for the shading, on a prepared scene with or without a BVH: without one,
// the distance-query traversals mean brute force; ray culling runs either way.
TraceVariant traceVariant(DemoShading shading, Traversal traversal, bool hasBvh, TracePath path = TracePath::Fragment);

} // namespace hart
