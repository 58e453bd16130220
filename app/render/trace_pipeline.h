// The sphere-tracing graphics pipeline: a full-screen triangle and the trace fragment shader,
// one pipeline per variant (specialization constants, so unused code never runs).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "gpu/gpu_context.h"
#include "options/option_values.h"
#include "shaders/gpu_types.h"

namespace hart {

constexpr bool isComputePath(TracePath path) { return path != TracePath::Fragment; }

// A pass that traces nothing, hart bench's floor (gpu_types.h kTrivial*); None: the sphere tracer.
enum class TrivialPass : std::uint32_t { None = gpu::kTrivialNone, Constant = gpu::kTrivialConstant, Rays = gpu::kTrivialRays };

struct TraceVariant {
    Shading shading = Shading::Paper;
    bool recordCost = false; // write a PixelCost per pixel (the counting pass, never the timed one)
    Traversal traversal = Traversal::Linear;
    BvhKind bvh = BvhKind::Box; // the renderer's BVH decides
    TracePath path = TracePath::Fragment;
    TrivialPass trivial = TrivialPass::None; // a trivial pass records no costs; on the tiled path it runs as on the compute path
    std::uint32_t primitiveTypes = gpu::kAllPrimitiveTypes; // the scene's (the renderer decides): the SDFs compiled in
    std::uint32_t smallObjectCount = 0; // the scene's object count if at most kSmallSceneObjectsMax, else 0 (the renderer decides)
    std::uint32_t objectChunkBits = 0;  // how the scene's storage is split (render/storage_chunks.h; the renderer decides)
    std::uint32_t bvhNodeChunkBits = 0;

    auto operator<=>(const TraceVariant&) const = default;
};

// Whether the variant runs the list pass and reads its lists: the tiled path with ray culling
// (hart-demo can pick tiled with another traversal; that traces as the compute path does).
constexpr bool usesTileLists(const TraceVariant& variant) {
    return variant.path == TracePath::Tiled && variant.traversal == Traversal::Ray && variant.trivial == TrivialPass::None;
}

// Layouts shared by every variant and the tiled path's list pass: set 0 = {objects, their data,
// pixel costs, BVH nodes, the CSG programs and grids, the compute path's storage image, the tiled
// path's lists}, push constants = FrameParams.
struct TraceLayout {
    explicit TraceLayout(const GpuContext& gpu);

    vk::raii::DescriptorSetLayout setLayout = nullptr;
    vk::raii::PipelineLayout pipelineLayout = nullptr;
};

// The stages that see set 0 and the push constants.
inline constexpr vk::ShaderStageFlags kTraceStages = vk::ShaderStageFlagBits::eFragment | vk::ShaderStageFlagBits::eCompute;

// A graphics pipeline drawing into colorFormat, or for the compute paths a compute pipeline: made
// once per device and variant (gpu.pipelines), for every renderer after. The layout is any
// TraceLayout: all are defined alike.
const vk::raii::Pipeline& tracePipeline(const GpuContext& gpu, const TraceLayout& layout, vk::Format colorFormat,
                                        const TraceVariant& variant);

// The tiled path's list pass (tile_lists.comp) for BVH nodes of kind bvh (None: no BVH), its
// objects and nodes split as the chunk bits say (render/storage_chunks.h); made once per device
// and variant, as tracePipeline.
const vk::raii::Pipeline& tileListPipeline(const GpuContext& gpu, const TraceLayout& layout, BvhKind bvh, std::uint32_t objectChunkBits,
                                           std::uint32_t bvhNodeChunkBits);

// --path auto: the tiled path for ray culling of kTiledPathMinObjects objects or more, with or
// without a BVH, else the fragment path; untiled compute never wins on lavapipe. The threshold is
// where the tiled path starts to win there (its measurements: docs/scaling-history.md).
inline constexpr std::size_t kTiledPathMinObjects = 4;
TracePath chooseTracePath(Traversal traversal, std::size_t objectCount);
// auto's choice on this device: the fragment path where the device cannot run the compute paths
// (DeviceInfo::computeSubgroupBallotVote), chooseTracePath's otherwise.
TracePath chooseTracePath(const DeviceInfo& device, Traversal traversal, std::size_t objectCount);

// The path named (option_values.h), or "auto" by chooseTracePath.
TracePath resolveTracePath(const std::string& name, Traversal traversal, std::size_t objectCount, const std::string& flag);

} // namespace hart
