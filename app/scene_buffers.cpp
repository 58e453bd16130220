#include "scene_buffers.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "scene_gpu.h"

namespace hart {

SceneBuffers createSceneBuffers(const GpuContext& gpu, const Scene& scene, std::span<const ObjectBound> bounds, const FlatBvh* bvh) {
    SceneBuffers b;
    std::vector<gpu::GpuObject> packed = packObjects(scene, bounds);
    if (bvh) {
        if (bvh->objectOrder.size() != packed.size()) throw std::invalid_argument("createSceneBuffers: the BVH does not cover the scene");
        if (bvh->depth > gpu::kBvhMaxDepth) {
            throw std::runtime_error("the BVH is " + std::to_string(bvh->depth) + " levels deep; the traversal stack holds " +
                                     std::to_string(gpu::kBvhMaxDepth) + " levels");
        }
        std::vector<gpu::GpuObject> ordered;
        ordered.reserve(packed.size());
        for (std::uint32_t index : bvh->objectOrder) ordered.push_back(packed[index]);
        packed = std::move(ordered);
        b.hasBvh = true;
        b.bvhNodeBound = static_cast<std::uint32_t>(bvh->nodeBound);
    }
    b.objectCount = static_cast<std::uint32_t>(packed.size());
    checkStorageBufferRange(gpu, packed.size() * sizeof(gpu::GpuObject), "the object buffer (" + std::to_string(packed.size()) + " objects)");
    b.objects = createHostBufferWith<gpu::GpuObject>(gpu, packed, vk::BufferUsageFlagBits::eStorageBuffer, "the object buffer");
    const std::vector<gpu::GpuBvhNode> noNodes(1);
    const std::span<const gpu::GpuBvhNode> nodes = b.hasBvh ? std::span<const gpu::GpuBvhNode>(bvh->nodes) : std::span<const gpu::GpuBvhNode>(noNodes);
    checkStorageBufferRange(gpu, nodes.size_bytes(), "the BVH node buffer (" + std::to_string(nodes.size()) + " nodes)");
    b.bvhNodes = createHostBufferWith<gpu::GpuBvhNode>(gpu, nodes, vk::BufferUsageFlagBits::eStorageBuffer, "the BVH node buffer");
    return b;
}

} // namespace hart
