#include "render/scene_buffers.h"

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "accel/scene_gpu.h"

namespace hart {

namespace {

// The objects as the shaders see them: packed, in BVH leaf order when there is a BVH.
std::vector<gpu::GpuObject> objectsInBufferOrder(const Scene& scene, std::span<const ObjectBound> bounds, const FlatBvh* bvh) {
    std::vector<gpu::GpuObject> packed = packObjects(scene, bounds);
    if (!bvh) return packed;
    if (bvh->objectOrder.size() != packed.size()) throw std::invalid_argument("scene buffers: the BVH does not cover the scene");
    std::vector<gpu::GpuObject> ordered;
    ordered.reserve(packed.size());
    for (std::uint32_t index : bvh->objectOrder) ordered.push_back(packed[index]);
    return ordered;
}

} // namespace

SceneBuffers createSceneBuffers(const GpuContext& gpu, const Scene& scene, std::span<const ObjectBound> bounds, const FlatBvh* bvh) {
    SceneBuffers b;
    if (bvh && bvh->depth > gpu::kBvhMaxDepth) {
        throw std::runtime_error("the BVH is " + std::to_string(bvh->depth) + " levels deep; the traversal stack holds " +
                                 std::to_string(gpu::kBvhMaxDepth) + " levels");
    }
    const std::vector<gpu::GpuObject> packed = objectsInBufferOrder(scene, bounds, bvh);
    if (bvh) {
        b.hasBvh = true;
        b.bvh = bvh->nodeBound;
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

void updateObjectBuffer(SceneBuffers& buffers, const Scene& scene, std::span<const ObjectBound> bounds, const FlatBvh* bvh) {
    const std::vector<gpu::GpuObject> packed = objectsInBufferOrder(scene, bounds, bvh);
    if (packed.size() != buffers.objectCount) throw std::invalid_argument("updateObjectBuffer: the object count changed");
    std::memcpy(buffers.objects.mapped, packed.data(), packed.size() * sizeof(gpu::GpuObject));
}

} // namespace hart
