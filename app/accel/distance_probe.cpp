#include "accel/distance_probe.h"

#include <array>
#include <cstring>

#include "shaders/gpu_types.h"
#include "accel/scene_gpu.h"
#include "shaders/probe_comp.spv.h"

namespace hart {
namespace {
constexpr std::uint32_t kProbeGroupSize = 64; // local_size_x in probe.comp
} // namespace

DistanceProbe::DistanceProbe(const GpuContext& gpuContext) : gpu(gpuContext) {
    const std::array bindings{
        vk::DescriptorSetLayoutBinding{.binding = gpu::kBindingProbePoints, .descriptorType = vk::DescriptorType::eStorageBuffer,
                                       .descriptorCount = 1, .stageFlags = vk::ShaderStageFlagBits::eCompute},
        vk::DescriptorSetLayoutBinding{.binding = gpu::kBindingProbeDistances, .descriptorType = vk::DescriptorType::eStorageBuffer,
                                       .descriptorCount = 1, .stageFlags = vk::ShaderStageFlagBits::eCompute},
    };
    setLayout = vk::raii::DescriptorSetLayout(gpu.device, vk::DescriptorSetLayoutCreateInfo{
        .bindingCount = static_cast<std::uint32_t>(bindings.size()), .pBindings = bindings.data()});
    const vk::PushConstantRange push{.stageFlags = vk::ShaderStageFlagBits::eCompute, .offset = 0, .size = sizeof(gpu::ProbeParams)};
    const vk::DescriptorSetLayout layouts[] = {*setLayout};
    pipelineLayout = vk::raii::PipelineLayout(gpu.device, vk::PipelineLayoutCreateInfo{
        .setLayoutCount = 1, .pSetLayouts = layouts, .pushConstantRangeCount = 1, .pPushConstantRanges = &push});
    // Made once per device (every probe's layout is defined alike): numerical bounds make a probe per scene.
    pipeline = &gpu.pipelines->get("distance_probe", [&] {
        const vk::raii::ShaderModule module(gpu.device, vk::ShaderModuleCreateInfo{.codeSize = sizeof(probe_comp_spv), .pCode = probe_comp_spv});
        return vk::raii::Pipeline(gpu.device, nullptr, vk::ComputePipelineCreateInfo{
            .stage = {.stage = vk::ShaderStageFlagBits::eCompute, .module = *module, .pName = "main"}, .layout = *pipelineLayout});
    });

    const vk::DescriptorPoolSize poolSize{.type = vk::DescriptorType::eStorageBuffer, .descriptorCount = 2};
    descriptorPool = vk::raii::DescriptorPool(gpu.device, vk::DescriptorPoolCreateInfo{
        .flags = vk::DescriptorPoolCreateFlagBits::eFreeDescriptorSet, .maxSets = 1, .poolSizeCount = 1, .pPoolSizes = &poolSize});
    vk::raii::DescriptorSets sets(gpu.device, vk::DescriptorSetAllocateInfo{
        .descriptorPool = *descriptorPool, .descriptorSetCount = 1, .pSetLayouts = layouts});
    set = std::move(sets.front());
}

void DistanceProbe::reserve(std::size_t pointCount) {
    if (pointCount <= capacity) return;
    capacity = std::max<std::size_t>(pointCount, 4096);
    points = createHostBuffer(gpu, capacity * sizeof(glm::vec4), vk::BufferUsageFlagBits::eStorageBuffer, "probe points");
    distances = createHostBuffer(gpu, capacity * sizeof(float), vk::BufferUsageFlagBits::eStorageBuffer, "probe distances");
    const vk::DescriptorBufferInfo pointInfo{.buffer = *points.buffer, .offset = 0, .range = VK_WHOLE_SIZE};
    const vk::DescriptorBufferInfo distanceInfo{.buffer = *distances.buffer, .offset = 0, .range = VK_WHOLE_SIZE};
    const std::array writes{
        vk::WriteDescriptorSet{.dstSet = *set, .dstBinding = gpu::kBindingProbePoints, .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eStorageBuffer, .pBufferInfo = &pointInfo},
        vk::WriteDescriptorSet{.dstSet = *set, .dstBinding = gpu::kBindingProbeDistances, .descriptorCount = 1,
                               .descriptorType = vk::DescriptorType::eStorageBuffer, .pBufferInfo = &distanceInfo},
    };
    gpu.device.updateDescriptorSets(writes, {});
}

std::vector<float> DistanceProbe::primitiveDistances(PrimitiveType type, std::span<const float> params,
                                                     std::span<const glm::vec3> query) {
    if (query.empty()) return {};
    reserve(query.size());
    auto* mapped = static_cast<glm::vec4*>(points.mapped);
    for (std::size_t i = 0; i < query.size(); ++i) mapped[i] = glm::vec4(query[i], 0.0f);

    const PackedParams packed = packPrimitiveParams(type, params);
    const gpu::ProbeParams push{.params0 = packed.a, .params1 = packed.b,
                                .count = glm::uvec4(static_cast<std::uint32_t>(query.size()), static_cast<std::uint32_t>(type), 0, 0)};
    const auto groups = static_cast<std::uint32_t>((query.size() + kProbeGroupSize - 1) / kProbeGroupSize);
    gpu.submitAndWait("a distance probe", [&](vk::CommandBuffer cmd) {
        cmd.bindPipeline(vk::PipelineBindPoint::eCompute, **pipeline);
        cmd.bindDescriptorSets(vk::PipelineBindPoint::eCompute, *pipelineLayout, 0, *set, {});
        cmd.pushConstants<gpu::ProbeParams>(*pipelineLayout, vk::ShaderStageFlagBits::eCompute, 0, push);
        cmd.dispatch(groups, 1, 1);
        recordHostReadBarrier(cmd, vk::PipelineStageFlagBits2::eComputeShader, vk::AccessFlagBits2::eShaderStorageWrite);
    });
    const auto* out = static_cast<const float*>(distances.mapped);
    return std::vector<float>(out, out + query.size());
}

} // namespace hart
