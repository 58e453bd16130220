#include "render/scene_probe.h"

#include <array>
#include <span>
#include <string>

#include "shaders/scene_probe_comp.spv.h"
#include "shaders/scene_probe_comp_split.spv.h"

namespace hart {
namespace {

constexpr std::uint32_t kGroupSize = 64; // local_size_x in scene_probe.comp

vk::DescriptorSetLayoutBinding storageBinding(std::uint32_t binding, std::uint32_t count = 1) {
    return {.binding = binding, .descriptorType = vk::DescriptorType::eStorageBuffer, .descriptorCount = count,
            .stageFlags = vk::ShaderStageFlagBits::eCompute};
}

vk::WriteDescriptorSet storageWrite(const vk::raii::DescriptorSet& set, std::uint32_t binding, std::span<const vk::DescriptorBufferInfo> infos) {
    return {.dstSet = *set, .dstBinding = binding, .descriptorCount = static_cast<std::uint32_t>(infos.size()),
            .descriptorType = vk::DescriptorType::eStorageBuffer, .pBufferInfo = infos.data()};
}

} // namespace

SceneProbe::SceneProbe(const GpuContext& gpuContext, const PreparedScene& prepared)
    : gpu(gpuContext), boundThreshold(prepared.scene.march.boundThreshold),
      buffers(createSceneBuffers(gpuContext, prepared.scene, prepared.bounds, prepared.bvh ? &*prepared.bvh : nullptr, prepared.csgPruning)) {
    const std::array bindings{storageBinding(gpu::kBindingObjects, gpu::kStorageChunksMax), storageBinding(gpu::kBindingObjectData, gpu::kStorageChunksMax),
                              storageBinding(gpu::kBindingBvhNodes, gpu::kStorageChunksMax),
                              storageBinding(gpu::kBindingCsgNodes), storageBinding(gpu::kBindingCsgCells), storageBinding(gpu::kBindingScenePoints),
                              storageBinding(gpu::kBindingSceneDistances)};
    setLayout = vk::raii::DescriptorSetLayout(gpu.device, vk::DescriptorSetLayoutCreateInfo{
        .bindingCount = static_cast<std::uint32_t>(bindings.size()), .pBindings = bindings.data()});
    const vk::PushConstantRange push{.stageFlags = vk::ShaderStageFlagBits::eCompute, .offset = 0, .size = sizeof(gpu::SceneProbeParams)};
    const vk::DescriptorSetLayout layouts[] = {*setLayout};
    pipelineLayout = vk::raii::PipelineLayout(gpu.device, vk::PipelineLayoutCreateInfo{
        .setLayoutCount = 1, .pSetLayouts = layouts, .pushConstantRangeCount = 1, .pPushConstantRanges = &push});
    const vk::DescriptorPoolSize poolSize{.type = vk::DescriptorType::eStorageBuffer, .descriptorCount = 3 * gpu::kStorageChunksMax + 4};
    descriptorPool = vk::raii::DescriptorPool(gpu.device, vk::DescriptorPoolCreateInfo{
        .flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, .maxSets = 1, .poolSizeCount = 1, .pPoolSizes = &poolSize});
    vk::raii::DescriptorSets sets(gpu.device, vk::DescriptorSetAllocateInfo{
        .descriptorPool = *descriptorPool, .descriptorSetCount = 1, .pSetLayouts = layouts});
    set = std::move(sets.front());
}

const vk::raii::Pipeline& SceneProbe::pipeline(Traversal traversal) {
    auto it = pipelines.find(traversal);
    if (it != pipelines.end()) return *it->second;
    // The same query code as the trace pass, specialized the same way.
    const std::array<std::uint32_t, 4> specData{static_cast<std::uint32_t>(traversal), static_cast<std::uint32_t>(buffers.bvh),
                                                buffers.objectChunks.bits, buffers.bvhNodeChunks.bits};
    const std::array specEntries{
        vk::SpecializationMapEntry{.constantID = gpu::kSpecTraversal, .offset = 0, .size = sizeof(std::uint32_t)},
        vk::SpecializationMapEntry{.constantID = gpu::kSpecBvhKind, .offset = 4, .size = sizeof(std::uint32_t)},
        vk::SpecializationMapEntry{.constantID = gpu::kSpecObjectChunkBits, .offset = 8, .size = sizeof(std::uint32_t)},
        vk::SpecializationMapEntry{.constantID = gpu::kSpecBvhNodeChunkBits, .offset = 12, .size = sizeof(std::uint32_t)},
    };
    const vk::SpecializationInfo specInfo{.mapEntryCount = static_cast<std::uint32_t>(specEntries.size()), .pMapEntries = specEntries.data(),
                                          .dataSize = sizeof(specData), .pData = specData.data()};
    // Made once per device (every probe's layout is defined alike), as the trace pipelines are.
    const std::string key = pipelineKey("scene_probe", {specData[0], specData[1], specData[2], specData[3]});
    const vk::raii::Pipeline& made = gpu.pipelines->get(key, [&] {
        const std::span<const std::uint32_t> spirv =
            storageBuild(buffers.objectChunks.bits, buffers.bvhNodeChunks.bits, scene_probe_comp_spv, scene_probe_comp_split_spv);
        const vk::raii::ShaderModule module(gpu.device, vk::ShaderModuleCreateInfo{.codeSize = spirv.size_bytes(), .pCode = spirv.data()});
        return vk::raii::Pipeline(gpu.device, nullptr, vk::ComputePipelineCreateInfo{
            .stage = {.stage = vk::ShaderStageFlagBits::eCompute, .module = *module, .pName = "main", .pSpecializationInfo = &specInfo},
            .layout = *pipelineLayout});
    });
    return *pipelines.emplace(traversal, &made).first->second;
}

std::vector<float> SceneProbe::distances(std::span<const glm::vec3> query, Traversal traversal) {
    if (query.empty()) return {};
    if (traversal == Traversal::Ray) throw std::invalid_argument("SceneProbe: ray culling is a march, not a distance query");
    if (traversal != Traversal::Linear && !buffers.hasBvh) throw std::invalid_argument("SceneProbe: a BVH traversal needs a BVH");
    if (query.size() > capacity) {
        capacity = query.size();
        points = createHostBuffer(gpu, capacity * sizeof(glm::vec4), vk::BufferUsageFlagBits::eStorageBuffer, "scene probe points");
        results = createHostBuffer(gpu, capacity * sizeof(float), vk::BufferUsageFlagBits::eStorageBuffer, "scene probe distances");
        const auto objectInfos = chunkDescriptors(buffers.objects, buffers.objectChunks);
        const auto dataInfos = objectDataDescriptors(buffers.objectData, buffers.objectPlan);
        const auto nodeInfos = chunkDescriptors(buffers.bvhNodes, buffers.bvhNodeChunks);
        const vk::DescriptorBufferInfo csgInfo{.buffer = *buffers.csgNodes.buffer, .offset = 0, .range = VK_WHOLE_SIZE};
        const vk::DescriptorBufferInfo cellInfo{.buffer = *buffers.csgCells.buffer, .offset = 0, .range = VK_WHOLE_SIZE};
        const vk::DescriptorBufferInfo pointInfo{.buffer = *points.buffer, .offset = 0, .range = VK_WHOLE_SIZE};
        const vk::DescriptorBufferInfo resultInfo{.buffer = *results.buffer, .offset = 0, .range = VK_WHOLE_SIZE};
        const std::array writes{storageWrite(set, gpu::kBindingObjects, objectInfos), storageWrite(set, gpu::kBindingObjectData, dataInfos),
                                storageWrite(set, gpu::kBindingBvhNodes, nodeInfos),
                                storageWrite(set, gpu::kBindingCsgNodes, {&csgInfo, 1}), storageWrite(set, gpu::kBindingCsgCells, {&cellInfo, 1}),
                                storageWrite(set, gpu::kBindingScenePoints, {&pointInfo, 1}),
                                storageWrite(set, gpu::kBindingSceneDistances, {&resultInfo, 1})};
        gpu.device.updateDescriptorSets(writes, {});
    }
    auto* mapped = static_cast<glm::vec4*>(points.mapped);
    for (std::size_t i = 0; i < query.size(); ++i) mapped[i] = glm::vec4(query[i], 0.0f);
    const gpu::SceneProbeParams push{.counts = glm::uvec4(static_cast<std::uint32_t>(query.size()), buffers.objectCount, 0, 0),
                                     .march = glm::vec4(0.0f, 0.0f, boundThreshold, 0.0f)};
    const vk::raii::Pipeline& pipe = pipeline(traversal);
    gpu.submitAndWait("a scene-distance probe", [&](vk::CommandBuffer cmd) {
        cmd.bindPipeline(vk::PipelineBindPoint::eCompute, *pipe);
        cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *pipelineLayout, 0, *set, {});
        cmd.pushConstants<gpu::SceneProbeParams>(*pipelineLayout, vk::ShaderStageFlagBits::eCompute, 0, push);
        cmd.dispatch(static_cast<std::uint32_t>((query.size() + kGroupSize - 1) / kGroupSize), 1, 1);
        recordHostReadBarrier(cmd, vk::PipelineStageFlagBits2::eComputeShader, vk::AccessFlagBits2::eShaderStorageWrite);
    });
    const auto* out = static_cast<const float*>(results.mapped);
    return std::vector<float>(out, out + query.size());
}

} // namespace hart
