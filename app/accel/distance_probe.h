// Asks the device for distances: runs shaders/probe.comp, which includes the renderer's own
// distance functions, over a batch of points. The host's only way to evaluate an SDF.
#pragma once

#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/gpu_buffer.h"
#include "gpu/gpu_context.h"
#include "scene/primitive_table.h"

namespace hart {

class DistanceProbe {
public:
    explicit DistanceProbe(const GpuContext& gpu);

    // Object-space distance of one primitive (scene-file params) at every point.
    std::vector<float> primitiveDistances(PrimitiveType type, std::span<const float> params, std::span<const glm::vec3> points);

private:
    void reserve(std::size_t pointCount);

    const GpuContext& gpu;
    vk::raii::DescriptorSetLayout setLayout = nullptr;
    vk::raii::PipelineLayout pipelineLayout = nullptr;
    const vk::raii::Pipeline* pipeline = nullptr; // in gpu.pipelines
    vk::raii::DescriptorPool descriptorPool = nullptr;
    vk::raii::DescriptorSet set = nullptr;
    std::size_t capacity = 0;
    GpuBuffer points;
    GpuBuffer distances;
};

} // namespace hart
