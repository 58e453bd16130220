#include "render/renderer.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>
#include <string>

#include "render/camera.h"
#include "gpu/image_barrier.h"
#include "render/scene_buffers.h"

namespace hart {
std::string Renderer::csgGridNotice() const {
    const std::uint32_t asked = scene.csgGridCellsOrDefault();
    if (buffers.csgGridCells == asked) return {};
    return "the CSG pruning grids have " + std::to_string(buffers.csgGridCells) + " cells each, not " + std::to_string(asked) +
           ": one binding of this device holds no more (--csg-cells sets the count)";
}

Renderer::Renderer(const GpuContext& gpuContext, const Scene& sceneToRender, std::span<const ObjectBound> bounds, const FlatBvh* bvh,
                   std::uint64_t tileListBudgetBytes, CsgPruning pruning)
    : gpu(gpuContext), scene(sceneToRender), layout(gpuContext), timestamps(gpuContext),
      tileListBudget(std::min<std::uint64_t>(tileListBudgetBytes, gpuContext.info.maxStorageBufferRange)) {
    buffers = createSceneBuffers(gpu, scene, bounds, bvh, pruning);
    unusedCosts = createHostBuffer(gpu, sizeof(gpu::PixelCost), vk::BufferUsageFlagBits::eStorageBuffer, "an empty cost buffer");
    emptyTileLists = createDeviceBuffer(gpu, sizeof(gpu::GpuTileList), vk::BufferUsageFlagBits::eStorageBuffer, "an empty tile list buffer");

    // Two sets of: objects and BVH nodes (kStorageChunksMax each), costs, CSG programs, CSG grids, tile lists.
    const std::array poolSizes{vk::DescriptorPoolSize{.type = vk::DescriptorType::eStorageBuffer, .descriptorCount = 2 * (3 * gpu::kStorageChunksMax + 4)},
                               vk::DescriptorPoolSize{.type = vk::DescriptorType::eStorageImage, .descriptorCount = 2}};
    descriptorPool = vk::raii::DescriptorPool(gpu.device, vk::DescriptorPoolCreateInfo{
        .flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, .maxSets = 2,
        .poolSizeCount = static_cast<std::uint32_t>(poolSizes.size()), .pPoolSizes = poolSizes.data()});
    const vk::DescriptorSetLayout setLayouts[] = {*layout.setLayout, *layout.setLayout};
    vk::raii::DescriptorSets sets(gpu.device, vk::DescriptorSetAllocateInfo{
        .descriptorPool = *descriptorPool, .descriptorSetCount = 2, .pSetLayouts = setLayouts});
    plainSet = std::move(sets[0]);
    costSet = std::move(sets[1]);
    writeDescriptors(plainSet, unusedCosts);

    vk::raii::CommandBuffers allocated(gpu.device, vk::CommandBufferAllocateInfo{
        .commandPool = *gpu.commandPool, .level = vk::CommandBufferLevel::ePrimary, .commandBufferCount = 1});
    commands = std::move(allocated.front());
    fence = vk::raii::Fence(gpu.device, vk::FenceCreateInfo{});
}

void Renderer::writeDescriptors(const vk::raii::DescriptorSet& set, const GpuBuffer& costBuffer) const {
    const auto objectInfos = chunkDescriptors(buffers.objects, buffers.objectChunks);
    const auto dataInfos = objectDataDescriptors(buffers.objectData, buffers.objectPlan);
    const auto nodeInfos = chunkDescriptors(buffers.bvhNodes, buffers.bvhNodeChunks);
    const vk::DescriptorBufferInfo costInfo{.buffer = *costBuffer.buffer, .offset = 0, .range = VK_WHOLE_SIZE};
    const vk::DescriptorBufferInfo csgInfo{.buffer = *buffers.csgNodes.buffer, .offset = 0, .range = VK_WHOLE_SIZE};
    const vk::DescriptorBufferInfo cellInfo{.buffer = *buffers.csgCells.buffer, .offset = 0, .range = VK_WHOLE_SIZE};
    const std::array writes{
        vk::WriteDescriptorSet{.dstSet = *set, .dstBinding = gpu::kBindingBvhNodes, .descriptorCount = gpu::kStorageChunksMax,
                               .descriptorType = vk::DescriptorType::eStorageBuffer, .pBufferInfo = nodeInfos.data()},
        vk::WriteDescriptorSet{.dstSet = *set, .dstBinding = gpu::kBindingObjects, .descriptorCount = gpu::kStorageChunksMax,
                               .descriptorType = vk::DescriptorType::eStorageBuffer, .pBufferInfo = objectInfos.data()},
        vk::WriteDescriptorSet{.dstSet = *set, .dstBinding = gpu::kBindingObjectData, .descriptorCount = gpu::kStorageChunksMax,
                               .descriptorType = vk::DescriptorType::eStorageBuffer, .pBufferInfo = dataInfos.data()},
        vk::WriteDescriptorSet{.dstSet = *set, .dstBinding = gpu::kBindingPixelCosts, .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eStorageBuffer, .pBufferInfo = &costInfo},
        vk::WriteDescriptorSet{.dstSet = *set, .dstBinding = gpu::kBindingCsgNodes, .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eStorageBuffer, .pBufferInfo = &csgInfo},
        vk::WriteDescriptorSet{.dstSet = *set, .dstBinding = gpu::kBindingCsgCells, .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eStorageBuffer, .pBufferInfo = &cellInfo},
    };
    gpu.device.updateDescriptorSets(writes, {});
    writeTileListDescriptor(set);
}

void Renderer::writeTileListDescriptor(const vk::raii::DescriptorSet& set) const {
    const GpuBuffer& lists = tileBands.count > 0 ? tileLists : emptyTileLists;
    const vk::DescriptorBufferInfo info{.buffer = *lists.buffer, .offset = 0, .range = VK_WHOLE_SIZE};
    gpu.device.updateDescriptorSets(vk::WriteDescriptorSet{.dstSet = *set, .dstBinding = gpu::kBindingTileLists, .descriptorCount = 1,
                                                           .descriptorType = vk::DescriptorType::eStorageBuffer, .pBufferInfo = &info}, {});
}

void Renderer::prepareTileLists(std::uint32_t width, std::uint32_t height) {
    if (!listPassPipeline) listPassPipeline = &tileListPipeline(gpu, layout, buffers.bvh, buffers.objectChunks.bits, buffers.bvhNodeChunks.bits);
    const TileBands bands = planTileBands(width, height, tileListBudget);
    if (bands.bufferBytes == tileBands.bufferBytes && bands.rowsPerBand == tileBands.rowsPerBand) {
        tileBands = bands;
        return;
    }
    checkStorageBufferRange(gpu, bands.bufferBytes, "the tile lists of " + std::to_string(width) + "-pixel-wide rows");
    // The sets point at the empty buffer while the old one is freed before the new one is made
    // (both at once could exceed what the device has), so a failed allocation leaves none dangling.
    tileBands = TileBands{};
    writeTileListDescriptor(plainSet);
    writeTileListDescriptor(costSet);
    tileLists = GpuBuffer{};
    tileLists = createDeviceBuffer(gpu, bands.bufferBytes, vk::BufferUsageFlagBits::eStorageBuffer, "the tile list buffer");
    tileBands = bands;
    writeTileListDescriptor(plainSet);
    writeTileListDescriptor(costSet);
}

void Renderer::prepareSize(std::uint32_t width, std::uint32_t height, bool withCosts) {
    const std::uint64_t pixels = std::uint64_t{width} * height;
    if (!target || target->width != width || target->height != height) {
        target = std::make_unique<RenderTarget>(gpu, width, height);
        readback = createHostBuffer(gpu, pixels * 4, vk::BufferUsageFlagBits::eTransferDst, "the image readback buffer");
        costs = GpuBuffer{};
        // The compute path writes the target as a storage image (in the general layout).
        const vk::DescriptorImageInfo imageInfo{.imageView = *target->view, .imageLayout = vk::ImageLayout::eGeneral};
        for (const vk::raii::DescriptorSet* set : {&plainSet, &costSet}) {
            gpu.device.updateDescriptorSets(vk::WriteDescriptorSet{.dstSet = **set, .dstBinding = gpu::kBindingTraceImage, .descriptorCount = 1,
                                                                   .descriptorType = vk::DescriptorType::eStorageImage, .pImageInfo = &imageInfo}, {});
        }
    }
    if (withCosts && costs.size != pixels * sizeof(gpu::PixelCost)) {
        checkStorageBufferRange(gpu, pixels * sizeof(gpu::PixelCost),
                          "the per-pixel cost buffer at " + std::to_string(width) + "x" + std::to_string(height));
        costs = createHostBuffer(gpu, pixels * sizeof(gpu::PixelCost), vk::BufferUsageFlagBits::eStorageBuffer, "the per-pixel cost buffer");
        writeDescriptors(costSet, costs);
    }
}

const vk::raii::Pipeline& Renderer::pipeline(const TraceVariant& requested) {
    if (requested.traversal != Traversal::Linear && requested.traversal != Traversal::Ray && !buffers.hasBvh) {
        throw std::invalid_argument("Renderer: a BVH traversal needs a BVH");
    }
    TraceVariant variant = requested;
    variant.bvh = buffers.bvh;
    variant.primitiveTypes = buffers.primitiveTypes;
    variant.smallObjectCount = buffers.objectCount <= gpu::kSmallSceneObjectsMax ? buffers.objectCount : 0;
    variant.objectChunkBits = buffers.objectChunks.bits;
    variant.bvhNodeChunkBits = buffers.bvhNodeChunks.bits;
    auto it = pipelines.find(variant);
    if (it == pipelines.end()) it = pipelines.emplace(variant, &tracePipeline(gpu, layout, kColorFormat, variant)).first;
    return *it->second;
}

void Renderer::record(vk::CommandBuffer cmd, const vk::raii::Pipeline& pipe, const vk::raii::DescriptorSet& set,
                      gpu::FrameParams frame, const TraceVariant& variant) const {
    const vk::Extent2D extent{target->width, target->height};
    timestamps.recordStart(cmd);
    if (isComputePath(variant.path)) {
        recordImageBarrier(cmd, *target->image, vk::ImageLayout::eUndefined, vk::ImageLayout::eGeneral, vk::PipelineStageFlagBits2::eTopOfPipe, {},
                     vk::PipelineStageFlagBits2::eComputeShader, vk::AccessFlagBits2::eShaderStorageWrite);
        cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *layout.pipelineLayout, 0, *set, {});
        recordCompute(cmd, pipe, frame, usesTileLists(variant));
        timestamps.recordEnd(cmd);
        recordImageBarrier(cmd, *target->image, vk::ImageLayout::eGeneral, vk::ImageLayout::eTransferSrcOptimal,
                     vk::PipelineStageFlagBits2::eComputeShader, vk::AccessFlagBits2::eShaderStorageWrite, vk::PipelineStageFlagBits2::eCopy,
                     vk::AccessFlagBits2::eTransferRead);
        recordReadback(cmd, vk::PipelineStageFlagBits2::eComputeShader);
        return;
    }
    recordImageBarrier(cmd, *target->image, vk::ImageLayout::eUndefined, vk::ImageLayout::eColorAttachmentOptimal,
                 vk::PipelineStageFlagBits2::eTopOfPipe, {}, vk::PipelineStageFlagBits2::eColorAttachmentOutput,
                 vk::AccessFlagBits2::eColorAttachmentWrite);
    const vk::RenderingAttachmentInfo color{.imageView = *target->view, .imageLayout = vk::ImageLayout::eColorAttachmentOptimal,
                                            .loadOp = vk::AttachmentLoadOp::eDontCare, .storeOp = vk::AttachmentStoreOp::eStore};
    cmd.beginRendering(vk::RenderingInfo{.renderArea = {{0, 0}, extent}, .layerCount = 1, .colorAttachmentCount = 1,
                                         .pColorAttachments = &color});
    cmd.bindPipeline(vk::PipelineBindPoint::eGraphics, *pipe);
    cmd.bindDescriptorSets(vk::PipelineBindPoint::eGraphics, *layout.pipelineLayout, 0, *set, {});
    cmd.pushConstants<gpu::FrameParams>(*layout.pipelineLayout, kTraceStages, 0, frame);
    cmd.setViewport(0, vk::Viewport{0.0f, 0.0f, static_cast<float>(extent.width), static_cast<float>(extent.height), 0.0f, 1.0f});
    cmd.setScissor(0, vk::Rect2D{{0, 0}, extent});
    cmd.draw(3, 1, 0, 0);
    cmd.endRendering();
    timestamps.recordEnd(cmd);

