// The scene's objects as the shaders read them (shaders/gpu_types.h, GpuObject and kObjectData*):
// a 64-byte record each, what every evaluation reads first, and apart from it a few vectors whose
// number depends on its type and on whether the scene has bounds: its parameters, its colour and
// its bounds. ObjectRecord is one object whole, as packObject makes it; planObjectChunks says how
// the records and their data split over descriptors, layoutObjectsInto lays them out, and
// objectRecordAt reads one back as the shaders' object* accessors do.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "shaders/gpu_types.h"

namespace hart {

// One object whole: what the record and its data hold, unpacked.
struct ObjectRecord {
    std::array<glm::vec4, 3> worldToObject{}; // rows: xyz, w = translation (GpuObject.worldToObject*)
    glm::vec4 params0{0.0f};
    glm::vec4 params1{0.0f}; // all zero for the types that take four parameters or fewer
    glm::vec3 color{0.0f};
    float scale = 1.0f;
    glm::vec4 boundSphere{0.0f}; // centre xyz, radius w; all zero when not computed
    glm::vec3 boundBoxCentre{0.0f};
    glm::vec3 boundBoxHalf{0.0f};
    std::uint32_t type = 0;      // kPrim*
    std::uint32_t boundKind = 0; // kBound*
    std::uint32_t cost = 0;      // of one evaluation, in 1/kEvaluationCostScale march steps
    std::uint32_t evaluations = 1;

    bool operator==(const ObjectRecord&) const = default;
};

// The parameter vectors an object of this type (kPrim*) has in its data: 2 for a primitive of more
// than four parameters (the bevel box) and a group, else 1.
std::uint32_t objectParamVectors(std::uint32_t type);

// Whether the scene's objects carry bounds: some object has an early out or a computed bound
// (then every object has both, all zero where not computed; ray culling reads every object's).
bool objectsHaveBounds(std::span<const ObjectRecord> objects);

// How the records and their data split over descriptors. The data of chunk c's objects
// ([c << chunkBits, (c + 1) << chunkBits)) starts at vector dataFirst[c] and is followed by one
// unused vector, so that a shader reading params1 of a one-vector type stays in the chunk.
struct ObjectChunkPlan {
    std::uint32_t chunkBits = 0;             // 0: one descriptor sees all the records, one all the data
    std::vector<std::uint64_t> dataFirst{0}; // one per chunk, each a multiple of the offset alignment
    std::uint64_t dataVectors = 0;           // the data buffer's size in vectors
    bool bounds = false;                     // objectsHaveBounds, or a small scene
    // A small scene (kSmallSceneObjectsMax objects at most): every object's data at the stride
    // kObjectDataSmallStride, with bounds and two parameter vectors, whatever they hold.
    bool smallStride = false;
};

// One descriptor each for the records and the data where both fit maxRange, else the largest
// power of two of objects per chunk whose records and data each fit it and start at a multiple of
// offsetAlignment. Throws std::runtime_error naming `what`, its size and the limit when
// kStorageChunksMax chunks cannot hold them, or when they need several and canSplit is false.
ObjectChunkPlan planObjectChunks(std::span<const ObjectRecord> objects, std::uint64_t maxRange, std::uint64_t offsetAlignment,
                                 const std::string& what, bool canSplit = true);

// The objects laid out as planned (plan from planObjectChunks of the same objects, or of objects
// with the same types and bounds) into records (objects.size()) and data (plan.dataVectors), every
// vector written, the unused ones zero: the device's mapped buffers, without a copy between.
void layoutObjectsInto(std::span<const ObjectRecord> objects, const ObjectChunkPlan& plan, std::span<gpu::GpuObject> records,
                       std::span<glm::vec4> data);

// Object i as layoutObjectsInto laid it out: exactly the record it was made from.
ObjectRecord objectRecordAt(std::span<const gpu::GpuObject> records, std::span<const glm::vec4> data, const ObjectChunkPlan& plan,
                            std::size_t i);

} // namespace hart
