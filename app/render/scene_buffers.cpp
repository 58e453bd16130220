#include "render/scene_buffers.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "accel/scene_gpu.h"

namespace hart {

namespace {

// The objects as the shaders see them: packed, in BVH leaf order when there is a BVH (the
// groups' programs are indexed by record, whatever the objects' order).
PackedScene packedInBufferOrder(const Scene& scene, std::span<const ObjectBound> bounds, const FlatBvh* bvh, CsgPruning csgPruning) {
    PackedScene packed = packObjects(scene, bounds, csgPruning);
    if (!bvh) return packed;
    if (bvh->objectOrder.size() != packed.objects.size()) throw std::invalid_argument("scene buffers: the BVH does not cover the scene");
    std::vector<ObjectRecord> ordered;
    ordered.reserve(packed.objects.size());
    for (std::uint32_t index : bvh->objectOrder) ordered.push_back(packed.objects[index]);
    packed.objects = std::move(ordered);
    return packed;
}

} // namespace

SceneBuffers createSceneBuffers(const GpuContext& gpu, const Scene& scene, std::span<const ObjectBound> bounds, const FlatBvh* bvh,
                                CsgPruning csgPruning) {
    SceneBuffers b;
    if (bvh && bvh->depth > gpu::kBvhMaxDepth) {
        throw std::runtime_error("the BVH is " + std::to_string(bvh->depth) + " levels deep; the traversal stack holds " +
                                 std::to_string(gpu::kBvhMaxDepth) + " levels");
    }
    PackedScene scenePacked = packedInBufferOrder(scene, bounds, bvh, csgPruning);
    b.csgGridCells = scene.csgGridCellsOrDefault();
    // The default grid comes down, eightfold at a time, where one binding cannot hold the grids of
    // a scene of many groups (a cell count asked for stays, and is refused below).
    const auto gridBytes = [&] { return scenePacked.csgCells.size() * sizeof(std::uint32_t); };
    if (scene.csgGridCells == 0 && gridBytes() > gpu.info.maxStorageBufferRange) {
        Scene coarser = scene;
        while (gridBytes() > gpu.info.maxStorageBufferRange && b.csgGridCells > kCsgGridCellsFewest) {
            b.csgGridCells = std::max(b.csgGridCells / 8, kCsgGridCellsFewest);
            coarser.csgGridCells = b.csgGridCells;
            scenePacked = packedInBufferOrder(coarser, bounds, bvh, csgPruning);
        }
    }
    const std::vector<ObjectRecord>& packed = scenePacked.objects;
    if (bvh) {
        b.hasBvh = true;
        b.bvh = bvh->nodeBound;
    }
    b.objectCount = static_cast<std::uint32_t>(packed.size());
    b.objectPlan = planObjectChunks(packed, gpu.info.maxStorageBufferRange, gpu.info.minStorageBufferOffsetAlignment,
                                    "the object buffers (" + std::to_string(packed.size()) + " objects)",
                                    gpu.info.storageBufferArrayNonUniformIndexing);
    b.objectChunks = objectRecordChunks(b.objectPlan, packed.size());
    // Laid out straight into the mapped buffers, without vectors of their own copied in after
    // (144 MB for 10^6 spheres with bounds).
    b.objects = createHostBuffer(gpu, packed.size() * sizeof(gpu::GpuObject), vk::BufferUsageFlagBits::eStorageBuffer, "the object buffer");
    b.objectData = createHostBuffer(gpu, b.objectPlan.dataVectors * sizeof(glm::vec4), vk::BufferUsageFlagBits::eStorageBuffer,
                                    "the object data buffer");
    layoutObjectsInto(packed, b.objectPlan, b.objects.mappedSpan<gpu::GpuObject>(), b.objectData.mappedSpan<glm::vec4>());
    const std::vector<gpu::GpuBvhNode> noNodes(1);
    const std::span<const gpu::GpuBvhNode> nodes = b.hasBvh ? std::span<const gpu::GpuBvhNode>(bvh->nodes) : std::span<const gpu::GpuBvhNode>(noNodes);
    b.bvhNodeChunks = planStorageChunks(nodes.size(), sizeof(gpu::GpuBvhNode), gpu.info.maxStorageBufferRange,
                                        gpu.info.minStorageBufferOffsetAlignment, "the BVH node buffer (" + std::to_string(nodes.size()) + " nodes)",
                                        gpu.info.storageBufferArrayNonUniformIndexing);
    b.bvhNodes = createHostBufferWith<gpu::GpuBvhNode>(gpu, nodes, vk::BufferUsageFlagBits::eStorageBuffer, "the BVH node buffer");
    if (scenePacked.csgNodes.empty()) scenePacked.csgNodes.resize(1);
    const std::vector<gpu::GpuCsgNode>& csg = scenePacked.csgNodes;
    checkStorageBufferRange(gpu, csg.size() * sizeof(gpu::GpuCsgNode), "the CSG program buffer (" + std::to_string(csg.size()) + " records)");
    b.csgNodes = createHostBufferWith<gpu::GpuCsgNode>(gpu, csg, vk::BufferUsageFlagBits::eStorageBuffer, "the CSG program buffer");
    if (scenePacked.csgCells.empty()) scenePacked.csgCells.resize(1);
    const std::vector<std::uint32_t>& cells = scenePacked.csgCells;
    checkStorageBufferRange(gpu, cells.size() * sizeof(std::uint32_t),
                            "the CSG pruning buffer (" + std::to_string(cells.size()) + " words, grids of " + std::to_string(b.csgGridCells) +
                                " cells; fewer --csg-cells take less)");
    b.csgCells = createHostBufferWith<std::uint32_t>(gpu, cells, vk::BufferUsageFlagBits::eStorageBuffer, "the CSG pruning buffer");
    b.csgPruning = scenePacked.csgPruning;
    b.csgPruningMs = scenePacked.csgPruningMs;
    b.primitiveTypes = scenePacked.primitiveTypes;
    b.motion = scene.motion;
    b.movingLeaves = std::move(scenePacked.movingLeaves);
    return b;
}

void moveSceneLeaves(SceneBuffers& buffers, double seconds) {
    if (buffers.movingLeaves.empty()) return;
    moveCsgLeaves(buffers.movingLeaves, buffers.motion, seconds, static_cast<gpu::GpuCsgNode*>(buffers.csgNodes.mapped));
}

void updateObjectBuffer(SceneBuffers& buffers, const Scene& scene, std::span<const ObjectBound> bounds, const FlatBvh* bvh) {
    // A group's program, grid and blend slots do not depend on any object's bound, so the groups
    // are packed without pruning (no grid built again for each `--bounds auto` candidate: 0.8 s a
    // time for LipschitzPruning's molecule) and keep the program and grid fields of the records
    // uploaded, which are in the same order (same BVH).
    PackedScene scenePacked = packedInBufferOrder(scene, bounds, bvh, CsgPruning::None);
    std::vector<ObjectRecord>& packed = scenePacked.objects;
    if (packed.size() != buffers.objectCount) throw std::invalid_argument("updateObjectBuffer: the object count changed");
    // The pipelines built so far hold only the types they were specialised to.
    if (scenePacked.primitiveTypes != buffers.primitiveTypes) throw std::invalid_argument("updateObjectBuffer: the primitive types changed");
    // The data keeps its place: the same types, and bounds where there were.
    if (objectsHaveBounds(packed) != buffers.objectPlan.bounds) throw std::invalid_argument("updateObjectBuffer: the objects' bounds came or went");
    const std::span<const gpu::GpuObject> uploadedRecords(static_cast<const gpu::GpuObject*>(buffers.objects.mapped), packed.size());
    const std::span<const glm::vec4> uploadedData(static_cast<const glm::vec4*>(buffers.objectData.mapped), buffers.objectPlan.dataVectors);
    for (std::size_t i = 0; i < packed.size(); ++i) {
        if ((uploadedRecords[i].info.x & gpu::kObjectTypeMask) != packed[i].type) throw std::invalid_argument("updateObjectBuffer: the types changed");
        if (packed[i].type != gpu::kPrimCsg) continue;
        // The same group in the same place: its program's length and evaluations as uploaded.
        const ObjectRecord uploaded = objectRecordAt(uploadedRecords, uploadedData, buffers.objectPlan, i);
        if (uploaded.type != gpu::kPrimCsg || uploaded.params0.y != packed[i].params0.y || uploaded.cost != packed[i].cost ||
            uploaded.evaluations != packed[i].evaluations) {
            throw std::invalid_argument("updateObjectBuffer: the groups changed");
        }
        packed[i].params0 = uploaded.params0;
        packed[i].params1 = uploaded.params1;
    }
    layoutObjectsInto(packed, buffers.objectPlan, buffers.objects.mappedSpan<gpu::GpuObject>(), buffers.objectData.mappedSpan<glm::vec4>());
}

} // namespace hart