    recordImageBarrier(cmd, *target->image, vk::ImageLayout::eColorAttachmentOptimal, vk::ImageLayout::eTransferSrcOptimal,
                 vk::PipelineStageFlagBits2::eColorAttachmentOutput, vk::AccessFlagBits2::eColorAttachmentWrite,
                 vk::PipelineStageFlagBits2::eCopy, vk::AccessFlagBits2::eTransferRead);
    recordReadback(cmd, vk::PipelineStageFlagBits2::eFragmentShader);
}

// The compute paths, band by band (one band of the whole image untiled): the tiled path's list
// pass writes the band's lists, its trace pass reads them, and the next band's list pass waits
// for those reads before overwriting them.
void Renderer::recordCompute(vk::CommandBuffer cmd, const vk::raii::Pipeline& pipe, gpu::FrameParams frame, bool tiled) const {
    const std::uint32_t width = target->width, height = target->height;
    const std::uint32_t rowsPerBand = tiled ? tileBands.rowsPerBand : height;
    const auto groups = [](std::uint32_t n, std::uint32_t perGroup) { return (n + perGroup - 1) / perGroup; };
    const auto storageBarrier = [&](vk::AccessFlags2 src, vk::AccessFlags2 dst) {
        const vk::MemoryBarrier2 barrier{.srcStageMask = vk::PipelineStageFlagBits2::eComputeShader, .srcAccessMask = src,
                                         .dstStageMask = vk::PipelineStageFlagBits2::eComputeShader, .dstAccessMask = dst};
        cmd.pipelineBarrier2(vk::DependencyInfo{.memoryBarrierCount = 1, .pMemoryBarriers = &barrier});
    };
    for (std::uint32_t first = 0; first < height; first += rowsPerBand) {
        const std::uint32_t rows = std::min(rowsPerBand, height - first);
        frame.band = glm::uvec4(first, first + rows, 0, 0);
        if (tiled) {
            if (first > 0) storageBarrier(vk::AccessFlagBits2::eShaderStorageRead, vk::AccessFlagBits2::eShaderStorageWrite);
            cmd.bindPipeline(vk::PipelineBindPoint::eCompute, **listPassPipeline);
            cmd.pushConstants<gpu::FrameParams>(*layout.pipelineLayout, kTraceStages, 0, frame);
            const std::uint32_t tileColumns = groups(width, gpu::kTileListTileSize), tileRows = groups(rows, gpu::kTileListTileSize);
            cmd.dispatch(groups(tileColumns, gpu::kTileListGroupWidth), groups(tileRows, gpu::kTileListGroupHeight), 1);
            storageBarrier(vk::AccessFlagBits2::eShaderStorageWrite, vk::AccessFlagBits2::eShaderStorageRead);
        }
        cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipe);
        cmd.pushConstants<gpu::FrameParams>(*layout.pipelineLayout, kTraceStages, 0, frame);
        // Tiled: one workgroup per kTiledBlockSize^2 block, several pixels per invocation (trace.comp).
        const std::uint32_t pixelsPerGroup = tiled ? gpu::kTiledBlockSize : gpu::kTraceTileSize;
        cmd.dispatch(groups(width, pixelsPerGroup), groups(rows, pixelsPerGroup), 1);
    }
}

