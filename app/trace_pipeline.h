// The sphere-tracing graphics pipeline: a full-screen triangle and the trace fragment shader,
// one pipeline per variant (specialization constants, so unused code never runs).
#pragma once

#include <cstdint>

#include "gpu_context.h"
#include "gpu_types.h"

namespace hart {

enum class Shading : std::uint32_t { Paper = gpu::kShadingPaper, Lit = gpu::kShadingLit, Steps = gpu::kShadingSteps };

enum class Traversal : std::uint32_t {
    Linear = gpu::kTraversalLinear, // every object at every step
    Paper = gpu::kTraversalPaper,   // the paper's BVH query
    Pruned = gpu::kTraversalPruned, // the paper's query, nearest first, branch and bound
    Nearest = gpu::kTraversalNearest, // branch and bound down to the leaves' bounds
    Ray = gpu::kTraversalRay,         // ray-versus-bound culling, through the BVH when there is one
};

struct TraceVariant {
    Shading shading = Shading::Paper;
    bool recordCost = false; // write a PixelCost per pixel (the counting pass, never the timed one)
    Traversal traversal = Traversal::Linear;
    std::uint32_t bvhNodeBound = gpu::kBvhBox; // kBvhNone, kBvhSphere or kBvhBox: the renderer's BVH decides

    auto operator<=>(const TraceVariant&) const = default;
};

// Layouts shared by every variant: set 0 = {objects, pixel costs, BVH nodes}, push constants = FrameParams.
struct TraceLayout {
    explicit TraceLayout(const GpuContext& gpu);

    vk::raii::DescriptorSetLayout setLayout = nullptr;
    vk::raii::PipelineLayout pipelineLayout = nullptr;
};

vk::raii::Pipeline createTracePipeline(const GpuContext& gpu, const TraceLayout& layout, vk::Format colorFormat,
                                       const TraceVariant& variant);

} // namespace hart
