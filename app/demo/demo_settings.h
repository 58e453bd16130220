// What the demo's controls set, and which changes need the scene prepared again.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "render/scene_setup.h"
#include "render/trace_pipeline.h"

namespace hart {

// The renderer's three shadings plus the evaluation heatmap (its counting variant, cost_heatmap).
enum class DemoShading { Paper, Lit, Steps, Evaluations };

struct DemoSettings {
    AccelerationOptions acceleration;      // traversal applies at once; the rest needs prepareScene
    DemoShading shading = DemoShading::Paper;
    std::optional<TracePath> path;         // applies at once; none: auto (chooseTracePath, every frame)
    float resolutionScale = 1.0f;          // trace size = window size x this
    std::optional<float> hitEpsilon;       // override the scene's march settings, read every frame
    std::optional<std::uint32_t> maxSteps;
};

inline constexpr float kMinResolutionScale = 0.05f;
inline constexpr float kMaxResolutionScale = 2.0f;

// True when a and b give different bounds or BVH (everything but the traversal and the threshold,
// which the renderer reads every frame), or when one culls rays and the other does not (culling
// needs every object's bounds).
bool needsPrepare(const AccelerationOptions& a, const AccelerationOptions& b);

DemoShading parseDemoShading(const std::string& name, const std::string& flag);
const char* demoShadingName(DemoShading shading);
std::vector<DemoShading> allDemoShadings();

// Every value scene_setup has a name for, found through its *Name helpers so that a new kind or
// traversal shows up here without an edit. Traversal::Linear (brute force) is left out.
std::vector<BoundKind> allBoundKinds();
std::vector<BvhKind> allBvhKinds();
std::vector<Traversal> allBvhTraversals();
std::vector<BoundEstimator> allBoundEstimators();

// The renderer's variant for the shading, on a prepared scene with or without a BVH: without one,
// the distance-query traversals mean brute force; ray culling runs either way.
TraceVariant traceVariant(DemoShading shading, Traversal traversal, bool hasBvh, TracePath path = TracePath::Fragment);

} // namespace hart