void Renderer::recordReadback(vk::CommandBuffer cmd, vk::PipelineStageFlags2 costWriteStage) const {
    const vk::BufferImageCopy region{.imageSubresource = {vk::ImageAspectFlagBits::eColor, 0, 0, 1},
                                     .imageExtent = {target->width, target->height, 1}};
    cmd.copyImageToBuffer(*target->image, vk::ImageLayout::eTransferSrcOptimal, *readback.buffer, region);
    // Make the copy and the shader's cost writes visible to the host.
    recordHostReadBarrier(cmd, vk::PipelineStageFlagBits2::eCopy | costWriteStage,
                          vk::AccessFlagBits2::eTransferWrite | vk::AccessFlagBits2::eShaderStorageWrite);
}

FrameResult Renderer::render(const Camera& camera, std::uint32_t width, std::uint32_t height, const TraceVariant& variant,
                             bool readImage) {
    if (variant.recordCost && variant.trivial != TrivialPass::None) {
        throw std::logic_error("a trivial pass records no costs: it traces nothing to count");
    }
    prepareSize(width, height, variant.recordCost);
    if (usesTileLists(variant)) prepareTileLists(width, height);
    const vk::raii::Pipeline& pipe = pipeline(variant);
    const gpu::FrameParams frame = makeFrameParams(scene, camera, width, height);

    commands.reset();
    commands.begin(vk::CommandBufferBeginInfo{.flags = vk::CommandBufferUsageFlagBits::eOneTimeSubmit});
    record(*commands, pipe, variant.recordCost ? costSet : plainSet, frame, variant);
    commands.end();

    gpu.device.resetFences(*fence);
    const auto start = std::chrono::steady_clock::now();
    gpu.submitAndWait(commands, fence, "a frame");
    const auto end = std::chrono::steady_clock::now();

    FrameResult result;
    result.gpuMs = timestamps.elapsedMs();
    result.wallMs = std::chrono::duration<double, std::milli>(end - start).count();
    if (readImage) {
        result.image.width = width;
        result.image.height = height;
        const auto pixels = readback.view<std::uint8_t>();
        result.image.pixels.assign(pixels.begin(), pixels.end());
    }
    if (variant.recordCost) {
        const auto c = costs.view<gpu::PixelCost>();
        result.costs.assign(c.begin(), c.end());
    }
    return result;
}

} // namespace hart
