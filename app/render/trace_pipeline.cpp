#include "render/trace_pipeline.h"

#include <array>
#include <span>
#include <stdexcept>
#include <string>

#include "render/storage_chunks.h"
#include "shaders/fullscreen_vert.spv.h"
#include "shaders/tile_lists_comp.spv.h"
#include "shaders/tile_lists_comp_split.spv.h"
#include "shaders/trace_comp.spv.h"
#include "shaders/trace_comp_split.spv.h"
#include "shaders/trace_frag.spv.h"
#include "shaders/trace_frag_split.spv.h"

namespace hart {
namespace {

vk::raii::ShaderModule shaderModule(const GpuContext& gpu, std::span<const std::uint32_t> spirv) {
    return vk::raii::ShaderModule(gpu.device, vk::ShaderModuleCreateInfo{.codeSize = spirv.size_bytes(), .pCode = spirv.data()});
}

} // namespace

TraceLayout::TraceLayout(const GpuContext& gpu) {
    const std::array bindings{
        vk::DescriptorSetLayoutBinding{.binding = gpu::kBindingObjects, .descriptorType = vk::DescriptorType::eStorageBuffer,
                                       .descriptorCount = gpu::kStorageChunksMax, .stageFlags = kTraceStages},
        vk::DescriptorSetLayoutBinding{.binding = gpu::kBindingObjectData, .descriptorType = vk::DescriptorType::eStorageBuffer,
                                       .descriptorCount = gpu::kStorageChunksMax, .stageFlags = kTraceStages},
        vk::DescriptorSetLayoutBinding{.binding = gpu::kBindingPixelCosts, .descriptorType = vk::DescriptorType::eStorageBuffer,
                                       .descriptorCount = 1, .stageFlags = kTraceStages},
        vk::DescriptorSetLayoutBinding{.binding = gpu::kBindingBvhNodes, .descriptorType = vk::DescriptorType::eStorageBuffer,
                                       .descriptorCount = gpu::kStorageChunksMax, .stageFlags = kTraceStages},
        vk::DescriptorSetLayoutBinding{.binding = gpu::kBindingCsgNodes, .descriptorType = vk::DescriptorType::eStorageBuffer,
                                       .descriptorCount = 1, .stageFlags = kTraceStages},
        vk::DescriptorSetLayoutBinding{.binding = gpu::kBindingCsgCells, .descriptorType = vk::DescriptorType::eStorageBuffer,
                                       .descriptorCount = 1, .stageFlags = kTraceStages},
        vk::DescriptorSetLayoutBinding{.binding = gpu::kBindingTraceImage, .descriptorType = vk::DescriptorType::eStorageImage,
                                       .descriptorCount = 1, .stageFlags = vk::ShaderStageFlagBits::eCompute},
        vk::DescriptorSetLayoutBinding{.binding = gpu::kBindingTileLists, .descriptorType = vk::DescriptorType::eStorageBuffer,
                                       .descriptorCount = 1, .stageFlags = vk::ShaderStageFlagBits::eCompute},
    };
    setLayout = vk::raii::DescriptorSetLayout(gpu.device, vk::DescriptorSetLayoutCreateInfo{
        .bindingCount = static_cast<std::uint32_t>(bindings.size()), .pBindings = bindings.data()});
    const vk::PushConstantRange push{.stageFlags = kTraceStages, .offset = 0, .size = sizeof(gpu::FrameParams)};
    const vk::DescriptorSetLayout setLayouts[] = {*setLayout};
    pipelineLayout = vk::raii::PipelineLayout(gpu.device, vk::PipelineLayoutCreateInfo{
        .setLayoutCount = 1, .pSetLayouts = setLayouts, .pushConstantRangeCount = 1, .pPushConstantRanges = &push});
}

namespace {

vk::raii::Pipeline createTracePipeline(const GpuContext& gpu, const TraceLayout& layout, vk::Format colorFormat,
                                       const TraceVariant& variant) {
    struct SpecData {
        std::uint32_t shading;
        vk::Bool32 recordCost;
        std::uint32_t traversal;
        std::uint32_t bvh;
        vk::Bool32 tileCull;
        std::uint32_t trivial;
        std::uint32_t primitiveTypes;
        std::uint32_t smallObjectCount;
        std::uint32_t objectChunkBits;
        std::uint32_t bvhNodeChunkBits;
    } const specData{static_cast<std::uint32_t>(variant.shading), variant.recordCost ? VK_TRUE : VK_FALSE,
                     static_cast<std::uint32_t>(variant.traversal), static_cast<std::uint32_t>(variant.bvh),
                     usesTileLists(variant) ? VK_TRUE : VK_FALSE, static_cast<std::uint32_t>(variant.trivial),
                     variant.primitiveTypes, variant.smallObjectCount, variant.objectChunkBits, variant.bvhNodeChunkBits};
    const std::array specEntries{
        vk::SpecializationMapEntry{.constantID = gpu::kSpecShading, .offset = offsetof(SpecData, shading), .size = sizeof(std::uint32_t)},
        vk::SpecializationMapEntry{.constantID = gpu::kSpecRecordCost, .offset = offsetof(SpecData, recordCost), .size = sizeof(vk::Bool32)},
        vk::SpecializationMapEntry{.constantID = gpu::kSpecTraversal, .offset = offsetof(SpecData, traversal), .size = sizeof(std::uint32_t)},
        vk::SpecializationMapEntry{.constantID = gpu::kSpecBvhKind, .offset = offsetof(SpecData, bvh), .size = sizeof(std::uint32_t)},
        vk::SpecializationMapEntry{.constantID = gpu::kSpecTileCull, .offset = offsetof(SpecData, tileCull), .size = sizeof(vk::Bool32)},
        vk::SpecializationMapEntry{.constantID = gpu::kSpecTrivialPass, .offset = offsetof(SpecData, trivial), .size = sizeof(std::uint32_t)},
        vk::SpecializationMapEntry{.constantID = gpu::kSpecPrimitiveTypes, .offset = offsetof(SpecData, primitiveTypes), .size = sizeof(std::uint32_t)},
        vk::SpecializationMapEntry{.constantID = gpu::kSpecSmallObjectCount, .offset = offsetof(SpecData, smallObjectCount), .size = sizeof(std::uint32_t)},
        vk::SpecializationMapEntry{.constantID = gpu::kSpecObjectChunkBits, .offset = offsetof(SpecData, objectChunkBits), .size = sizeof(std::uint32_t)},
        vk::SpecializationMapEntry{.constantID = gpu::kSpecBvhNodeChunkBits, .offset = offsetof(SpecData, bvhNodeChunkBits), .size = sizeof(std::uint32_t)},
    };
    const vk::SpecializationInfo specInfo{.mapEntryCount = static_cast<std::uint32_t>(specEntries.size()),
                                          .pMapEntries = specEntries.data(), .dataSize = sizeof(specData), .pData = &specData};
    if (isComputePath(variant.path)) {
        if (!gpu.info.computeSubgroupBallotVote) {
            throw std::runtime_error("--path " + std::string(optionName(variant.path)) + ": " + gpu.info.name +
                                     " lacks subgroup ballot and vote in compute shaders, which the compute paths use; use --path fragment");
        }
        const vk::raii::ShaderModule compute =
            shaderModule(gpu, storageBuild(variant.objectChunkBits, variant.bvhNodeChunkBits, trace_comp_spv, trace_comp_split_spv));
        return vk::raii::Pipeline(gpu.device, nullptr, vk::ComputePipelineCreateInfo{
            .stage = {.stage = vk::ShaderStageFlagBits::eCompute, .module = *compute, .pName = "main", .pSpecializationInfo = &specInfo},
            .layout = *layout.pipelineLayout});
    }
    const vk::raii::ShaderModule vertex = shaderModule(gpu, fullscreen_vert_spv);
    const vk::raii::ShaderModule fragment =
        shaderModule(gpu, storageBuild(variant.objectChunkBits, variant.bvhNodeChunkBits, trace_frag_spv, trace_frag_split_spv));
    const std::array stages{
        vk::PipelineShaderStageCreateInfo{.stage = vk::ShaderStageFlagBits::eVertex, .module = *vertex, .pName = "main"},
        vk::PipelineShaderStageCreateInfo{.stage = vk::ShaderStageFlagBits::eFragment, .module = *fragment, .pName = "main",
                                          .pSpecializationInfo = &specInfo},
    };

    const vk::PipelineVertexInputStateCreateInfo vertexInput{};
    const vk::PipelineInputAssemblyStateCreateInfo inputAssembly{.topology = vk::PrimitiveTopology::eTriangleList};
    const vk::PipelineViewportStateCreateInfo viewport{.viewportCount = 1, .scissorCount = 1};
    const vk::PipelineRasterizationStateCreateInfo raster{.polygonMode = vk::PolygonMode::eFill, .cullMode = vk::CullModeFlagBits::eNone,
                                                          .frontFace = vk::FrontFace::eCounterClockwise, .lineWidth = 1.0f};
    const vk::PipelineMultisampleStateCreateInfo multisample{.rasterizationSamples = vk::SampleCountFlagBits::e1};
    const vk::PipelineColorBlendAttachmentState blendAttachment{
        .colorWriteMask = vk::ColorComponentFlagBits::eR | vk::ColorComponentFlagBits::eG | vk::ColorComponentFlagBits::eB |
                          vk::ColorComponentFlagBits::eA};
    const vk::PipelineColorBlendStateCreateInfo blend{.attachmentCount = 1, .pAttachments = &blendAttachment};
    const std::array dynamicStates{vk::DynamicState::eViewport, vk::DynamicState::eScissor};
    const vk::PipelineDynamicStateCreateInfo dynamic{.dynamicStateCount = static_cast<std::uint32_t>(dynamicStates.size()),
                                                     .pDynamicStates = dynamicStates.data()};
    const vk::PipelineRenderingCreateInfo rendering{.colorAttachmentCount = 1, .pColorAttachmentFormats = &colorFormat};

    return vk::raii::Pipeline(gpu.device, nullptr, vk::GraphicsPipelineCreateInfo{
        .pNext = &rendering,
        .stageCount = static_cast<std::uint32_t>(stages.size()),
        .pStages = stages.data(),
        .pVertexInputState = &vertexInput,
        .pInputAssemblyState = &inputAssembly,
        .pViewportState = &viewport,
        .pRasterizationState = &raster,
        .pMultisampleState = &multisample,
        .pColorBlendState = &blend,
        .pDynamicState = &dynamic,
        .layout = *layout.pipelineLayout});
}

vk::raii::Pipeline createTileListPipeline(const GpuContext& gpu, const TraceLayout& layout, BvhKind bvh, std::uint32_t objectChunkBits,
                                          std::uint32_t bvhNodeChunkBits) {
    const std::array<std::uint32_t, 3> specData{static_cast<std::uint32_t>(bvh), objectChunkBits, bvhNodeChunkBits};
    const std::array specEntries{
        vk::SpecializationMapEntry{.constantID = gpu::kSpecBvhKind, .offset = 0, .size = sizeof(std::uint32_t)},
        vk::SpecializationMapEntry{.constantID = gpu::kSpecObjectChunkBits, .offset = 4, .size = sizeof(std::uint32_t)},
        vk::SpecializationMapEntry{.constantID = gpu::kSpecBvhNodeChunkBits, .offset = 8, .size = sizeof(std::uint32_t)},
    };
    const vk::SpecializationInfo specInfo{.mapEntryCount = static_cast<std::uint32_t>(specEntries.size()), .pMapEntries = specEntries.data(),
                                          .dataSize = sizeof(specData), .pData = specData.data()};
    const vk::raii::ShaderModule compute =
        shaderModule(gpu, storageBuild(objectChunkBits, bvhNodeChunkBits, tile_lists_comp_spv, tile_lists_comp_split_spv));
    return vk::raii::Pipeline(gpu.device, nullptr, vk::ComputePipelineCreateInfo{
        .stage = {.stage = vk::ShaderStageFlagBits::eCompute, .module = *compute, .pName = "main", .pSpecializationInfo = &specInfo},
        .layout = *layout.pipelineLayout});
}

} // namespace

// Every field of the variant is in the key: a new one must be added to it.
static_assert(sizeof(TraceVariant) == 10 * sizeof(std::uint32_t), "a field added to TraceVariant goes into tracePipeline's key");

const vk::raii::Pipeline& tracePipeline(const GpuContext& gpu, const TraceLayout& layout, vk::Format colorFormat,
                                        const TraceVariant& v) {
    const std::string key = pipelineKey("trace", {static_cast<std::uint32_t>(colorFormat), static_cast<std::uint32_t>(v.shading), v.recordCost,
                                                  static_cast<std::uint32_t>(v.traversal), static_cast<std::uint32_t>(v.bvh),
                                                  static_cast<std::uint32_t>(v.path), static_cast<std::uint32_t>(v.trivial), v.primitiveTypes,
                                                  v.smallObjectCount, v.objectChunkBits, v.bvhNodeChunkBits});
    return gpu.pipelines->get(key, [&] { return createTracePipeline(gpu, layout, colorFormat, v); });
}

const vk::raii::Pipeline& tileListPipeline(const GpuContext& gpu, const TraceLayout& layout, BvhKind bvh, std::uint32_t objectChunkBits,
                                           std::uint32_t bvhNodeChunkBits) {
    const std::string key = pipelineKey("tile_lists", {static_cast<std::uint32_t>(bvh), objectChunkBits, bvhNodeChunkBits});
    return gpu.pipelines->get(key, [&] { return createTileListPipeline(gpu, layout, bvh, objectChunkBits, bvhNodeChunkBits); });
}

TracePath chooseTracePath(Traversal traversal, std::size_t objectCount) {
    return traversal == Traversal::Ray && objectCount >= kTiledPathMinObjects ? TracePath::Tiled : TracePath::Fragment;
}

TracePath chooseTracePath(const DeviceInfo& device, Traversal traversal, std::size_t objectCount) {
    const TracePath path = chooseTracePath(traversal, objectCount);
    return isComputePath(path) && !device.computeSubgroupBallotVote ? TracePath::Fragment : path;
}

TracePath resolveTracePath(const std::string& name, Traversal traversal, std::size_t objectCount, const std::string& flag) {
    if (name == "auto") return chooseTracePath(traversal, objectCount);
    return parseOption<TracePath>(name, flag);
}

} // namespace hart
