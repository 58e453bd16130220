// The scene on the device: objects (in BVH leaf order when there is a BVH; records and their data,
// accel/object_layout.h), BVH nodes and the CSG groups' programs, as the trace pass and the scene
// probe both bind them.
#pragma once

#include <span>

#include "accel/bvh_builder.h"
#include "accel/csg_motion.h"
#include "gpu/gpu_buffer.h"
#include "render/storage_chunks.h"
#include "accel/csg_pruning.h"
#include "accel/object_bounds.h"
#include "scene/scene.h"

namespace hart {

struct SceneBuffers {
    GpuBuffer objects;       // GpuObject records
    GpuBuffer objectData;    // their parameters, colours and bounds (kBindingObjectData)
    GpuBuffer bvhNodes;      // one unused node when there is no BVH: the binding must exist
    ObjectChunkPlan objectPlan; // how the objects' records and data split over descriptors
    StorageChunks objectChunks; // the records' part of it: kBindingObjects' descriptors
    StorageChunks bvhNodeChunks;
    GpuBuffer csgNodes;      // every group's program; one unused record when there is no group
    GpuBuffer csgCells;      // every group's pruning grid (accel/csg_pruning.h); one unused word without any
    CsgPruningStats csgPruning; // the grids' sizes
    double csgPruningMs = 0.0;  // building them, on the host
    bool hasBvh = false;
    BvhKind bvh = BvhKind::None; // the BVH's node bounds; None without one
    std::uint32_t objectCount = 0;
    std::uint32_t primitiveTypes = 0; // PackedScene::primitiveTypes: the trace pipelines are specialised to these
    SceneMotion motion;               // the scene's, which its bounds and grids were built for
    std::uint32_t csgGridCells = 0;   // the cells its grids were built with (Scene::csgGridCells, or the default it came down to)
    std::vector<MovingCsgLeaf> movingLeaves; // empty unless the scene moves
};

// Throws std::runtime_error naming the limit when a buffer exceeds what its bindings can see
// (kStorageChunksMax of maxStorageBufferRange for objects, their data and nodes, one for the rest) or the BVH
// is deeper than the traversal stack. A scene left at the default grid (Scene::csgGridCells 0)
// whose grids one binding cannot hold gets coarser ones, down to kCsgGridCellsFewest cells.
SceneBuffers createSceneBuffers(const GpuContext& gpu, const Scene& scene, std::span<const ObjectBound> bounds, const FlatBvh* bvh,
                                CsgPruning csgPruning);

// Rewrites the object buffer in place from the scene's current objects (same count, same BVH, same groups):
// for `--bounds auto`, which tries bound kinds without rebuilding anything (the groups keep the
// programs and pruning grids uploaded). No frame may be in flight.
void updateObjectBuffer(SceneBuffers& buffers, const Scene& scene, std::span<const ObjectBound> bounds, const FlatBvh* bvh);

// Moves a moving scene's CSG leaves to where they are `seconds` into its motion (accel/csg_motion.h);
// nothing for a still scene. No frame may be in flight.
void moveSceneLeaves(SceneBuffers& buffers, double seconds);

} // namespace hart
