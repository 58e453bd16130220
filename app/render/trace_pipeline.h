// The sphere-tracing graphics pipeline: a full-screen triangle and the trace fragment shader,
// one pipeline per variant (specialization constants, so unused code never runs).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "gpu/gpu_context.h"
#include "shaders/gpu_types.h"

namespace hart {

enum class Shading : std::uint32_t { Paper = gpu::kShadingPaper, Lit = gpu::kShadingLit, Steps = gpu::kShadingSteps };

enum class Traversal : std::uint32_t {
    Linear = gpu::kTraversalLinear, // every object at every step
    Paper = gpu::kTraversalPaper,   // the paper's BVH query
    Pruned = gpu::kTraversalPruned, // the paper's query, nearest first, branch and bound
    Nearest = gpu::kTraversalNearest, // branch and bound down to the leaves' bounds
    Ray = gpu::kTraversalRay,         // ray-versus-bound culling, through the BVH when there is one
};

// Which pipeline traces: the full-screen fragment shader, the compute shader (8x8 tiles into a
// storage image), or the compute shader after a list pass that lists, per 4x4 patch of pixels, the
// objects its frustum touches (Tiled: with ray culling; other traversals run it as Compute). The
// same pixel code every way.
enum class TracePath : std::uint32_t { Fragment, Compute, Tiled };

constexpr bool isComputePath(TracePath path) { return path != TracePath::Fragment; }

struct TraceVariant {
    Shading shading = Shading::Paper;
    bool recordCost = false; // write a PixelCost per pixel (the counting pass, never the timed one)
    Traversal traversal = Traversal::Linear;
    std::uint32_t bvhNodeBound = gpu::kBvhBox; // kBvhNone, kBvhSphere or kBvhBox: the renderer's BVH decides
    TracePath path = TracePath::Fragment;

    auto operator<=>(const TraceVariant&) const = default;
};

// Whether the variant runs the list pass and reads its lists: the tiled path with ray culling
// (hart-demo can pick tiled with another traversal; that traces as the compute path does).
constexpr bool usesTileLists(const TraceVariant& variant) {
    return variant.path == TracePath::Tiled && variant.traversal == Traversal::Ray;
}

// Layouts shared by every variant and the tiled path's list pass: set 0 = {objects, pixel costs,
// BVH nodes, the compute path's storage image, the tiled path's lists}, push constants = FrameParams.
struct TraceLayout {
    explicit TraceLayout(const GpuContext& gpu);

    vk::raii::DescriptorSetLayout setLayout = nullptr;
    vk::raii::PipelineLayout pipelineLayout = nullptr;
};

// The stages that see set 0 and the push constants.
inline constexpr vk::ShaderStageFlags kTraceStages = vk::ShaderStageFlagBits::eFragment | vk::ShaderStageFlagBits::eCompute;

// A graphics pipeline drawing into colorFormat, or for TracePath::Compute a compute pipeline.
vk::raii::Pipeline createTracePipeline(const GpuContext& gpu, const TraceLayout& layout, vk::Format colorFormat,
                                       const TraceVariant& variant);

// The tiled path's list pass (tile_lists.comp) for BVH nodes of kind bvhNodeBound.
vk::raii::Pipeline createTileListPipeline(const GpuContext& gpu, const TraceLayout& layout, std::uint32_t bvhNodeBound);

// --path auto: the tiled path for ray culling of kTiledPathMinObjects objects or more, with or
// without a BVH, else the fragment path; untiled compute never wins on lavapipe. Measured there
// since the list march (docs/scaling-history.md), tiled / fragment by minimum frame with a box BVH,
// two runs: 0.65-0.67 at 8 wall objects, 0.34-0.59 at 12-64, 0.64-0.76 on the paper's
// 4-12-object scenes, and 0.67-1.13 on its one-object scenes (faster close up, 0.97-1.13 at the
// normal distance); without a BVH, where each ray would otherwise test every object (before the
// list march): about even on the 4-object Low scene, 0.42-0.56 on Medium, 0.10-0.43 (the
// shared-memory version) at 16-256 wall objects, 1.5-1.9 slower for one.
inline constexpr std::size_t kTiledPathMinObjects = 4;
TracePath chooseTracePath(Traversal traversal, std::size_t objectCount);
// auto's choice on this device: the fragment path where the device cannot run the compute paths
// (DeviceInfo::computeSubgroupBallotVote), chooseTracePath's otherwise.
TracePath chooseTracePath(const DeviceInfo& device, Traversal traversal, std::size_t objectCount);

const char* tracePathName(TracePath path);
TracePath parseTracePath(const std::string& name, const std::string& flag);
// As parseTracePath, and "auto" by chooseTracePath.
TracePath resolveTracePath(const std::string& name, Traversal traversal, std::size_t objectCount, const std::string& flag);

} // namespace hart
