// The frame: upload a scene once, then trace it from any camera at any size, timing the pass
// with timestamps and reading back the image and, in the counting variant, every pixel's cost.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "accel/bvh_builder.h"
#include "gpu/gpu_buffer.h"
#include "gpu/gpu_context.h"
#include "shaders/gpu_types.h"
#include "util/image_io.h"
#include "accel/object_bounds.h"
#include "gpu/render_target.h"
#include "render/scene_buffers.h"
#include "scene/scene.h"
#include "render/tile_bands.h"
#include "gpu/timestamp_pool.h"
#include "render/trace_pipeline.h"

namespace hart {

struct FrameResult {
    Rgba8Image image;
    std::vector<gpu::PixelCost> costs; // one per pixel, row-major, when the variant records them
    double gpuMs = 0.0;                 // timestamps around the whole pass
    double wallMs = 0.0;                // submit to fence, on the host
};

class Renderer {
public:
    // Uploads the scene's objects with their early-out bounds (one per object, computeObjectBounds)
    // and, when bvh is given, its nodes, with the objects in its leaf order. Variants with a BVH
    // traversal need one. Throws std::runtime_error when a buffer exceeds a device limit.
    // The scene must outlive the renderer: its march settings and background are read at every
    // render(), so changing them needs no new renderer. The tiled path's list buffer is kept within
    // tileListBudgetBytes (and maxStorageBufferRange) by tracing in bands of rows (tile_bands.h).
    // csgPruning: whether CSG groups get their pruning grids (accel/csg_pruning.h).
    Renderer(const GpuContext& gpu, const Scene& scene, std::span<const ObjectBound> bounds, const FlatBvh* bvh = nullptr,
             std::uint64_t tileListBudgetBytes = kTileListBudgetBytes, CsgPruning csgPruning = CsgPruning::Grid);

    // Creates the targets and buffers for frames of this size (render() does it too), so that a size
    // beyond a device limit is refused before any frame is drawn. Throws std::runtime_error naming
    // the limit; withCosts includes the per-pixel cost buffer of a counting pass.
    void prepareSize(std::uint32_t width, std::uint32_t height, bool withCosts);

    // Re-reads the scene's objects (bound kinds, colours, ...; same count, same BVH) into the
    // object buffer, keeping the pipelines: `--bounds auto` renders each candidate this way.
    void updateObjects(std::span<const ObjectBound> bounds, const FlatBvh* bvh) { updateObjectBuffer(buffers, scene, bounds, bvh); }

    // A moving scene's CSG leaves to where they are `seconds` into its motion (SceneMotion), for
    // the frames after; nothing for a still scene. Rewrites the leaves' records in place.
    void moveLeaves(double seconds) { moveSceneLeaves(buffers, seconds); }
    bool moves() const { return !buffers.movingLeaves.empty(); }
    std::size_t movingLeafCount() const { return buffers.movingLeaves.size(); }

    // The scene's CSG pruning grids as uploaded, and the host time they took.
    const CsgPruningStats& csgPruningStats() const { return buffers.csgPruning; }
    double csgPruningMs() const { return buffers.csgPruningMs; }
    // Empty, or the line to show when the grids came down from the default because one binding
    // could not hold them (createSceneBuffers): the CLI prints it, the demo prints and shows it.
    std::string csgGridNotice() const;
    // How many descriptors the objects and the BVH nodes are split over (render/storage_chunks.h).
    const StorageChunks& objectChunks() const { return buffers.objectChunks; }
    const StorageChunks& bvhNodeChunks() const { return buffers.bvhNodeChunks; }

    // readImage = false skips copying the image to the host (timed benchmark frames).
    FrameResult render(const Camera& camera, std::uint32_t width, std::uint32_t height, const TraceVariant& variant,
                       bool readImage = true);

    // The image the last render() drew (nullptr before the first), for a caller that shows it (the
    // demo blits it to a window). When render() has returned it holds the frame in
    // kRenderedLayout, last written as a colour attachment and read by a copy; the next render()
    // overwrites it, so the caller's reads must have completed (waited on) before then.
    static constexpr vk::ImageLayout kRenderedLayout = vk::ImageLayout::eTransferSrcOptimal;
    const RenderTarget* renderedTarget() const { return target.get(); }

private:
    const vk::raii::Pipeline& pipeline(const TraceVariant& variant);
    void prepareTileLists(std::uint32_t width, std::uint32_t height);
    void writeDescriptors(const vk::raii::DescriptorSet& set, const GpuBuffer& costs) const;
    void writeTileListDescriptor(const vk::raii::DescriptorSet& set) const;
    void record(vk::CommandBuffer commands, const vk::raii::Pipeline& pipe, const vk::raii::DescriptorSet& set,
                gpu::FrameParams frame, const TraceVariant& variant) const;
    void recordCompute(vk::CommandBuffer commands, const vk::raii::Pipeline& pipe, gpu::FrameParams frame, bool tiled) const;
    void recordReadback(vk::CommandBuffer commands, vk::PipelineStageFlags2 costWriteStage) const;

    const GpuContext& gpu;
    const Scene& scene;
    TraceLayout layout;
    TimestampPool timestamps;
    SceneBuffers buffers;
    GpuBuffer unusedCosts;                 // bound where the variant writes no costs
    std::uint64_t tileListBudget;
    TileBands tileBands;                   // the bands tileLists was made for; count 0: none made
    GpuBuffer tileLists;                   // one band's lists
    GpuBuffer emptyTileLists;              // one list, bound until tileLists is made (and while it is remade)
    const vk::raii::Pipeline* listPassPipeline = nullptr; // in gpu.pipelines, as every pipeline below
    vk::raii::DescriptorPool descriptorPool = nullptr;
    vk::raii::DescriptorSet plainSet = nullptr;
    vk::raii::DescriptorSet costSet = nullptr;
    std::map<TraceVariant, const vk::raii::Pipeline*> pipelines; // the variants asked for, without the store's lock
    std::unique_ptr<RenderTarget> target;
    GpuBuffer readback;
    GpuBuffer costs;
    vk::raii::CommandBuffer commands = nullptr;
    vk::raii::Fence fence = nullptr;
};

} // namespace hart
