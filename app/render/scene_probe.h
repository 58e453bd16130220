// Asks the device for scene distances exactly as the march computes them (brute force, or the
// BVH with either traversal), at points the host chooses: how BVH tests check the real shaders.
#pragma once

#include <map>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/gpu_buffer.h"
#include "render/scene_buffers.h"
#include "render/scene_setup.h"

namespace hart {

class SceneProbe {
public:
    SceneProbe(const GpuContext& gpu, const PreparedScene& prepared);

    // A moving scene's leaves to where they are `seconds` into its motion, for the queries after.
    void moveLeaves(double seconds) { moveSceneLeaves(buffers, seconds); }

    // Traversal::Paper and Pruned need the prepared scene to have a BVH.
    std::vector<float> distances(std::span<const glm::vec3> points, Traversal traversal);

private:
    const vk::raii::Pipeline& pipeline(Traversal traversal);

    const GpuContext& gpu;
    float boundThreshold;
    SceneBuffers buffers;
    vk::raii::DescriptorSetLayout setLayout = nullptr;
    vk::raii::PipelineLayout pipelineLayout = nullptr;
    vk::raii::DescriptorPool descriptorPool = nullptr;
    vk::raii::DescriptorSet set = nullptr;
    std::map<Traversal, const vk::raii::Pipeline*> pipelines; // in gpu.pipelines
    std::size_t capacity = 0;
    GpuBuffer points;
    GpuBuffer results;
};

} // namespace hart
